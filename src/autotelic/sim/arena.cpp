#include "autotelic/sim/arena.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autotelic/core/check.hpp"

namespace autotelic::sim {
namespace {

using core::Vec2;
constexpr double kPi = std::numbers::pi;

// Leg 1 faces west and sweeps counter-clockwise (wall on its right); leg 2 faces east and sweeps
// clockwise (wall on its left) [paper].
double wall_side(Leg leg) { return leg == Leg::kLeftward ? -1.0 : 1.0; }

double sensor(const ArenaParams& params, const WallFollowParams& wf, const Body& b, double rel_rad) {
  return std::min(wf.sensor_range_m, wall_range(params.wall_radius_m, b.pos, b.heading_rad + rel_rad));
}

// The wall follower's innate behaviour: keep the wall at a set distance on one side (a PD rule on the side
// range reading), and turn away from the wall at full rate when something is close ahead (obstacle
// avoidance). It reads two of its range sensors (kRangeSensorDeg): the one square to the wall side and the
// front one.
void wall_follow(const ArenaParams& params, const WallFollowParams& wf, Body& b, BodyMotion& m) {
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s);
  const double dt = params.dt_s;
  const double side = m.wall_side;
  const double side_range = sensor(params, wf, b, side * 0.5 * kPi);
  const double front_range = sensor(params, wf, b, 0.0);
  const double target = params.wall_radius_m - wf.path_radius_m;
  double turn = side * (wf.follow_gain * (side_range - target) + wf.follow_damping * (side_range - m.wall_range_m) / dt);
  if (front_range < wf.avoid_distance_m) turn = -side * max_turn;
  turn = std::clamp(turn, -max_turn, max_turn);
  m.wall_range_m = side_range;
  b.pos = b.pos + (dt * wf.speed_mps) * core::unit(b.heading_rad);
  b.heading_rad = core::wrap_angle(b.heading_rad + dt * turn);
}

Body start_pose(const ArenaParams& params, const BodyParams& bp) {
  return Body{{bp.x_m, bp.y_m}, core::deg_to_rad(bp.heading_deg), params.robot.length_m, params.robot.width_m,
              bp.gray};
}

}  // namespace

BodyParams paper_decoy() {
  BodyParams b;
  b.name = "decoy";
  b.behaviour = Behaviour::kWallFollow;
  b.gray = 1.0f;
  b.carries_legs = true;
  b.y_m = b.wall_follow.path_radius_m;  // due north; the legs put it back there anyway
  b.heading_deg = 180.0;
  return b;
}

BodyParams paper_stationary_decoy() {
  BodyParams b;
  b.name = "stationary_decoy";
  b.enabled = false;
  b.behaviour = Behaviour::kStationary;
  b.gray = 0.5f;
  b.x_m = 1.0;
  b.y_m = 0.0;
  b.heading_deg = 90.0;
  return b;
}

double wall_range(double wall_radius_m, Vec2 origin, double dir_rad) {
  // |origin + t d| = R with |d| = 1: t = -o.d + sqrt((o.d)^2 - (|o|^2 - R^2)), the positive root.
  const Vec2 d = core::unit(dir_rad);
  const double od = dot(origin, d);
  const double c = dot(origin, origin) - wall_radius_m * wall_radius_m;
  return -od + std::sqrt(std::max(0.0, od * od - c));
}

std::array<double, kRangeSensorDeg.size()> read_ranges(const ArenaParams& params, const WallFollowParams& wf,
                                                       const Body& body) {
  std::array<double, kRangeSensorDeg.size()> out{};
  for (std::size_t i = 0; i < kRangeSensorDeg.size(); ++i) {
    out[i] = sensor(params, wf, body, core::deg_to_rad(kRangeSensorDeg[i]));
  }
  return out;
}

ArenaState make_arena(const ArenaParams& params, double heading_rad) {
  ArenaState s;
  s.heading_rad = core::wrap_angle(heading_rad);
  for (int i = 0; i < static_cast<int>(params.bodies.size()); ++i) {
    const BodyParams& bp = params.bodies[i];
    if (!bp.enabled) continue;
    if (bp.carries_legs) s.leg_body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(start_pose(params, bp));
    s.body_params.push_back(i);
    BodyMotion m;
    if (bp.behaviour == Behaviour::kWallFollow) {
      m.wall_range_m = read_ranges(params, bp.wall_follow, s.bodies.back())[m.wall_side < 0 ? 4 : 0];
    }
    s.motion.push_back(m);
  }
  start_leg(params, s, Leg::kLeftward);
  return s;
}

Body leg_start_pose(const ArenaParams& params, const BodyParams& bp, Leg leg) {
  return Body{{0.0, bp.wall_follow.path_radius_m}, leg == Leg::kLeftward ? kPi : 0.0, params.robot.length_m,
              params.robot.width_m, bp.gray};
}

void start_leg(const ArenaParams& params, ArenaState& s, Leg leg) {
  s.leg = leg;
  s.leg_steps = 0;
  s.leg_travel_rad = 0.0;
  s.leg_done = false;
  if (s.leg_body < 0) return;
  const BodyParams& bp = params.bodies[s.body_params[s.leg_body]];
  Body& b = s.bodies[s.leg_body];
  b = leg_start_pose(params, bp, leg);
  s.leg_polar_rad = std::atan2(b.pos.y, b.pos.x);
  BodyMotion& m = s.motion[s.leg_body];
  m.wall_side = wall_side(leg);
  const int side_sensor = leg == Leg::kLeftward ? 4 : 0;
  m.wall_range_m = read_ranges(params, bp.wall_follow, b)[side_sensor];
}

void step(const ArenaParams& params, ArenaState& s, double turn_rate_rad_s, core::Rng& world) {
  (void)world;  // no behaviour of the paper's world is random
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s);
  s.heading_rad =
      core::wrap_angle(s.heading_rad + params.dt_s * std::clamp(turn_rate_rad_s, -max_turn, max_turn));
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const BodyParams& bp = params.bodies[s.body_params[i]];
    switch (bp.behaviour) {
      case Behaviour::kWallFollow:
        wall_follow(params, bp.wall_follow, s.bodies[i], s.motion[i]);
        break;
      case Behaviour::kStationary:
        break;
    }
  }
  ++s.leg_steps;
  if (s.leg_body >= 0) {
    const Body& b = s.bodies[s.leg_body];
    const double polar = std::atan2(b.pos.y, b.pos.x);
    s.leg_travel_rad += core::wrap_angle(polar - s.leg_polar_rad);
    s.leg_polar_rad = polar;
  }
  const bool at_south = s.leg_body >= 0 &&
                        (s.leg == Leg::kLeftward ? s.leg_travel_rad >= kPi : s.leg_travel_rad <= -kPi);
  s.leg_done = at_south || s.leg_steps >= params.max_leg_steps;
}

double bearing_rad(const ArenaState& s, int index) {
  const Body& b = s.bodies[index];
  return core::wrap_angle(std::atan2(b.pos.y, b.pos.x) - s.heading_rad);
}

double decoy_bearing_rad(const ArenaState& s) { return s.leg_body >= 0 ? bearing_rad(s, s.leg_body) : 0.0; }

int find_body(const ArenaParams& params, const ArenaState& s, const std::string& name) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (params.bodies[s.body_params[i]].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace autotelic::sim
