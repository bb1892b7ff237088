#include "autotelic/sim/arena.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autotelic/core/check.hpp"
#include "autotelic/core/slots.hpp"
#include "autotelic/sim/geometry.hpp"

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

struct Named {
  const char* name;
  int value;
};
constexpr Named kShapes[] = {{"pioneer", static_cast<int>(Shape::kPioneer)},
                             {"panel", static_cast<int>(Shape::kPanel)}};
constexpr Named kBehaviours[] = {{"wall-follow", static_cast<int>(Behaviour::kWallFollow)},
                                 {"stationary", static_cast<int>(Behaviour::kStationary)},
                                 {"orbit", static_cast<int>(Behaviour::kOrbit)},
                                 {"random-walk", static_cast<int>(Behaviour::kRandomWalk)},
                                 {"flicker", static_cast<int>(Behaviour::kFlicker)}};

template <std::size_t N>
const char* name_of(const Named (&table)[N], int value) {
  for (const Named& n : table) {
    if (n.value == value) return n.name;
  }
  return "?";
}

template <std::size_t N>
bool value_of(const Named (&table)[N], std::string_view name, int& out) {
  for (const Named& n : table) {
    if (name == n.name) {
      out = n.value;
      return true;
    }
  }
  return false;
}

template <std::size_t N>
std::string names_of(const Named (&table)[N]) {
  std::string s;
  for (const Named& n : table) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

double half_diagonal(const Body& b) { return 0.5 * std::hypot(b.length_m, b.width_m); }

// The developing robot as a box at the centre, for the sensors of bodies that see other bodies.
Body robot_box(const ArenaParams& params, double heading_rad) {
  return Body{{0.0, 0.0}, heading_rad, params.robot.length_m, params.robot.width_m, 1.0f, true};
}

void orbit(const ArenaParams& params, const BodyParams& bp, Body& b, BodyMotion& m) {
  const double radius = m.orbit_radius_m;
  const double w = core::deg_to_rad(bp.angular_speed_deg_s);
  m.orbit_rad = core::wrap_angle(m.orbit_rad + params.dt_s * w);
  b.pos = radius * core::unit(m.orbit_rad);
  b.heading_rad = core::wrap_angle(m.orbit_rad + (w >= 0.0 ? 0.5 : -0.5) * kPi);
}

// True when `b` at `pos` would stay inside the wall and clear of every other present body and the robot,
// by their bounding circles.
bool clear_at(const ArenaParams& params, const ArenaState& s, int index, core::Vec2 pos) {
  const double r = s.radius_m[index];
  if (norm(pos) + r + kClearance_m >= params.wall_radius_m) return false;
  if (norm(pos) < r + s.robot_radius_m + kClearance_m) return false;
  for (std::size_t j = 0; j < s.bodies.size(); ++j) {
    const Body& o = s.bodies[j];
    if (static_cast<int>(j) == index || !o.present) continue;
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
  if (clear_at(params, s, index, next)) {
    b.pos = next;
  } else {
    turn_away();  // blocked: it stays where it is this step and turns on
  }
}

}  // namespace

const char* shape_name(Shape shape) { return name_of(kShapes, static_cast<int>(shape)); }
const char* behaviour_name(Behaviour behaviour) { return name_of(kBehaviours, static_cast<int>(behaviour)); }
bool parse_shape(std::string_view name, Shape& out) {
  int v = 0;
  if (!value_of(kShapes, name, v)) return false;
  out = static_cast<Shape>(v);
  return true;
}
bool parse_behaviour(std::string_view name, Behaviour& out) {
  int v = 0;
  if (!value_of(kBehaviours, name, v)) return false;
  out = static_cast<Behaviour>(v);
  return true;
}
std::string shape_names() { return names_of(kShapes); }
std::string behaviour_names() { return names_of(kBehaviours); }

Body start_pose(const ArenaParams& params, const BodyParams& bp) {
  double heading = core::deg_to_rad(bp.heading_deg);
  const double polar = std::atan2(bp.y_m, bp.x_m);
  if (bp.behaviour == Behaviour::kOrbit) heading = polar + (bp.angular_speed_deg_s >= 0.0 ? 0.5 : -0.5) * kPi;
  if (bp.shape == Shape::kPanel && bp.behaviour != Behaviour::kOrbit) heading = polar + 0.5 * kPi;
  return body_box(params, bp, {bp.x_m, bp.y_m}, heading);
}

Body body_box(const ArenaParams& params, const BodyParams& bp, core::Vec2 pos, double heading_rad) {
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
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    s.bodies[i].present = present_in(params.bodies[s.body_params[i]], trial);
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
  const Body robot = robot_box(params, s.heading_rad);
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
    if (static_cast<int>(j) == index || !o.present) continue;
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
  s.robot_radius_m = half_diagonal(robot_box(params, s.heading_rad));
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

void step(const ArenaParams& params, ArenaState& s, double turn_rate_rad_s, core::Rng& world) {
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s);
  s.heading_rad =
      core::wrap_angle(s.heading_rad + params.dt_s * std::clamp(turn_rate_rad_s, -max_turn, max_turn));
  // Each present body in turn, in the order of ArenaParams::bodies; random behaviours draw from `world` in
  // that order (a body away for the trial draws nothing).
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (!s.bodies[i].present) continue;
    const BodyParams& bp = params.bodies[s.body_params[i]];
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
  s.leg_done = at_south || s.leg_steps >= params.max_leg_steps;
}

void save_arena(const ArenaState& s, core::ByteWriter& out) {
  out.put<double>(s.heading_rad);
  out.put<std::uint32_t>(static_cast<std::uint32_t>(s.bodies.size()));
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    const BodyMotion& m = s.motion[i];
    for (double v : {b.pos.x, b.pos.y, b.heading_rad, m.wall_side, m.wall_range_m, m.orbit_rad}) out.put(v);
    out.put<float>(b.gray);
    out.put<std::uint8_t>(b.present ? 1 : 0);
    out.put<std::int8_t>(static_cast<std::int8_t>(m.turn_dir));
  }
  out.put<std::uint8_t>(static_cast<std::uint8_t>(s.leg));
  out.put<std::int32_t>(s.leg_steps);
  out.put<double>(s.leg_travel_rad);
  out.put<double>(s.leg_polar_rad);
  out.put<std::uint8_t>(s.leg_done ? 1 : 0);
}

