#include "autotelic/sim/arena.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autotelic/core/check.hpp"
#include "autotelic/core/slots.hpp"
#include "autotelic/sim/geometry.hpp"

namespace autotelic::sim {
namespace {

using core::kPi;
using core::Vec2;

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
  // The front sensor looks along the heading, the way it moves: one cosine and sine serve both.
  const Vec2 ahead = heading_unit(b);
  const double front_range =
      std::min(wf.sensor_range_m, wall_range_along(params.wall_radius_m, b.pos, ahead));
  const double target = params.wall_radius_m - wf.path_radius_m;
  double turn = side * (wf.follow_gain * (side_range - target) +
                        wf.follow_damping * (side_range - m.wall_range_m) / dt);
  if (front_range < wf.avoid_distance_m) turn = -side * max_turn;
  turn = std::clamp(turn, -max_turn, max_turn);
  m.wall_range_m = side_range;
  b.pos = b.pos + (dt * wf.speed_mps) * ahead;
  b.heading_rad = core::wrap_angle(b.heading_rad + dt * turn);
}

constexpr double kPanelThickness_m = 0.02;  // a panel is a flat board: thin, but a ray still meets it
constexpr double kClearance_m = 0.02;       // a random walker keeps at least this much air around it

double half_diagonal(const Body& b) { return 0.5 * std::hypot(b.length_m, b.width_m); }

// The developing robot as a box, for the sensors of bodies that see other bodies.
Body robot_box(const ArenaParams& params, core::Vec2 pos, double heading_rad) {
  return Body{pos, heading_rad, params.robot.length_m, params.robot.width_m, 1.0f, true};
}

void orbit(const ArenaParams& params, const BodyParams& bp, Body& b, BodyMotion& m) {
  const double radius = m.orbit_radius_m;
  const double w = core::deg_to_rad(bp.angular_speed_deg_s);
  m.orbit_rad = core::wrap_angle(m.orbit_rad + params.dt_s * w);
  b.pos = radius * core::unit(m.orbit_rad);
  b.heading_rad = core::wrap_angle(m.orbit_rad + (w >= 0.0 ? 0.5 : -0.5) * kPi);
}

// True when something of radius `r` at `pos` would stay inside the wall and clear of the robot and every
// present solid body but body `index` (-1: none), by their bounding circles.
bool clear_at(const ArenaParams& params, const ArenaState& s, int index, double r, core::Vec2 pos) {
  if (norm(pos) + r + kClearance_m >= params.wall_radius_m) return false;
  if (norm(pos - s.robot_pos) < r + s.robot_radius_m + kClearance_m) return false;
  for (std::size_t j = 0; j < s.bodies.size(); ++j) {
    const Body& o = s.bodies[j];
    if (static_cast<int>(j) == index || !o.present || !o.solid) continue;
    if (norm(pos - o.pos) < r + s.radius_m[j] + kClearance_m) return false;
  }
  return true;
}

// read_ranges_all's readings of sensors first_sensor..last_sensor (indices into kRangeSensorDeg); the
// others read 0, not worked out.
std::array<double, kRangeSensorDeg.size()> read_ranges_near(const ArenaParams& params, const ArenaState& s,
                                                            int index, std::size_t first_sensor,
                                                            std::size_t last_sensor);

void random_walk(const ArenaParams& params, const BodyParams& bp, ArenaState& s, int index, core::Rng& rng) {
  Body& b = s.bodies[index];
  BodyMotion& m = s.motion[index];
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s) * params.dt_s;
  // It reads the three sensors ahead (45 degrees left, ahead, 45 degrees right), not the side ones.
  const auto ranges = read_ranges_near(params, s, index, 1, 3);
  const double ahead = std::min({ranges[1], ranges[2], ranges[3]});
  // Turning away keeps its direction until the way is free (else it could swing between two blocked
  // headings): the side whose 45-degree sensor reads farther, chosen when the turn starts.
  const auto turn_away = [&] {
    if (m.turn_dir == 0) m.turn_dir = ranges[1] >= ranges[3] ? 1 : -1;
    b.heading_rad = core::wrap_angle(b.heading_rad + m.turn_dir * max_turn);
  };
  if (ahead < bp.wall_follow.avoid_distance_m) {
    turn_away();  // the decoy's obstacle avoidance, at full rate
  } else {
    m.turn_dir = 0;
    b.heading_rad = core::wrap_angle(b.heading_rad + core::deg_to_rad(bp.turn_sigma_deg) * rng.normal());
  }
  remember_heading_unit(b);
  const core::Vec2 next = b.pos + (params.dt_s * bp.wall_follow.speed_mps) * b.unit;
  if (clear_at(params, s, index, s.radius_m[index], next)) {
    b.pos = next;
  } else {
    turn_away();  // blocked: it stays where it is this step and turns on
  }
}

}  // namespace

