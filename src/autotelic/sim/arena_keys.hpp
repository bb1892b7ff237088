#pragma once
// The world's config keys (`world.*`, `robot.*`, `food.*`, `drives.*`, `run.trial_steps`), each body's
// (`body.NAME.*`, docs/how-to/worlds.md) and the paper's names for its two bodies (`decoy.*`,
// `stationary_decoy.*`). The ranges are generous (well past anything the paper or a sensible variation of it
// uses) but keep every run finite: no world too large for its doubles, no size that cannot be allocated.

#include <string>
#include <string_view>

#include "autotelic/core/check.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::sim {

/// A body's key: "body.NAME.FIELD".
inline std::string body_key(const BodyParams& b, std::string_view field) {
  return "body." + b.name + "." + std::string(field);
}

/// The body named `name`, which must be there (ArenaParams's defaults always hold the paper's two).
template <class A>  // ArenaParams or const ArenaParams
auto& named_body(A& world, std::string_view name) {
  for (auto& b : world.bodies) {
    if (b.name == name) return b;
  }
  AUTOTELIC_ASSERT(false);
  return world.bodies.front();
}

/// `run.trial_steps`: a trial's length where no body carries the legs.
template <class V>
void visit_trial_steps_key(ArenaParams& w, core::Keys<V>& v) {
  v.key("run.trial_steps", w.trial_steps, "a world without a leg body: steps in a trial (one leg)",
        core::closed(1, 1000000));
}

/// The world's own keys, then the mobile robot's, food's and the drives' (docs/how-to/drives.md).
template <class V>
void visit_keys(ArenaParams& w, core::Keys<V>& v) {
  using core::closed, core::open_low;
  v.key("world.wall_radius_m", w.wall_radius_m, "radius of the circular wall, m", open_low(0, 1000));
  v.key("world.dt_s", w.dt_s, "length of one step, s", open_low(0, 10));
  v.key("world.max_turn_deg_s", w.max_turn_deg_s, "fastest rotation of a robot, deg/s (motor level 0 or 8)",
        open_low(0, 3600));
  v.key("world.robot_length_m", w.robot.length_m, "robot box length along its heading, m (Pioneer 2DX)",
        open_low(0, 10));
  v.key("world.robot_width_m", w.robot.width_m, "robot box width, m", open_low(0, 10));
  v.key("world.max_leg_steps", w.max_leg_steps,
        "a leg that has not reached due south ends after this many steps", closed(1, 1000000));

  v.key("robot.mobile", w.mobile.mobile,
        "the developing robot drives too: Mout gains the 8-bit drive group, Min its level (false: fixed at "
        "the centre, the paper's)");
  v.key("robot.max_speed_mps", w.mobile.max_speed_mps,
        "a mobile robot's speed with every drive bit on (backward with none), m/s", open_low(0, 10));
  v.key("robot.reset_pose", w.mobile.reset_pose,
        "when a mobile robot goes back to the centre, facing its first heading: never, each-trial");
  v.key("food.reach_m", w.food.reach_m, "the robot eats food whose centre is this near its own, m",
        open_low(0, 10));
  v.key("food.respawn_steps", w.food.respawn_steps,
        "steps from a meal until the food is back, at a place drawn from the world stream",
        closed(1, 100000000));
  v.key("food.height_m", w.food.height_m, "food's height in the camera, m (a robot's is 0.6)",
        open_low(0, 100));
  v.key("drives.enabled", w.drives.enabled,
        "the homeostatic drives: energy, pain, restlessness and the well-being they make (false: W = 0)");
  v.key("drives.energy_start", w.drives.energy_start, "energy at the run's start", closed(0, 1));
  v.key("drives.energy_decay", w.drives.energy_decay, "energy lost every step", closed(0, 1));
  v.key("drives.food_energy", w.drives.food_energy, "energy gained by a meal", closed(0, 1));
  v.key("drives.pain_decay", w.drives.pain_decay, "pain jumps to 1 on a bump, then falls by this a step",
        closed(0, 1));
  v.key("drives.restless_rate", w.drives.restless_rate,
        "restlessness gained on each step the robot neither turns nor drives", closed(0, 1));
  v.key("drives.restless_decay", w.drives.restless_decay,
        "restlessness lost on each step the robot turns or drives", closed(0, 1));
  v.key("drives.w_energy", w.drives.w_energy, "well-being's weight of energy", closed(0, 100));
  v.key("drives.w_pain", w.drives.w_pain, "well-being's weight of pain (subtracted)", closed(0, 100));
  v.key("drives.w_restless", w.drives.w_restless, "well-being's weight of restlessness (subtracted)",
        closed(0, 100));
}

