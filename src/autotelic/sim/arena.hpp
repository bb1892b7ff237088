#pragma once
// The paper's world, a headless stand-in for Stage 1.3 (SPEC.md, World): a circular arena, the developing
// robot fixed at its centre and turning only, and a list of bodies, each with its own behaviour: the
// paper's moving decoy (the body named "decoy", which follows the wall and carries the two legs of a trial)
// and an optional stationary decoy. Positions in metres, angles in radians counter-clockwise from east
// (+x); north is +y.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/core/vec2.hpp"

namespace autotelic::sim {

/// A body's box as the camera sees it.
struct Body {
  core::Vec2 pos;            ///< centre, m
  double heading_rad = 0.0;  ///< direction of its length
  double length_m = 0.0;     ///< along the heading
  double width_m = 0.0;      ///< across the heading
  float gray = 1.0f;         ///< gray level it paints in the camera image, (0, 1]
};

/// The size of every robot's box: a Pioneer 2DX.
struct RobotShape {
  double length_m = 0.44;  ///< along its heading
  double width_m = 0.33;   ///< across it
};

/// What a body does by itself.
enum class Behaviour {
  kWallFollow,  ///< keeps the wall at a set distance on one side, with range sensors (the paper's decoy)
  kStationary,  ///< never moves
};

/// The wall-following behaviour. Defaults from SPEC.md; the control gains are ours.
struct WallFollowParams {
  double path_radius_m = 1.5;      ///< distance from the centre it keeps, so wall_radius - this from the wall
  double speed_mps = 0.27;         ///< forward speed (Pyro's Avoid brain: 0.3 x 900 mm/s)
  double sensor_range_m = 5.0;     ///< range sensors see the wall up to this far
  double follow_gain = 4.0;        ///< rad/s of turn per m of wall-distance error
  double follow_damping = 8.0;     ///< rad/s of turn per m/s of wall-distance change
  double avoid_distance_m = 0.45;  ///< a front reading below this turns it away from the wall at full rate
};

/// One body of the world: its name, behaviour, look and where it starts.
struct BodyParams {
  std::string name;
  bool enabled = true;  ///< false: not in the world at all
  Behaviour behaviour = Behaviour::kStationary;
  float gray = 1.0f;          ///< its gray level in the camera image, (0, 1]
  double x_m = 0.0;           ///< start (stationary: fixed) centre, m east of the arena centre
  double y_m = 0.0;           ///< ... m north
  double heading_deg = 0.0;   ///< start heading, degrees from east
  bool carries_legs = false;  ///< the trial's two legs are this body's journey (put back due north at each)
  WallFollowParams wall_follow;
};

/// The paper's moving decoy: wall-following, white, carrying the legs.
BodyParams paper_decoy();
/// The paper's optional stationary decoy (off by default); its pose is our default.
BodyParams paper_stationary_decoy();

/// Constant parameters of the world.
struct ArenaParams {
  double wall_radius_m = 2.0;    ///< circular wall [SPEC default]
  double dt_s = 0.1;             ///< one step (Stage and Pyro at 10 Hz)
  double max_turn_deg_s = 65.0;  ///< Pyro's rotation cap, for every robot
  RobotShape robot;              ///< every robot's box
  int max_leg_steps = 1000;      ///< a leg that has not reached due south by then ends anyway
  std::vector<BodyParams> bodies = {paper_decoy(), paper_stationary_decoy()};  ///< in camera order
};

/// The two legs of a trial [paper]: leftwards (counter-clockwise) from north facing west, then rightwards
/// (clockwise) from north facing east, each until due south.
enum class Leg { kLeftward = 0, kRightward = 1 };

/// Directions of a wall follower's range sensors relative to its heading, degrees (left positive).
inline constexpr std::array<double, 5> kRangeSensorDeg = {90.0, 45.0, 0.0, -45.0, -90.0};

/// What a moving body carries from one step to the next beside its pose.
struct BodyMotion {
  double wall_side = -1.0;     ///< wall-following: -1 wall on its right (counter-clockwise), +1 on its left
  double wall_range_m = 0.0;   ///< its wall-side range reading at the last step (for the damping term)
};

/// The world's mutable state.
struct ArenaState {
  double heading_rad = 0.0;        ///< the developing robot's heading
  std::vector<Body> bodies;        ///< the enabled bodies, in ArenaParams::bodies order
  std::vector<int> body_params;    ///< for each, its index in ArenaParams::bodies
  std::vector<BodyMotion> motion;  ///< for each, its behaviour's memory
  int leg_body = -1;               ///< index into bodies of the one that carries the legs (-1: none)
  Leg leg = Leg::kLeftward;
  int leg_steps = 0;            ///< steps taken in this leg
  double leg_travel_rad = 0.0;  ///< polar angle the leg body has swept around the centre this leg (signed)
  double leg_polar_rad = 0.0;   ///< its polar angle at the last step
  bool leg_done = false;        ///< set by step() when the leg body reached due south or max_leg_steps
};

/// A world with the developing robot at `heading_rad`, every enabled body at its start and the leg body at
/// the start of the leftward leg.
ArenaState make_arena(const ArenaParams& params, double heading_rad);

/// Where and facing which way a body carrying the legs starts `leg` [paper]: due north on its path,
/// facing west (leftward) or east (rightward). The report draws the same pose.
Body leg_start_pose(const ArenaParams& params, const BodyParams& body, Leg leg);

/// Puts the leg body back due north for `leg` [paper]; the developing robot and other bodies stay.
void start_leg(const ArenaParams& params, ArenaState& state, Leg leg);

/// One step of dt_s: the developing robot turns at `turn_rate_rad_s` (clipped to max_turn_deg_s), each body
/// follows its behaviour (drawing from `world`, the run's world stream, where a behaviour is random). Sets
/// leg_done when the leg is over.
void step(const ArenaParams& params, ArenaState& state, double turn_rate_rad_s, core::Rng& world);

/// A wall follower's range readings against the wall, one per kRangeSensorDeg entry, capped at its
/// sensor_range_m.
std::array<double, kRangeSensorDeg.size()> read_ranges(const ArenaParams& params, const WallFollowParams& wf,
                                                       const Body& body);

/// Bearing of body `index`'s centre from the developing robot's heading, in (-pi, pi], left positive.
double bearing_rad(const ArenaState& state, int index);

/// The bearing of the leg body (the paper's moving decoy); 0 when there is none.
double decoy_bearing_rad(const ArenaState& state);

/// The index into state.bodies of the enabled body named `name`, or -1.
int find_body(const ArenaParams& params, const ArenaState& state, const std::string& name);

/// The distance along a ray from `origin` (inside the wall) in direction `dir_rad` to the wall.
double wall_range(double wall_radius_m, core::Vec2 origin, double dir_rad);

}  // namespace autotelic::sim