const char* shape_name(Shape shape) {
  const std::string_view n = core::name_of(choices(shape), shape);
  return n.empty() ? "?" : n.data();  // the names are string literals: NUL-terminated
}
const char* behaviour_name(Behaviour behaviour) {
  const std::string_view n = core::name_of(choices(behaviour), behaviour);
  return n.empty() ? "?" : n.data();
}
bool parse_shape(std::string_view name, Shape& out) { return core::parse_named(choices(out), name, out); }
bool parse_behaviour(std::string_view name, Behaviour& out) {
  return core::parse_named(choices(out), name, out);
}
std::string shape_names() { return core::names_of(choices(Shape{})); }
std::string behaviour_names() { return core::names_of(choices(Behaviour{})); }

Body start_pose(const ArenaParams& params, const BodyParams& bp) {
  double heading = core::deg_to_rad(bp.heading_deg);
  const double polar = std::atan2(bp.y_m, bp.x_m);
  if (bp.behaviour == Behaviour::kOrbit) heading = polar + (bp.angular_speed_deg_s >= 0.0 ? 0.5 : -0.5) * kPi;
  if ((bp.shape == Shape::kPanel || bp.shape == Shape::kFood) && bp.behaviour != Behaviour::kOrbit) {
    heading = polar + 0.5 * kPi;  // its face toward the centre (food turns to face the robot as it moves)
  }
  return body_box(params, bp, {bp.x_m, bp.y_m}, heading);
}

Body body_box(const ArenaParams& params, const BodyParams& bp, core::Vec2 pos, double heading_rad) {
  if (bp.shape == Shape::kFood) {  // a cylinder, as the square of its diameter turned to face the robot
    Body b{pos, heading_rad, 2.0 * bp.food_radius_m, 2.0 * bp.food_radius_m, bp.gray, true};
    b.solid = false;
    b.height_m = params.food.height_m;
    return b;
  }
  const bool panel = bp.shape == Shape::kPanel;
  return Body{pos,
              heading_rad,
              panel ? bp.panel_width_m : params.robot.length_m,
              panel ? kPanelThickness_m : params.robot.width_m,
              bp.gray,
              true};
}

bool present_in(const BodyParams& bp, int trial) {
  return trial >= bp.appear_trial && (bp.vanish_trial == 0 || trial < bp.vanish_trial);
}

void start_trial(const ArenaParams& params, ArenaState& s, int trial) {
  s.trial = trial;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    s.bodies[i].present = present_in(params.bodies[s.body_params[i]], trial) && s.motion[i].food_timer == 0;
  }
  if (params.mobile.mobile && params.mobile.reset_pose == ResetPose::kEachTrial) {
    s.robot_pos = {0.0, 0.0};
    s.heading_rad = s.start_heading_rad;
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {  // food faces the robot where it now is
      Body& b = s.bodies[i];
      if (params.bodies[s.body_params[i]].shape != Shape::kFood) continue;
      b.heading_rad = core::wrap_angle(std::atan2(b.pos.y, b.pos.x) + 0.5 * kPi);
    }
  }
}

