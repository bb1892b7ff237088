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

}  // namespace

double wall_range(double wall_radius_m, Vec2 origin, double dir_rad) {
  // |origin + t d| = R with |d| = 1: t = -o.d + sqrt((o.d)^2 - (|o|^2 - R^2)), the positive root.
  const Vec2 d = core::unit(dir_rad);
  const double od = dot(origin, d);
  const double c = dot(origin, origin) - wall_radius_m * wall_radius_m;
  return -od + std::sqrt(std::max(0.0, od * od - c));
}

std::array<double, kRangeSensorDeg.size()> read_ranges(const ArenaParams& params, const Body& decoy) {
  std::array<double, kRangeSensorDeg.size()> out{};
  for (std::size_t i = 0; i < kRangeSensorDeg.size(); ++i) {
    const double dir = decoy.heading_rad + core::deg_to_rad(kRangeSensorDeg[i]);
    out[i] = std::min(params.decoy.sensor_range_m, wall_range(params.wall_radius_m, decoy.pos, dir));
  }
  return out;
}

ArenaState make_arena(const ArenaParams& params, double heading_rad) {
  ArenaState s;
  s.heading_rad = core::wrap_angle(heading_rad);
  start_leg(params, s, Leg::kLeftward);
  return s;
}

void start_leg(const ArenaParams& params, ArenaState& s, Leg leg) {
  s.decoy.pos = {0.0, params.decoy.path_radius_m};
  s.decoy.heading_rad = leg == Leg::kLeftward ? kPi : 0.0;
  s.decoy.length_m = params.robot_length_m;
  s.decoy.width_m = params.robot_width_m;
  s.decoy.gray = params.decoy.gray;
  s.leg = leg;
  s.leg_steps = 0;
  s.leg_travel_rad = 0.0;
  s.decoy_polar_rad = std::atan2(s.decoy.pos.y, s.decoy.pos.x);
  const int side_sensor = leg == Leg::kLeftward ? 4 : 0;
  s.wall_range_m = read_ranges(params, s.decoy)[side_sensor];
  s.leg_done = false;
}

void step(const ArenaParams& params, ArenaState& s, double turn_rate_rad_s) {
  const double max_turn = core::deg_to_rad(params.max_turn_deg_s);
  const double dt = params.dt_s;
  s.heading_rad = core::wrap_angle(s.heading_rad + dt * std::clamp(turn_rate_rad_s, -max_turn, max_turn));

  // The decoy's innate behaviour: keep the wall at a set distance on one side (a PD rule on the side range
  // reading), and turn away from the wall at full rate when something is close ahead (obstacle avoidance).
  // It reads two of its range sensors (kRangeSensorDeg): the one square to the wall side and the front one.
  const DecoyParams& dp = params.decoy;
  const double side = wall_side(s.leg);
  const auto sensor = [&](double rel_rad) {
    return std::min(dp.sensor_range_m,
                    wall_range(params.wall_radius_m, s.decoy.pos, s.decoy.heading_rad + rel_rad));
  };
  const double side_range = sensor(side * 0.5 * kPi);
  const double front_range = sensor(0.0);
  const double target = params.wall_radius_m - dp.path_radius_m;
  double turn = side * (dp.follow_gain * (side_range - target) +
                        dp.follow_damping * (side_range - s.wall_range_m) / dt);
  if (front_range < dp.avoid_distance_m) turn = -side * max_turn;
  turn = std::clamp(turn, -max_turn, max_turn);
  s.wall_range_m = side_range;

  s.decoy.pos = s.decoy.pos + (dt * dp.speed_mps) * core::unit(s.decoy.heading_rad);
  s.decoy.heading_rad = core::wrap_angle(s.decoy.heading_rad + dt * turn);

  const double polar = std::atan2(s.decoy.pos.y, s.decoy.pos.x);
  s.leg_travel_rad += core::wrap_angle(polar - s.decoy_polar_rad);
  s.decoy_polar_rad = polar;
  ++s.leg_steps;
  const bool at_south = s.leg == Leg::kLeftward ? s.leg_travel_rad >= kPi : s.leg_travel_rad <= -kPi;
  s.leg_done = at_south || s.leg_steps >= params.max_leg_steps;
}

int visible_bodies(const ArenaParams& params, const ArenaState& s, std::span<Body> out) {
  AUTOTELIC_ASSERT(out.size() >= 2);
  out[0] = s.decoy;
  if (!params.stationary.enabled) return 1;
  const StationaryDecoyParams& st = params.stationary;
  out[1] = Body{{st.x_m, st.y_m},
                core::deg_to_rad(st.heading_deg),
                params.robot_length_m,
                params.robot_width_m,
                st.gray};
  return 2;
}

double decoy_bearing_rad(const ArenaState& s) {
  return core::wrap_angle(std::atan2(s.decoy.pos.y, s.decoy.pos.x) - s.heading_rad);
}

}  // namespace autotelic::sim
