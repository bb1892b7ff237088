#pragma once
// The paper's world, a headless stand-in for Stage 1.3 (docs/model.md, World): a circular arena, the
// developing robot (fixed at its centre and turning only, the paper's; or mobile, docs/beyond.md's Drives),
// and a list of bodies, each with its own behaviour: the paper's moving decoy (the body named "decoy", which
// follows the wall and carries the two legs of a trial), an optional stationary decoy, and food. Positions in
// metres, angles in radians counter-clockwise from east (+x); north is +y.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/core/vec2.hpp"

namespace autotelic::sim {

/// A body's box as the camera sees it.
struct Body {
  core::Vec2 pos;            ///< centre, m
  double heading_rad = 0.0;  ///< direction of its length
  double length_m = 0.0;     ///< along the heading
  double width_m = 0.0;      ///< across the heading
  float gray = 1.0f;         ///< gray level it paints in the camera image, [0, 1] (0: paints nothing)
  bool present = true;  ///< false outside its trials (appear_trial, vanish_trial): not seen, not in the way
  /// false for food: short, under every range sensor (the sonar's, the walkers') and in no one's way; the
  /// camera sees it.
  bool solid = true;
  /// Its height in the camera's blob image, m (0: the camera's robot_height_m, every robot's).
  double height_m = 0.0;
  /// A memo: core::unit(unit_for), kept by step() (for every behaviour but orbit, whose own step never
  /// reads it) so the world and the camera work out a heading's cosine and sine once (heading_unit).
  /// unit_for NaN: none yet.
  double unit_for = std::numeric_limits<double>::quiet_NaN();
  core::Vec2 unit{};
  /// A memo: atan2(polar_for.y, polar_for.x), the polar angle of the centre, kept by step() for every
  /// present body (polar_angle: the camera's bearings and the leg's progress). NaN: none yet.
  core::Vec2 polar_for{std::numeric_limits<double>::quiet_NaN(), 0.0};
  double polar = 0.0;
};

namespace detail {
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
}  // namespace detail

/// atan2(body.pos.y, body.pos.x), from the body's memo when it was made for these very bits of the position.
inline double polar_angle(const Body& body) {
  if (detail::same_bits(body.polar_for.x, body.pos.x) && detail::same_bits(body.polar_for.y, body.pos.y)) {
    return body.polar;
  }
  return std::atan2(body.pos.y, body.pos.x);
}

/// Makes the body's polar memo that of its position; returns the angle.
inline double remember_polar_angle(Body& body) {
  body.polar = polar_angle(body);
  body.polar_for = body.pos;
  return body.polar;
}

/// core::unit(body.heading_rad), from the body's memo when it was made for these very bits of the heading.
inline core::Vec2 heading_unit(const Body& body) {
  if (detail::same_bits(body.unit_for, body.heading_rad)) return body.unit;
  return core::unit(body.heading_rad);
}

/// Makes the body's memo that of its heading.
inline void remember_heading_unit(Body& body) {
  if (detail::same_bits(body.unit_for, body.heading_rad)) return;
  body.unit = core::unit(body.heading_rad);
  body.unit_for = body.heading_rad;
}

/// The size of every robot's box: a Pioneer 2DX.
struct RobotShape {
  double length_m = 0.44;  ///< along its heading
  double width_m = 0.33;   ///< across it
};

/// What a body looks like.
enum class Shape {
  kPioneer,  ///< the robots' box (RobotShape)
  kPanel,    ///< a flat upright rectangle, panel_width_m wide, its face toward the centre
  kFood,     ///< a short bright cylinder, food_radius_m, eaten within FoodParams::reach_m (docs/drives.md)
};

/// What a body does by itself.
enum class Behaviour {
  kWallFollow,  ///< keeps the wall at a set distance on one side, with range sensors (the paper's decoy)
  kStationary,  ///< never moves
  kOrbit,       ///< circles the centre at a constant angular speed, at the radius it starts at
  kRandomWalk,  ///< forward at a speed, its heading jittered each step, turning away from walls and bodies
  kFlicker,     ///< stationary, its gray level drawn uniformly in [gray_lo, gray_hi] every step (a noisy TV)
};

/// The names configs use: "pioneer", "panel", "food"; "wall-follow", "stationary", "orbit", "random-walk",
/// "flicker". A config refuses another name as an unknown shape or behaviour (choice_noun).
inline constexpr core::Named<Shape> kShapeNames[] = {
    {Shape::kPioneer, "pioneer"}, {Shape::kPanel, "panel"}, {Shape::kFood, "food"}};
constexpr std::span<const core::Named<Shape>> choices(Shape) { return kShapeNames; }
constexpr std::string_view choice_noun(Shape) { return "shape"; }
inline constexpr core::Named<Behaviour> kBehaviourNames[] = {{Behaviour::kWallFollow, "wall-follow"},
                                                             {Behaviour::kStationary, "stationary"},
                                                             {Behaviour::kOrbit, "orbit"},
                                                             {Behaviour::kRandomWalk, "random-walk"},
                                                             {Behaviour::kFlicker, "flicker"}};
constexpr std::span<const core::Named<Behaviour>> choices(Behaviour) { return kBehaviourNames; }
constexpr std::string_view choice_noun(Behaviour) { return "behaviour"; }

/// The name of a shape or behaviour ("?" for a value without one).
const char* shape_name(Shape shape);
const char* behaviour_name(Behaviour behaviour);
/// The shape or behaviour `name` names; false for an unknown name.
bool parse_shape(std::string_view name, Shape& out);
bool parse_behaviour(std::string_view name, Behaviour& out);
/// Every shape or behaviour name, comma separated (for error messages).
std::string shape_names();
std::string behaviour_names();

/// The wall-following behaviour. Defaults from docs/model.md; the control gains are ours.
struct WallFollowParams {
  double path_radius_m = 1.5;      ///< distance from the centre it keeps, so wall_radius - this from the wall
  double speed_mps = 0.27;         ///< forward speed (Pyro's Avoid brain: 0.3 x 900 mm/s)
  double sensor_range_m = 5.0;     ///< range sensors see the wall up to this far
  double follow_gain = 4.0;        ///< rad/s of turn per m of wall-distance error
  double follow_damping = 8.0;     ///< rad/s of turn per m/s of wall-distance change
  double avoid_distance_m = 0.45;  ///< a front reading below this turns it away from the wall at full rate
};

/// One body of the world: its name, look, behaviour and where and when it is (docs/how-to/worlds.md).
struct BodyParams {
  std::string name;
  bool enabled = true;  ///< false: not in the world at all
  Shape shape = Shape::kPioneer;
  double panel_width_m = 0.5;  ///< a panel's width, m
  double food_radius_m = 0.1;  ///< food's radius, m
  Behaviour behaviour = Behaviour::kStationary;
  float gray = 1.0f;          ///< its gray level in the camera image, [0, 1] (0: seen by the sonar only)
  double x_m = 0.0;           ///< start (stationary: fixed) centre, m east of the arena centre
  double y_m = 0.0;           ///< ... m north
  double heading_deg = 0.0;   ///< start heading, degrees from east (a panel faces the centre instead)
  bool carries_legs = false;  ///< the trial's two legs are this body's journey (put back due north at each)
  int appear_trial = 1;       ///< first trial it is in the world
  int vanish_trial = 0;       ///< first trial it is gone again (0: never)
  /// wall-follow (and the speed, sensor range and avoid distance of random-walk)
  WallFollowParams wall_follow;
  bool clockwise = false;  ///< wall-follow without the legs: which way round it goes
  /// orbit: degrees per second about the centre, counter-clockwise positive
  double angular_speed_deg_s = 6.0;
  double turn_sigma_deg = 10.0;  ///< random-walk: standard deviation of each step's heading change, degrees
  float gray_lo = 0.1f;          ///< flicker: its gray level is uniform in [gray_lo, gray_hi] each step
  float gray_hi = 1.0f;
};

/// The paper's moving decoy: wall-following, white, carrying the legs.
BodyParams paper_decoy();
/// The paper's optional stationary decoy (off by default); its pose is our default.
BodyParams paper_stationary_decoy();

/// When a mobile robot goes back to where it started the run (docs/how-to/drives.md).
enum class ResetPose {
  kNever,      ///< its pose carries over from trial to trial
  kEachTrial,  ///< back to the centre, facing its first heading, at each trial start
};

inline constexpr core::Named<ResetPose> kResetPoseNames[] = {{ResetPose::kNever, "never"},
                                                             {ResetPose::kEachTrial, "each-trial"}};
constexpr std::span<const core::Named<ResetPose>> choices(ResetPose) { return kResetPoseNames; }

/// The developing robot's body beyond its box (docs/how-to/drives.md).
struct RobotParams {
  bool mobile = false;  ///< false: fixed at the centre, turning only (the paper's); true: it drives too
  double max_speed_mps = 0.3;  ///< a mobile robot's speed with every drive bit on (backward with none)
  ResetPose reset_pose = ResetPose::kNever;
};

/// Food (shape kFood): eaten when the robot's centre comes within reach_m of its centre; back after
/// respawn_steps at a place drawn from the world stream, clear of the robot, the wall and every solid body.
struct FoodParams {
  double reach_m = 0.35;    ///< robot centre to food centre, m (the robot's front half-length 0.22 + 0.13)
  int respawn_steps = 300;  ///< steps from a meal until it is back
  double height_m = 0.2;    ///< its height in the camera, m (a robot is 0.6)
};

/// The homeostatic variables, each in [0, 1] (docs/how-to/drives.md; after Gadanho & Hallam 1998), and the
/// well-being they make: W = w_energy * energy - w_pain * pain - w_restless * restlessness.
struct DriveParams {
  bool enabled = false;          ///< false: no drives (W stays 0)
  double energy_start = 1.0;     ///< energy at the run's start
  double energy_decay = 0.001;   ///< energy lost every step
  double food_energy = 0.3;      ///< energy gained by a meal
  double pain_decay = 0.1;       ///< pain jumps to 1 on a bump, then falls by this a step
  double restless_rate = 0.01;   ///< restlessness gained on each step the robot neither turns nor drives
  double restless_decay = 0.05;  ///< restlessness lost on each step it turns or drives
  double w_energy = 1.0;         ///< the weights of well-being
  double w_pain = 1.0;
  double w_restless = 1.0;
};

/// Constant parameters of the world.
struct ArenaParams {
  double wall_radius_m = 2.0;    ///< circular wall [SPEC default]
  double dt_s = 0.1;             ///< one step (Stage and Pyro at 10 Hz)
  double max_turn_deg_s = 65.0;  ///< Pyro's rotation cap, for every robot
  RobotShape robot;              ///< every robot's box
  int max_leg_steps = 1000;      ///< a leg that has not reached due south by then ends anyway
  int trial_steps = 360;         ///< a world without a leg body: a trial is one leg of this many steps
  RobotParams mobile;            ///< the developing robot: fixed or mobile
  FoodParams food;
  DriveParams drives;
  std::vector<BodyParams> bodies = {paper_decoy(), paper_stationary_decoy()};  ///< in camera order
};

/// The two legs of a trial [paper]: leftwards (counter-clockwise) from north facing west, then rightwards
/// (clockwise) from north facing east, each until due south.
enum class Leg { kLeftward = 0, kRightward = 1 };

/// Directions of a wall follower's range sensors relative to its heading, degrees (left positive).
inline constexpr std::array<double, 5> kRangeSensorDeg = {90.0, 45.0, 0.0, -45.0, -90.0};

/// What a moving body carries from one step to the next beside its pose.
struct BodyMotion {
  double wall_side = -1.0;    ///< wall-following: -1 wall on its right (counter-clockwise), +1 on its left
  double wall_range_m = 0.0;  ///< its wall-side range reading at the last step (for the damping term)
  double orbit_rad = 0.0;     ///< orbit: its polar angle about the centre
  int turn_dir = 0;    ///< random-walk: the way it is turning away from something (+1 left, -1 right, 0)
  int food_timer = 0;  ///< food: steps until it is back after a meal (0: there)
  /// orbit: its radius about the centre, fixed by its start (made by make_arena, not saved).
  double orbit_radius_m = 0.0;
};

/// What the motor groups ask of the developing robot for one step (sim/motor.hpp makes it).
struct MotorCommand {
  double turn_rad_s = 0.0;  ///< counter-clockwise positive, clipped to max_turn_deg_s
  double speed_mps = 0.0;   ///< forward positive, clipped to max_speed_mps; a fixed robot ignores it
};

/// The drives' values (DriveParams), and what the last step did to them.
struct DriveState {
  double energy = 1.0;
  double pain = 0.0;
  double restless = 0.0;
  double wellbeing = 0.0;  ///< W of the values above (0 with the drives off)
};

/// What the developing robot did in the last step (for the drives and the measures).
struct RobotEvents {
  bool bumped = false;   ///< it pushed against the wall or a body
  int meals = 0;         ///< food it ate
  double moved_m = 0.0;  ///< distance it went
  bool still = false;    ///< it neither turned nor drove
};

/// What the developing robot has done since the run began (the measures take a trial's share).
struct RobotTotals {
  std::int64_t bumps = 0;
  std::int64_t meals = 0;
  double distance_m = 0.0;
};

/// The world's mutable state.
struct ArenaState {
  double heading_rad = 0.0;        ///< the developing robot's heading
  core::Vec2 robot_pos{};          ///< its centre (the arena's centre for a fixed robot)
  double start_heading_rad = 0.0;  ///< its heading at the run's start (robot.reset_pose = "each-trial")
  DriveState drives;
  RobotEvents events;  ///< of the last step (not saved: made anew by each step)
  RobotTotals totals;
  std::vector<Body> bodies;        ///< the enabled bodies, in ArenaParams::bodies order
  std::vector<int> body_params;    ///< for each, its index in ArenaParams::bodies
  std::vector<BodyMotion> motion;  ///< for each, its behaviour's memory
  /// For each body, the radius of its bounding circle (half its diagonal), and the developing robot's:
  /// fixed by the params, made by make_arena (not saved; a restored state is made by make_arena first).
  std::vector<double> radius_m;
  double robot_radius_m = 0.0;
  int trial = 0;      ///< the trial start_trial last began (from 1; 0 before the first)
  int leg_body = -1;  ///< index into bodies of the one that carries the legs (-1: none)
  Leg leg = Leg::kLeftward;
  int leg_steps = 0;            ///< steps taken in this leg
  double leg_travel_rad = 0.0;  ///< polar angle the leg body has swept around the centre this leg (signed)
  double leg_polar_rad = 0.0;   ///< its polar angle at the last step
  bool leg_done = false;        ///< set by step() when the leg body reached due south or max_leg_steps
};

/// A world with the developing robot at the centre facing `heading_rad`, every enabled body at its start and
/// the leg body at the start of the leftward leg.
ArenaState make_arena(const ArenaParams& params, double heading_rad);

/// Where and facing which way a body carrying the legs starts `leg` [paper]: due north on its path,
/// facing west (leftward) or east (rightward). The report draws the same pose.
Body leg_start_pose(const ArenaParams& params, const BodyParams& body, Leg leg);

/// Puts the leg body back due north for `leg` [paper]; the developing robot and other bodies stay.
void start_leg(const ArenaParams& params, ArenaState& state, Leg leg);

/// Trial `trial` (from 1) starts: each body is present when appear_trial <= trial and (vanish_trial is 0 or
/// trial < vanish_trial) and, for food, it is not eaten; a mobile robot with reset_pose "each-trial" goes
/// back to the centre facing start_heading_rad.
void start_trial(const ArenaParams& params, ArenaState& state, int trial);

/// True when body `params` is in the world during trial `trial`.
bool present_in(const BodyParams& params, int trial);

/// Where and facing which way body `body` starts: its configured pose; a panel faces the centre, an orbiter
/// faces along its circle.
Body start_pose(const ArenaParams& params, const BodyParams& body);

/// The box the camera sees of a body of `params` at `pos` heading `heading_rad` (a panel's size, or a
/// robot's).
Body body_box(const ArenaParams& params, const BodyParams& body, core::Vec2 pos, double heading_rad);

/// One step of dt_s: the developing robot turns at command.turn_rad_s (clipped to max_turn_deg_s) and, when
/// mobile, then drives at command.speed_mps (clipped to max_speed_mps) along its new heading, stopping at
/// contact with the wall or a solid body (a bump); eaten food counts down to its return (drawing its place
/// from `world`, the run's world stream); the robot eats the food within reach; the drives follow; then
/// each body follows its behaviour (drawing from `world` where a behaviour is random). Sets leg_done when the
/// leg is over.
void step(const ArenaParams& params, ArenaState& state, MotorCommand command, core::Rng& world);

/// The paper's turn-only step: step() with command {turn_rate_rad_s, 0}.
inline void step(const ArenaParams& params, ArenaState& state, double turn_rate_rad_s, core::Rng& world) {
  step(params, state, MotorCommand{turn_rate_rad_s, 0.0}, world);
}

/// W of the drive values in `state` under `params` (0 with the drives off).
double wellbeing(const DriveParams& params, const DriveState& state);

/// How far the robot at `pos` can go along `move` (a step's displacement) before its bounding circle meets
/// the wall or a present solid body's: the fraction t in [0, 1] of `move`. A body it already overlaps only
/// stops moves toward it.
double free_fraction(const ArenaParams& params, const ArenaState& state, core::Vec2 pos, core::Vec2 move);

/// Appends what the arena carries from step to step (the robot's pose and drives, every body's pose, gray
/// level and behaviour memory, food timers, the leg's progress), for checkpoints: bodies away from the
/// paper's legs keep moving across trials.
void save_arena(const ArenaState& state, core::ByteWriter& out);

/// Restores what save_arena wrote into a state made by make_arena from the same params; "" or what is wrong.
std::string restore_arena(ArenaState& state, core::ByteReader& in);

/// A wall follower's range readings against the wall, one per kRangeSensorDeg entry, capped at its
/// sensor_range_m (the wall only: the paper's decoy senses nothing else).
std::array<double, kRangeSensorDeg.size()> read_ranges(const ArenaParams& params, const WallFollowParams& wf,
                                                       const Body& body);

/// Bearing of body `index`'s centre from the developing robot (its position and heading), in (-pi, pi],
/// left positive.
double bearing_rad(const ArenaState& state, int index);

/// True when an enabled body of `params` carries the legs (the paper's moving decoy): only then does a trial's
/// score measure anything (docs/model.md, Measures); without one it is 0 every trial.
bool has_leg_body(const ArenaParams& params);

/// The index into state.bodies of the enabled body named `name`, or -1.
int find_body(const ArenaParams& params, const ArenaState& state, const std::string& name);

/// The distance along a ray from `origin` (inside the wall) in direction `dir_rad` to the wall.
double wall_range(double wall_radius_m, core::Vec2 origin, double dir_rad);

/// As wall_range, whose arithmetic this is, along the unit vector `dir` (its cosine and sine), for a caller
/// that has it already (the wall followers, the sonar's rays).
inline double wall_range_along(double wall_radius_m, core::Vec2 origin, core::Vec2 dir) {
  // |origin + t d| = R with |d| = 1: t = -o.d + sqrt((o.d)^2 - (|o|^2 - R^2)), the positive root.
  const double od = dot(origin, dir);
  const double c = dot(origin, origin) - wall_radius_m * wall_radius_m;
  return -od + std::sqrt(std::max(0.0, od * od - c));
}

/// A random walker's range readings (one per kRangeSensorDeg entry, capped at sensor_range_m): the nearest of
/// the wall, every other present solid body and the developing robot.
std::array<double, kRangeSensorDeg.size()> read_ranges_all(const ArenaParams& params, const ArenaState& state,
                                                           int index);

}  // namespace autotelic::sim