std::array<double, kRangeSensorDeg.size()> read_ranges_all(const ArenaParams& params, const ArenaState& s,
                                                           int index) {
  return read_ranges_near(params, s, index, 0, kRangeSensorDeg.size() - 1);
}

namespace {

std::array<double, kRangeSensorDeg.size()> read_ranges_near(const ArenaParams& params, const ArenaState& s,
                                                            int index, std::size_t first_sensor,
                                                            std::size_t last_sensor) {
  const Body& b = s.bodies[index];
  const double cap = params.bodies[s.body_params[index]].wall_follow.sensor_range_m;
  // What the sensors can meet within their range, with its bounding circle; each box's frame is made once,
  // when a ray first reaches that circle.
  const Body robot = robot_box(params, s.robot_pos, s.heading_rad);
  std::array<const Body*, kMaxBodies + 1> near;
  std::array<double, kMaxBodies + 1> radius;
  core::Slots<Vec2, kMaxBodies + 1> rel;  // from the sensing body to each
  core::Slots<BoxFrame, kMaxBodies + 1> frames;
  std::array<bool, kMaxBodies + 1> framed{};
  int n = 0;
  near[n] = &robot;
  radius[n] = s.robot_radius_m;
  rel.set(n, robot.pos - b.pos);
  ++n;
  for (std::size_t j = 0; j < s.bodies.size(); ++j) {
    const Body& o = s.bodies[j];
    if (static_cast<int>(j) == index || !o.present || !o.solid) continue;
    const double r = s.radius_m[j];
    const Vec2 to = o.pos - b.pos;
    // Out of reach when its distance less its radius exceeds the sensor range. Well within reach (the usual
    // case: the sensors see farther than the arena is wide) is sure from the squared distance.
    const double within_sq = 0.99 * (cap + r) * (0.99 * (cap + r));
    if (!(dot(to, to) < within_sq) && norm(to) - r > cap) continue;
    near[n] = &o;
    radius[n] = r;
    rel.set(n, to);
    ++n;
  }
  // A ray that passes a box's bounding circle by more than this (or whose circle begins beyond the nearest
  // reading so far) is not range-tested: it would miss, or not be the nearest, so the readings are the same.
  constexpr double kCircleSlack_m = 1e-6;
  // Each sensor's direction is the heading's unit vector turned by the sensor's fixed angle (kSensorTurn,
  // the cosines and sines of kRangeSensorDeg): one sincos for the five, not five.
  constexpr double kHalfSqrt2 = 0.5 * std::numbers::sqrt2;  // cos and sin of 45 degrees, correctly rounded
  constexpr std::array<Vec2, kRangeSensorDeg.size()> kSensorTurn = {
      {{0.0, 1.0}, {kHalfSqrt2, kHalfSqrt2}, {1.0, 0.0}, {kHalfSqrt2, -kHalfSqrt2}, {0.0, -1.0}}};
  static_assert(kRangeSensorDeg[0] == 90.0 && kRangeSensorDeg[1] == 45.0 && kRangeSensorDeg[2] == 0.0 &&
                kRangeSensorDeg[3] == -45.0 && kRangeSensorDeg[4] == -90.0);
  const Vec2 h = heading_unit(b);
  std::array<double, kRangeSensorDeg.size()> out{};
  for (std::size_t k = first_sensor; k <= last_sensor; ++k) {
    const Vec2 t = kSensorTurn[k];
    const core::Vec2 u{h.x * t.x - h.y * t.y, h.y * t.x + h.x * t.y};
    double r = std::min(cap, wall_range_along(params.wall_radius_m, b.pos, u));
    for (int j = 0; j < n; ++j) {
      const double reach = radius[j] + kCircleSlack_m;
      const double along = dot(rel[j], u), across = cross(u, rel[j]);
      if (std::abs(across) > reach || along + reach < 0.0 || along - reach > r) continue;
      if (!framed[j]) {
        frames.set(j, box_frame(*near[j], heading_unit(*near[j])));
        framed[j] = true;
      }
      r = std::min(r, ray_box_range(frames[j], b.pos, u));
    }
    out[k] = r;
  }
  return out;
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
  return wall_range_along(wall_radius_m, origin, core::unit(dir_rad));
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
  // The camera and the walkers' sensing keep per-body scratch on the stack (the config check says so too).
  AUTOTELIC_ASSERT(std::count_if(params.bodies.begin(), params.bodies.end(),
                                 [](const BodyParams& b) { return b.enabled; }) <= kMaxBodies);
  ArenaState s;
  s.heading_rad = core::wrap_angle(heading_rad);
  s.start_heading_rad = s.heading_rad;
  s.drives.energy = params.drives.energy_start;
  s.drives.wellbeing = wellbeing(params.drives, s.drives);
  for (int i = 0; i < static_cast<int>(params.bodies.size()); ++i) {
    const BodyParams& bp = params.bodies[i];
    if (!bp.enabled) continue;
    if (bp.carries_legs) s.leg_body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(start_pose(params, bp));
    s.body_params.push_back(i);
    BodyMotion m;
    if (bp.behaviour == Behaviour::kWallFollow) {
      m.wall_side = bp.clockwise ? 1.0 : -1.0;
      m.wall_range_m = read_ranges(params, bp.wall_follow, s.bodies.back())[m.wall_side < 0 ? 4 : 0];
    }
    m.orbit_rad = std::atan2(bp.y_m, bp.x_m);
    m.orbit_radius_m = std::hypot(bp.x_m, bp.y_m);
    s.motion.push_back(m);
    s.radius_m.push_back(half_diagonal(s.bodies.back()));
  }
  s.robot_radius_m = half_diagonal(robot_box(params, s.robot_pos, s.heading_rad));
  start_leg(params, s, Leg::kLeftward);
  return s;
}

Body leg_start_pose(const ArenaParams& params, const BodyParams& bp, Leg leg) {
  return body_box(params, bp, {0.0, bp.wall_follow.path_radius_m}, leg == Leg::kLeftward ? kPi : 0.0);
}

void start_leg(const ArenaParams& params, ArenaState& s, Leg leg) {
  s.leg = leg;
  s.leg_steps = 0;
  s.leg_travel_rad = 0.0;
  s.leg_done = false;
  if (s.leg_body < 0) return;
  const BodyParams& bp = params.bodies[s.body_params[s.leg_body]];
  Body& b = s.bodies[s.leg_body];
  const bool present = b.present;
  b = leg_start_pose(params, bp, leg);
  b.present = present;
  s.leg_polar_rad = std::atan2(b.pos.y, b.pos.x);
  BodyMotion& m = s.motion[s.leg_body];
  m.wall_side = wall_side(leg);
  const int side_sensor = leg == Leg::kLeftward ? 4 : 0;
  m.wall_range_m = read_ranges(params, bp.wall_follow, b)[side_sensor];
}

namespace {

// The smallest t in [0, 1] at which a point moving from `rel` along `move` comes within `reach` of the
// origin, or 1 when it does not; from within reach, 0 for a move toward the origin, else 1.
double circle_contact(core::Vec2 rel, core::Vec2 move, double reach) {
  const double b = dot(rel, move), c = dot(rel, rel) - reach * reach;
  if (c <= 0.0) return b < 0.0 ? 0.0 : 1.0;
  if (b >= 0.0) return 1.0;  // moving away
  const double a = dot(move, move);
  const double disc = b * b - a * c;
  if (disc <= 0.0) return 1.0;  // passes by
  return std::min(1.0, (-b - std::sqrt(disc)) / a);
}

// The same for staying within `inner` of the origin (the wall less the robot's radius).
double wall_contact(core::Vec2 pos, core::Vec2 move, double inner) {
  const double b = dot(pos, move), c = dot(pos, pos) - inner * inner;
  const double a = dot(move, move);
  if (a == 0.0) return 1.0;
  if (c >= 0.0) return b > 0.0 ? 0.0 : 1.0;
  return std::min(1.0, (-b + std::sqrt(b * b - a * c)) / a);
}

// A mobile robot's motion for one step after its turn: along its heading at `speed_mps` until contact.
void drive(const ArenaParams& params, ArenaState& s, double speed_mps) {
  if (speed_mps == 0.0) return;
  const core::Vec2 move = (params.dt_s * speed_mps) * core::unit(s.heading_rad);
  const double t = free_fraction(params, s, s.robot_pos, move);
  s.robot_pos = s.robot_pos + t * move;
  s.events.moved_m = t * norm(move);
  s.events.bumped = t < 1.0;
}

// The robot eats every present food within reach.
void eat(const ArenaParams& params, ArenaState& s) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    Body& b = s.bodies[i];
    if (!b.present || params.bodies[s.body_params[i]].shape != Shape::kFood) continue;
    const Vec2 to = b.pos - s.robot_pos;
    if (dot(to, to) > params.food.reach_m * params.food.reach_m) continue;
    b.present = false;
    s.motion[i].food_timer = std::max(1, params.food.respawn_steps);
    ++s.events.meals;
  }
}