std::string restore_arena(ArenaState& s, core::ByteReader& in) {
  std::uint32_t n = 0;
  double heading = 0.0;
  if (!in.get(heading) || !in.get(n)) return "truncated arena state";
  if (n != s.bodies.size()) {
    return "the arena state holds " + std::to_string(n) + " bodies, the config " +
           std::to_string(s.bodies.size());
  }
  ArenaState r = s;
  r.heading_rad = heading;
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = r.bodies[i];
    BodyMotion& m = r.motion[i];
    std::uint8_t present = 0;
    std::int8_t turn = 0;
    bool ok = true;
    for (double* v : {&b.pos.x, &b.pos.y, &b.heading_rad, &m.wall_side, &m.wall_range_m, &m.orbit_rad}) {
      ok = ok && in.get(*v) && std::isfinite(*v);
    }
    ok = ok && in.get(b.gray) && in.get(present) && in.get(turn) && present <= 1 && turn >= -1 && turn <= 1;
    if (!ok) return "bad arena state of body " + std::to_string(i + 1);
    b.present = present == 1;
    m.turn_dir = turn;
  }
  std::uint8_t leg = 0, done = 0;
  std::int32_t steps = 0;
  if (!in.get(leg) || !in.get(steps) || !in.get(r.leg_travel_rad) || !in.get(r.leg_polar_rad) ||
      !in.get(done) || leg > 1 || done > 1 || steps < 0 || !std::isfinite(heading)) {
    return "bad leg state";
  }
  r.leg = static_cast<Leg>(leg);
  r.leg_steps = steps;
  r.leg_done = done == 1;
  s = std::move(r);
  return "";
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