/// Every key of one body (docs/how-to/worlds.md).
template <class V>
void visit_keys(BodyParams& b, core::Keys<V>& v) {
  using core::closed, core::open_low;
  const auto k = [&](std::string_view field) { return body_key(b, field); };
  v.key(k("enabled"), b.enabled, "this body is in the world");
  v.key(k("shape"), b.shape, "what it looks like: " + core::names_of(choices(b.shape)));
  v.key(k("panel_width_m"), b.panel_width_m, "a panel's width, m", open_low(0, 10));
  v.key(k("radius_m"), b.food_radius_m, "food's radius, m", open_low(0, 10));
  v.key(k("gray"), b.gray,
        "its gray level in the camera image (0: it paints nothing, the camera cannot see it; the sonar can)",
        closed(0, 1));
  v.key(k("behaviour"), b.behaviour, "what it does: " + core::names_of(choices(b.behaviour)));
  v.key(k("x_m"), b.x_m, "its start (or fixed) centre, m east of the arena centre", closed(-1000, 1000));
  v.key(k("y_m"), b.y_m, "its start (or fixed) centre, m north of the arena centre", closed(-1000, 1000));
  v.key(k("heading_deg"), b.heading_deg, "its start heading, degrees from east (a panel faces the centre)",
        closed(-360, 360));
  v.key(k("carries_legs"), b.carries_legs,
        "the trial's two legs are this body's journey, put back due north at each (one body at most)");
  v.key(k("appear_trial"), b.appear_trial, "first trial it is in the world", closed(1, 100000000));
  v.key(k("vanish_trial"), b.vanish_trial, "first trial it is gone again (0: never)", closed(0, 100000000));
  v.key(k("path_radius_m"), b.wall_follow.path_radius_m, "wall-follow: distance from the centre it keeps, m",
        open_low(0, 1000));
  v.key(k("speed_mps"), b.wall_follow.speed_mps, "wall-follow and random-walk: forward speed, m/s",
        open_low(0, 100));
  v.key(k("sensor_range_m"), b.wall_follow.sensor_range_m,
        "wall-follow and random-walk: range of its range sensors, m", open_low(0, 1000));
  v.key(k("follow_gain"), b.wall_follow.follow_gain, "wall-follow: turn per m of distance error, rad/s/m",
        closed(0, 1000));
  v.key(k("follow_damping"), b.wall_follow.follow_damping, "wall-follow: turn per m/s of distance change",
        closed(0, 1000));
  v.key(k("avoid_distance_m"), b.wall_follow.avoid_distance_m,
        "wall-follow and random-walk: something ahead closer than this: turn away, m", closed(0, 1000));
  v.key(k("clockwise"), b.clockwise, "wall-follow without the legs: go round clockwise");
  v.key(k("angular_speed_deg_s"), b.angular_speed_deg_s,
        "orbit: degrees per second about the centre, counter-clockwise positive", closed(-3600, 3600));
  v.key(k("turn_sigma_deg"), b.turn_sigma_deg, "random-walk: standard deviation of each step's turn, degrees",
        closed(0, 180));
  v.key(k("gray_lo"), b.gray_lo, "flicker: lowest gray level", open_low(0, 1));
  v.key(k("gray_hi"), b.gray_hi, "flicker: highest gray level", open_low(0, 1));
}

/// Every body's keys, in camera order.
template <class V>
void visit_body_keys(ArenaParams& w, core::Keys<V>& v) {
  for (BodyParams& b : w.bodies) visit_keys(b, v);
}

namespace detail {

// Makes `table.field` another name of a body's key `field`.
template <class V>
struct AliasOf {
  core::Keys<V>& v;
  std::string_view field;
  std::string alias;
  template <class T>
  void key(std::string_view name, T& value, std::string_view, const core::Range* range) {
    if (name.substr(name.rfind('.') + 1) == field) v.alias(alias, name, value, range);
  }
};

template <class V>
void visit_alias(BodyParams& b, std::string_view table, std::string_view field, core::Keys<V>& v) {
  AliasOf<V> a{v, field, std::string(table) + "." + std::string(field)};
  core::Keys<AliasOf<V>> inner{a};
  visit_keys(b, inner);
}

}  // namespace detail

/// The paper's names for the two bodies it has, kept as other names of their body.* keys.
template <class V>
void visit_paper_aliases(ArenaParams& w, core::Keys<V>& v) {
  BodyParams& decoy = named_body(w, "decoy");
  BodyParams& stationary = named_body(w, "stationary_decoy");
  for (const char* f : {"path_radius_m", "speed_mps", "gray", "sensor_range_m", "follow_gain",
                        "follow_damping", "avoid_distance_m"}) {
    detail::visit_alias(decoy, "decoy", f, v);
  }
  for (const char* f : {"enabled", "x_m", "y_m", "heading_deg", "gray"})
    detail::visit_alias(stationary, "stationary_decoy", f, v);
}

}  // namespace autotelic::sim