// A place for food `index` drawn from `world`: uniform over the arena's disc, clear of the robot (and out
// of its reach), the wall and every solid body; false after kTries draws that were not (it tries again next
// step).
bool respawn_place(const ArenaParams& params, const ArenaState& s, int index, core::Rng& world, Vec2& out) {
  constexpr int kTries = 64;
  const double r = s.radius_m[index];
  const double within = params.wall_radius_m - r - kClearance_m;
  for (int k = 0; k < kTries; ++k) {
    const Vec2 p{world.uniform(-within, within), world.uniform(-within, within)};
    if (dot(p, p) >= within * within) continue;
    if (norm(p - s.robot_pos) <= params.food.reach_m + r) continue;
    if (!clear_at(params, s, index, r, p)) continue;
    out = p;
    return true;
  }
  return false;
}

// Eaten food counts down to its return; back, it is present again during its trials.
void regrow(const ArenaParams& params, ArenaState& s, int index, core::Rng& world) {
  BodyMotion& m = s.motion[index];
  if (m.food_timer == 0 || --m.food_timer > 0) return;
  Vec2 at;
  if (!respawn_place(params, s, index, world, at)) {
    m.food_timer = 1;
    return;
  }
  Body& b = s.bodies[index];
  b.pos = at;
  b.present = present_in(params.bodies[s.body_params[index]], s.trial);
}

