#pragma once
// The paper's world, a headless stand-in for Stage 1.3 (SPEC.md, World): a circular arena, the developing
// robot fixed at its centre and turning only, a moving decoy that follows the wall with range sensors, and
// an optional stationary decoy. Positions in metres, angles in radians counter-clockwise from east (+x);
// north is +y.

#include <array>
#include <span>

#include "autotelic/core/vec2.hpp"

namespace autotelic::sim {

/// A robot's box as the camera sees it.
struct Body {
  core::Vec2 pos;            ///< centre, m
  double heading_rad = 0.0;  ///< direction of its length
  double length_m = 0.44;    ///< along the heading (Pioneer 2DX)
  double width_m = 0.33;     ///< across the heading
  float gray = 1.0f;         ///< gray level it paints in the camera image, (0, 1]
};

/// The moving decoy's wall-following behaviour. Defaults from SPEC.md; the control gains are ours.
struct DecoyParams {
  double path_radius_m = 1.5;      ///< distance from the centre it keeps, so wall_radius - this from the wall
  double speed_mps = 0.27;         ///< forward speed (Pyro's Avoid brain: 0.3 x 900 mm/s)
  float gray = 1.0f;               ///< its gray level in the camera image
  double sensor_range_m = 5.0;     ///< range sensors see the wall up to this far
  double follow_gain = 4.0;        ///< rad/s of turn per m of wall-distance error
  double follow_damping = 8.0;     ///< rad/s of turn per m/s of wall-distance change
  double avoid_distance_m = 0.45;  ///< a front reading below this turns it away from the wall at full rate
};

/// The optional second decoy that never moves [paper]; its pose is our default.
struct StationaryDecoyParams {
  bool enabled = false;
  double x_m = 1.0;
  double y_m = 0.0;
  double heading_deg = 90.0;
  float gray = 0.5f;
};

/// Constant parameters of the world.
struct ArenaParams {
  double wall_radius_m = 2.0;    ///< circular wall [SPEC default]
  double dt_s = 0.1;             ///< one step (Stage and Pyro at 10 Hz)
  double max_turn_deg_s = 65.0;  ///< Pyro's rotation cap, for both robots
  double robot_length_m = 0.44;  ///< Pioneer 2DX box, all robots
  double robot_width_m = 0.33;
  int max_leg_steps = 1000;  ///< a leg that has not reached due south by then ends anyway
  DecoyParams decoy;
  StationaryDecoyParams stationary;
};

/// The two legs of a trial [paper]: leftwards (counter-clockwise) from north facing west, then rightwards
/// (clockwise) from north facing east, each until due south.
enum class Leg { kLeftward = 0, kRightward = 1 };

/// Directions of the decoy's range sensors relative to its heading, degrees (left positive).
inline constexpr std::array<double, 5> kRangeSensorDeg = {90.0, 45.0, 0.0, -45.0, -90.0};

/// The world's mutable state.
struct ArenaState {
  double heading_rad = 0.0;  ///< the developing robot's heading
  Body decoy;                ///< the moving decoy
  Leg leg = Leg::kLeftward;
  int leg_steps = 0;             ///< steps taken in this leg
  double leg_travel_rad = 0.0;   ///< polar angle the decoy has swept around the centre this leg (signed)
  double decoy_polar_rad = 0.0;  ///< its polar angle at the last step
  double wall_range_m = 0.0;     ///< its wall-side range reading at the last step (for the damping term)
  bool leg_done = false;         ///< set by step() when the decoy reached due south or max_leg_steps
};

/// A world with the developing robot at `heading_rad` and the decoy at the start of the leftward leg.
ArenaState make_arena(const ArenaParams& params, double heading_rad);

/// Puts the moving decoy back due north for `leg` [paper]; the developing robot is not moved.
void start_leg(const ArenaParams& params, ArenaState& state, Leg leg);

/// One step of dt_s: the developing robot turns at `turn_rate_rad_s` (clipped to max_turn_deg_s), the decoy
/// reads its range sensors and drives. Sets leg_done when the leg is over.
void step(const ArenaParams& params, ArenaState& state, double turn_rate_rad_s);

/// The decoy's range readings against the wall, one per kRangeSensorDeg entry, capped at sensor_range_m.
std::array<double, kRangeSensorDeg.size()> read_ranges(const ArenaParams& params, const Body& decoy);

/// The robots the camera can see, written to `out` (at least 2 long); returns how many. The moving decoy is
/// always first.
int visible_bodies(const ArenaParams& params, const ArenaState& state, std::span<Body> out);

/// Bearing of the moving decoy's centre from the developing robot's heading, in (-pi, pi], left positive.
double decoy_bearing_rad(const ArenaState& state);

/// The distance along a ray from `origin` (inside the wall) in direction `dir_rad` to the wall.
double wall_range(double wall_radius_m, core::Vec2 origin, double dir_rad);

}  // namespace autotelic::sim