// Food turns its face to the robot (a cylinder looks the same from everywhere).
void face_robot(ArenaState& s, int index) {
  Body& b = s.bodies[index];
  const Vec2 to = b.pos - s.robot_pos;
  b.heading_rad = core::wrap_angle(std::atan2(to.y, to.x) + 0.5 * kPi);
}

void update_drives(const DriveParams& p, ArenaState& s) {
  if (!p.enabled) return;
  DriveState& d = s.drives;
  d.energy = std::clamp(d.energy - p.energy_decay + s.events.meals * p.food_energy, 0.0, 1.0);
  d.pain = s.events.bumped ? 1.0 : std::max(0.0, d.pain - p.pain_decay);
  d.restless = s.events.still ? std::min(1.0, d.restless + p.restless_rate)
                              : std::max(0.0, d.restless - p.restless_decay);
  d.wellbeing = wellbeing(p, d);
}

}  // namespace

double wellbeing(const DriveParams& p, const DriveState& d) {
  if (!p.enabled) return 0.0;
  return p.w_energy * d.energy - p.w_pain * d.pain - p.w_restless * d.restless;
}

double free_fraction(const ArenaParams& params, const ArenaState& s, core::Vec2 pos, core::Vec2 move) {
  double t = wall_contact(pos, move, params.wall_radius_m - s.robot_radius_m);
  for (std::size_t j = 0; j < s.bodies.size() && t > 0.0; ++j) {
    const Body& o = s.bodies[j];
    if (!o.present || !o.solid) continue;
    t = std::min(t, circle_contact(pos - o.pos, move, s.robot_radius_m + s.radius_m[j]));
  }
  return t;
}

void step(const ArenaParams& params, ArenaState& s, MotorCommand command, core::Rng& world) {
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s);
  const double turn = std::clamp(command.turn_rad_s, -max_turn, max_turn);
  s.heading_rad = core::wrap_angle(s.heading_rad + params.dt_s * turn);
  s.events = RobotEvents{};
  const bool mobile = params.mobile.mobile;
  const double speed =
      mobile ? std::clamp(command.speed_mps, -params.mobile.max_speed_mps, params.mobile.max_speed_mps) : 0.0;
  if (mobile) drive(params, s, speed);
  s.events.still = turn == 0.0 && speed == 0.0;
  // Eaten food counts down to its return, drawing its place from `world` in body order, before the robot
  // eats: food back this step is out of its reach, and food eaten now is away for respawn_steps steps.
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (params.bodies[s.body_params[i]].shape == Shape::kFood) regrow(params, s, static_cast<int>(i), world);
  }
  eat(params, s);
  s.totals.bumps += s.events.bumped ? 1 : 0;
  s.totals.meals += s.events.meals;
  s.totals.distance_m += s.events.moved_m;
  update_drives(params.drives, s);
  // Each present body in turn, in the order of ArenaParams::bodies; random behaviours draw from `world` in
  // that order (a body away for the trial draws nothing).
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const BodyParams& bp = params.bodies[s.body_params[i]];
    if (bp.shape == Shape::kFood && s.bodies[i].present) face_robot(s, static_cast<int>(i));
    if (!s.bodies[i].present) continue;
    switch (bp.behaviour) {
      case Behaviour::kWallFollow:
        wall_follow(params, bp.wall_follow, s.bodies[i], s.motion[i]);
        break;
      case Behaviour::kStationary:
        break;
      case Behaviour::kOrbit:
        orbit(params, bp, s.bodies[i], s.motion[i]);
        break;
      case Behaviour::kRandomWalk:
        random_walk(params, bp, s, static_cast<int>(i), world);
        break;
      case Behaviour::kFlicker:
        s.bodies[i].gray = static_cast<float>(bp.gray_lo + (bp.gray_hi - bp.gray_lo) * world.uniform());
        break;
    }
    // The camera and the next step read the new heading's unit vector and the polar angle (the bearing)
    // from here. Only an orbiter's own step never reads its heading's unit vector: the camera works it out
    // when the orbiter is in view, not every step. For a body that did not move the memos already hold.
    if (bp.behaviour != Behaviour::kOrbit) remember_heading_unit(s.bodies[i]);
    remember_polar_angle(s.bodies[i]);
  }
  ++s.leg_steps;
  if (s.leg_body >= 0) {
    const double polar = polar_angle(s.bodies[s.leg_body]);
    s.leg_travel_rad += core::wrap_angle(polar - s.leg_polar_rad);
    s.leg_polar_rad = polar;
  }
  const bool at_south =
      s.leg_body >= 0 && (s.leg == Leg::kLeftward ? s.leg_travel_rad >= kPi : s.leg_travel_rad <= -kPi);
  // Without a leg body a trial is one leg of trial_steps (docs/how-to/drives.md).
  s.leg_done = at_south || s.leg_steps >= (s.leg_body >= 0 ? params.max_leg_steps : params.trial_steps);
}

namespace {

// Every field save_arena writes, in order, for both it and restore_arena: `v.real(x)` a double or float
// (finite), `v.flag(b)` a bool, `v.count(n, lo, hi)` an int in [lo, hi], `v.total(n)` an int64 >= 0. `State`
// is ArenaState, const or not.
template <class State, class Visitor>
void arena_fields(State& s, Visitor& v) {
  v.real(s.heading_rad);
  v.real(s.robot_pos.x);
  v.real(s.robot_pos.y);
  v.real(s.start_heading_rad);
  v.real(s.drives.energy);
  v.real(s.drives.pain);
  v.real(s.drives.restless);
  v.real(s.drives.wellbeing);
  v.count(s.trial, 0, std::numeric_limits<int>::max());
  v.total(s.totals.bumps);
  v.total(s.totals.meals);
  v.real(s.totals.distance_m);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    auto& b = s.bodies[i];
    auto& m = s.motion[i];
    v.real(b.pos.x);
    v.real(b.pos.y);
    v.real(b.heading_rad);
    v.real(m.wall_side);
    v.real(m.wall_range_m);
    v.real(m.orbit_rad);
    v.real(b.gray);
    v.flag(b.present);
    v.count(m.turn_dir, -1, 1);
    v.count(m.food_timer, 0, std::numeric_limits<int>::max());
  }
  v.count(s.leg_steps, 0, std::numeric_limits<int>::max());
  v.real(s.leg_travel_rad);
  v.real(s.leg_polar_rad);
  v.flag(s.leg_done);
}

struct ArenaWriter {
  core::ByteWriter& out;
  void real(double x) { out.put(x); }
  void real(float x) { out.put(x); }
  void flag(bool b) { out.put<std::uint8_t>(b ? 1 : 0); }
  void count(int n, int, int) { out.put<std::int32_t>(n); }
  void total(std::int64_t n) { out.put(n); }
};

struct ArenaReader {
  core::ByteReader& in;
  bool ok = true;
  void real(double& x) { ok = ok && in.get(x) && std::isfinite(x); }
  void real(float& x) { ok = ok && in.get(x) && std::isfinite(x); }
  void flag(bool& b) {
    std::uint8_t v = 0;
    ok = ok && in.get(v) && v <= 1;
    b = v == 1;
  }
  void count(int& n, int lo, int hi) {
    std::int32_t v = 0;
    ok = ok && in.get(v) && v >= lo && v <= hi;
    n = v;
  }
  void total(std::int64_t& n) { ok = ok && in.get(n) && n >= 0; }
};

}  // namespace

void save_arena(const ArenaState& s, core::ByteWriter& out) {
  out.put<std::uint32_t>(static_cast<std::uint32_t>(s.bodies.size()));
  out.put<std::uint8_t>(static_cast<std::uint8_t>(s.leg));
  ArenaWriter writer{out};
  arena_fields(s, writer);
}

std::string restore_arena(ArenaState& s, core::ByteReader& in) {
  std::uint32_t n = 0;
  std::uint8_t leg = 0;
  if (!in.get(n) || !in.get(leg)) return "truncated arena state";
  if (n != s.bodies.size()) {
    return "the arena state holds " + std::to_string(n) + " bodies, the config " +
           std::to_string(s.bodies.size());
  }
  if (leg > 1) return "bad leg state";
  ArenaState r = s;
  r.leg = static_cast<Leg>(leg);
  ArenaReader reader{in};
  arena_fields(r, reader);
  if (!reader.ok) return "bad or truncated arena state";
  s = std::move(r);
  return "";
}

double bearing_rad(const ArenaState& s, int index) {
  const Vec2 to = s.bodies[index].pos - s.robot_pos;  // the body's own bits for a robot at the centre
  return core::wrap_angle(std::atan2(to.y, to.x) - s.heading_rad);
}

bool has_leg_body(const ArenaParams& params) {
  return std::any_of(params.bodies.begin(), params.bodies.end(),
                     [](const BodyParams& b) { return b.enabled && b.carries_legs; });
}

int find_body(const ArenaParams& params, const ArenaState& s, const std::string& name) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (params.bodies[s.body_params[i]].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace autotelic::sim
