#include "autotelic/sim/arena.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;

Body& decoy(ArenaState& s) { return s.bodies[s.leg_body]; }

// Runs one leg from its start with the developing robot still; returns the steps taken.
int run_leg(const ArenaParams& p, ArenaState& s, Leg leg, double& min_r, double& max_r) {
  start_leg(p, s, leg);
  core::Rng world(1, core::Stream::kWorld);
  while (!s.leg_done) {
    step(p, s, 0.0, world);
    const double r = core::norm(decoy(s).pos);
    min_r = std::min(min_r, r);
    max_r = std::max(max_r, r);
  }
  return s.leg_steps;
}

}  // namespace

TEST(Arena, LegOneStartsDueNorthFacingWestLegTwoFacingEast) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  EXPECT_DOUBLE_EQ(decoy(s).pos.x, 0.0);
  EXPECT_DOUBLE_EQ(decoy(s).pos.y, 1.5);
  EXPECT_DOUBLE_EQ(decoy(s).heading_rad, kPi);
  start_leg(p, s, Leg::kRightward);
  EXPECT_DOUBLE_EQ(decoy(s).pos.y, 1.5);
  EXPECT_DOUBLE_EQ(decoy(s).heading_rad, 0.0);
}

TEST(Arena, DecoyStaysNearItsPathRadiusOverWholeLegs) {
  const double kTolerance_m = 0.15;
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  double min_r = 10, max_r = 0;
  run_leg(p, s, Leg::kLeftward, min_r, max_r);
  run_leg(p, s, Leg::kRightward, min_r, max_r);
  EXPECT_GT(min_r, 1.5 - kTolerance_m);
  EXPECT_LT(max_r, 1.5 + kTolerance_m);
}

TEST(Arena, LeftwardLegGoesCounterClockwiseThroughWestAndEndsDueSouth) {
  const double kSouthTolerance_rad = 0.05;
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  bool passed_west = false;
  core::Rng world(1, core::Stream::kWorld);
  while (!s.leg_done) {
    step(p, s, 0.0, world);
    passed_west |= decoy(s).pos.x < -1.3 && std::abs(decoy(s).pos.y) < 0.2;
  }
  EXPECT_TRUE(passed_west);
  EXPECT_LT(s.leg_steps, p.max_leg_steps);
  EXPECT_NEAR(std::atan2(decoy(s).pos.y, decoy(s).pos.x), -kPi / 2, kSouthTolerance_rad);
}

TEST(Arena, RightwardLegGoesClockwiseThroughEastAndEndsDueSouth) {
  const double kSouthTolerance_rad = 0.05;
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  start_leg(p, s, Leg::kRightward);
  bool passed_east = false;
  core::Rng world(1, core::Stream::kWorld);
  while (!s.leg_done) {
    step(p, s, 0.0, world);
    passed_east |= decoy(s).pos.x > 1.3 && std::abs(decoy(s).pos.y) < 0.2;
  }
  EXPECT_TRUE(passed_east);
  EXPECT_LT(s.leg_steps, p.max_leg_steps);
  EXPECT_NEAR(std::atan2(decoy(s).pos.y, decoy(s).pos.x), -kPi / 2, kSouthTolerance_rad);
}

TEST(Arena, ATrialTakesAboutThreeHundredFiftySteps) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  double min_r = 10, max_r = 0;
  const int steps =
      run_leg(p, s, Leg::kLeftward, min_r, max_r) + run_leg(p, s, Leg::kRightward, min_r, max_r);
  EXPECT_GT(steps, 320);
  EXPECT_LT(steps, 380);
}

// The decoy is steered by what its range sensors read: moving the wall changes its path.
TEST(Arena, DecoyFollowsTheWallItSensesNotAScriptedCircle) {
  ArenaParams p;
  p.wall_radius_m = 2.4;  // the wall moves out by 0.4 m; the decoy keeps 0.9 m from it
  p.bodies[0].wall_follow.path_radius_m = 1.5;
  ArenaState s = make_arena(p, 0.0);
  const auto ranges = read_ranges(p, p.bodies[0].wall_follow, decoy(s));
  EXPECT_NEAR(ranges[4], 0.9, 1e-9);  // right-hand sensor, facing west at due north
  double min_r = 10, max_r = 0;
  run_leg(p, s, Leg::kLeftward, min_r, max_r);
  EXPECT_GT(min_r, 1.35);
  EXPECT_LT(max_r, 1.65);
}

TEST(Arena, ObstacleAheadTurnsTheDecoyAwayFromTheWall) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  decoy(s).pos = {0.0, 1.75};
  decoy(s).heading_rad = kPi / 2 - 0.2;  // nearly facing the wall, 0.25 m from it
  s.motion[s.leg_body].wall_range_m = read_ranges(p, p.bodies[0].wall_follow, decoy(s))[4];
  const double before = decoy(s).heading_rad;
  core::Rng world(1, core::Stream::kWorld);
  step(p, s, 0.0, world);
  EXPECT_GT(decoy(s).heading_rad, before);  // leftward leg: wall on the right, so it turns left
}

TEST(Arena, WallRangeFromTheCentreIsTheRadius) {
  EXPECT_NEAR(wall_range(2.0, {0, 0}, 0.3), 2.0, 1e-12);
  EXPECT_NEAR(wall_range(2.0, {0, 1.5}, kPi / 2), 0.5, 1e-12);
  EXPECT_NEAR(wall_range(2.0, {0, 1.5}, -kPi / 2), 3.5, 1e-12);
}

TEST(Arena, DevelopingRobotTurnIsCappedAtMaxRate) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  step(p, s, 100.0, world);
  EXPECT_NEAR(s.heading_rad, core::deg_to_rad(6.5), 1e-12);
}

TEST(Arena, BearingOfDecoyDueNorthFromAnEastFacingRobotIsLeftNinety) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  ASSERT_GE(s.leg_body, 0);
  EXPECT_NEAR(bearing_rad(s, s.leg_body), kPi / 2, 1e-12);
}

TEST(Arena, TheWorldIsItsEnabledBodiesInOrder) {
  ArenaParams p;
  EXPECT_EQ(make_arena(p, 0.0).bodies.size(), 1u);  // the stationary decoy is off by default
  p.bodies[1].enabled = true;
  const ArenaState s = make_arena(p, 0.0);
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.leg_body, 0);
  EXPECT_EQ(find_body(p, s, "decoy"), 0);
  EXPECT_EQ(find_body(p, s, "stationary_decoy"), 1);
  EXPECT_EQ(find_body(p, s, "nobody"), -1);
  EXPECT_DOUBLE_EQ(s.bodies[1].pos.x, p.bodies[1].x_m);
  EXPECT_FLOAT_EQ(s.bodies[1].gray, p.bodies[1].gray);
  EXPECT_DOUBLE_EQ(s.bodies[1].length_m, p.robot.length_m);  // every robot has the one shape
}

TEST(Arena, AStationaryBodyNeverMovesAndTheStepDrawsNothingFromTheWorldStream) {
  ArenaParams p;
  p.bodies[1].enabled = true;
  ArenaState s = make_arena(p, 0.0);
  const Body before = s.bodies[1];
  core::Rng world(3, core::Stream::kWorld);
  const core::Rng untouched = world;
  for (int k = 0; k < 500; ++k) step(p, s, 0.3, world);
  EXPECT_EQ(s.bodies[1].pos.x, before.pos.x);
  EXPECT_EQ(s.bodies[1].pos.y, before.pos.y);
  EXPECT_EQ(s.bodies[1].heading_rad, before.heading_rad);
  EXPECT_EQ(world, untouched);  // no behaviour of the paper's world is random
}

TEST(Arena, LegStartPoseIsWhereStartLegPutsTheDecoy) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  for (Leg leg : {Leg::kLeftward, Leg::kRightward}) {
    start_leg(p, s, leg);
    const Body b = leg_start_pose(p, p.bodies[0], leg);
    EXPECT_EQ(decoy(s).pos.x, b.pos.x);
    EXPECT_EQ(decoy(s).pos.y, b.pos.y);
    EXPECT_EQ(decoy(s).heading_rad, b.heading_rad);
  }
}

TEST(Arena, WithoutALegBodyALegEndsAtTrialSteps) {
  ArenaParams p;
  p.bodies[0].carries_legs = false;
  p.trial_steps =
      25;  // docs/how-to/drives.md: a trial is one leg of run.trial_steps (max_leg_steps is the legs')
  ArenaState s = make_arena(p, 0.0);
  EXPECT_EQ(s.leg_body, -1);
  core::Rng world(1, core::Stream::kWorld);
  int steps = 0;
  while (!s.leg_done) {
    step(p, s, 0.0, world);
    ++steps;
  }
  EXPECT_EQ(steps, 25);
}

namespace {

// An arena with the paper's decoy off and one body of `behaviour` at (x, y).
ArenaParams with_one(Behaviour behaviour, double x, double y) {
  ArenaParams p;
  p.bodies[0].enabled = false;
  p.bodies[0].carries_legs = false;
  BodyParams b;
  b.name = "it";
  b.behaviour = behaviour;
  b.x_m = x;
  b.y_m = y;
  p.bodies.push_back(b);
  return p;
}

}  // namespace

TEST(Behaviours, OrbitKeepsItsRadiusAndAngularSpeed) {
  ArenaParams p = with_one(Behaviour::kOrbit, 0.0, 1.2);
  p.bodies.back().angular_speed_deg_s = 6.0;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  double polar = std::atan2(s.bodies[0].pos.y, s.bodies[0].pos.x);
  for (int k = 0; k < 2000; ++k) {
    step(p, s, 0.0, world);
    const Body& b = s.bodies[0];
    EXPECT_NEAR(core::norm(b.pos), 1.2, 1e-9) << k;
    const double now = std::atan2(b.pos.y, b.pos.x);
    EXPECT_NEAR(core::wrap_angle(now - polar), core::deg_to_rad(6.0) * p.dt_s, 1e-9) << k;
    // It faces along its circle: its heading is a quarter turn ahead of its polar angle.
    EXPECT_NEAR(core::wrap_angle(b.heading_rad - now), kPi / 2, 1e-9) << k;
    polar = now;
  }
}

TEST(Behaviours, ARandomWalkerStaysInsideAndClearOfOthersOverALongRun) {
  ArenaParams p = with_one(Behaviour::kRandomWalk, 0.9, 0.0);
  BodyParams post;
  post.name = "post";
  post.behaviour = Behaviour::kStationary;
  post.x_m = -0.8;
  post.y_m = 0.6;
  p.bodies.push_back(post);
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(7, core::Stream::kWorld);
  const double r = 0.5 * std::hypot(p.robot.length_m, p.robot.width_m);
  double travelled = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const core::Vec2 before = s.bodies[0].pos;
    step(p, s, 0.3, world);
    const Body& w = s.bodies[0];
    travelled += core::norm(w.pos - before);
    ASSERT_LT(core::norm(w.pos) + r, p.wall_radius_m) << "step " << k;      // inside the wall
    ASSERT_GT(core::norm(w.pos), 2 * r) << "step " << k;                    // clear of the developing robot
    ASSERT_GT(core::norm(w.pos - s.bodies[1].pos), 2 * r) << "step " << k;  // clear of the post
  }
  EXPECT_GT(travelled, 100.0);  // it does walk (0.027 m a step when free)
}

TEST(Behaviours, ARandomWalkIsTheWorldStreamsAndOnlyIts) {
  const ArenaParams p = with_one(Behaviour::kRandomWalk, 0.9, 0.0);
  ArenaState a = make_arena(p, 0.0), b = make_arena(p, 0.0), c = make_arena(p, 0.0);
  core::Rng ra(3, core::Stream::kWorld), rb(3, core::Stream::kWorld), rc(4, core::Stream::kWorld);
  for (int k = 0; k < 500; ++k) {
    step(p, a, 0.0, ra);
    step(p, b, 0.0, rb);
    step(p, c, 0.0, rc);
  }
  EXPECT_EQ(a.bodies[0].pos.x, b.bodies[0].pos.x);
  EXPECT_EQ(a.bodies[0].heading_rad, b.bodies[0].heading_rad);
  EXPECT_NE(a.bodies[0].pos.x, c.bodies[0].pos.x);
}

TEST(Behaviours, FlickerStaysInItsGrayRangeAndChangesEveryStep) {
  ArenaParams p = with_one(Behaviour::kFlicker, 1.8, 0.0);
  p.bodies.back().shape = Shape::kPanel;
  p.bodies.back().gray_lo = 0.3f;
  p.bodies.back().gray_hi = 0.7f;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(2, core::Stream::kWorld);
  float last = -1.0f, lo = 1.0f, hi = 0.0f;
  const core::Vec2 where = s.bodies[0].pos;
  for (int k = 0; k < 5000; ++k) {
    step(p, s, 0.0, world);
    const float g = s.bodies[0].gray;
    EXPECT_GE(g, 0.3f);
    EXPECT_LE(g, 0.7f);
    EXPECT_NE(g, last) << k;
    last = g;
    lo = std::min(lo, g);
    hi = std::max(hi, g);
  }
  EXPECT_LT(lo, 0.31f);  // it spans its range
  EXPECT_GT(hi, 0.69f);
  EXPECT_EQ(s.bodies[0].pos.x, where.x);  // and never moves
}

TEST(Behaviours, APanelFacesTheCentre) {
  ArenaParams p = with_one(Behaviour::kStationary, 0.0, 1.8);
  p.bodies.back().shape = Shape::kPanel;
  const ArenaState s = make_arena(p, 0.0);
  EXPECT_NEAR(std::cos(s.bodies[0].heading_rad), -1.0, 1e-12);  // its width runs east-west, its face south
  EXPECT_DOUBLE_EQ(s.bodies[0].length_m, 0.5);
}

TEST(Behaviours, ABodyIsThereOnlyInItsTrials) {
  ArenaParams p = with_one(Behaviour::kOrbit, 0.0, 1.2);
  p.bodies.back().appear_trial = 3;
  p.bodies.back().vanish_trial = 5;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  for (int trial = 1; trial <= 6; ++trial) {
    start_trial(p, s, trial);
    const core::Vec2 before = s.bodies[0].pos;
    step(p, s, 0.0, world);
    const bool there = trial >= 3 && trial < 5;
    EXPECT_EQ(s.bodies[0].present, there) << trial;
    EXPECT_EQ(before.x != s.bodies[0].pos.x, there) << trial;  // away, it does not move either
  }
}

TEST(Behaviours, NamesParseBackAndUnknownOnesAreRefused) {
  for (Behaviour b : {Behaviour::kWallFollow, Behaviour::kStationary, Behaviour::kOrbit,
                      Behaviour::kRandomWalk, Behaviour::kFlicker}) {
    Behaviour back = Behaviour::kStationary;
    ASSERT_TRUE(parse_behaviour(behaviour_name(b), back));
    EXPECT_EQ(back, b);
  }
  Shape shape;
  EXPECT_TRUE(parse_shape("panel", shape));
  EXPECT_EQ(shape, Shape::kPanel);
  EXPECT_FALSE(parse_shape("cube", shape));
  Behaviour b;
  EXPECT_FALSE(parse_behaviour("dance", b));
  EXPECT_EQ(behaviour_names(), "wall-follow, stationary, orbit, random-walk, flicker");
}

TEST(Memos, AStepLeavesEachBodysHeadingUnitAndTheLegBodysPolarAngleExact) {
  ArenaParams p;
  BodyParams walker;
  walker.name = "walker";
  walker.behaviour = Behaviour::kRandomWalk;
  walker.x_m = 0.2;
  walker.y_m = -0.9;
  p.bodies = {paper_decoy(), walker};
  ArenaState s = make_arena(p, 0.3);
  core::Rng world(1, core::Stream::kWorld);
  for (int t = 0; t < 200; ++t) {
    step(p, s, 0.4, world);
    for (const Body& b : s.bodies) {
      const core::Vec2 u = core::unit(b.heading_rad);
      ASSERT_EQ(b.unit_for, b.heading_rad);
      ASSERT_EQ(heading_unit(b).x, u.x);
      ASSERT_EQ(heading_unit(b).y, u.y);
    }
    ASSERT_EQ(polar_angle(decoy(s)), std::atan2(decoy(s).pos.y, decoy(s).pos.x));
  }
}

TEST(Memos, AStaleMemoIsNotUsed) {
  Body b{{1.0, 2.0}, 0.5, 0.44, 0.33, 1.0f, true};
  remember_heading_unit(b);
  remember_polar_angle(b);
  b.heading_rad = 0.7;  // moved on without a new memo
  b.pos = {-1.0, 0.5};
  EXPECT_EQ(heading_unit(b).x, std::cos(0.7));
  EXPECT_EQ(heading_unit(b).y, std::sin(0.7));
  EXPECT_EQ(polar_angle(b), std::atan2(0.5, -1.0));
  // -0 and +0 are different bits: a memo made for one does not serve the other.
  b.heading_rad = 0.0;
  remember_heading_unit(b);
  b.heading_rad = -0.0;
  EXPECT_TRUE(std::signbit(heading_unit(b).y));
}

namespace {

// A mobile robot alone in the paper's arena (no decoy), at the centre facing `heading_rad`.
ArenaParams mobile_params() {
  ArenaParams p;
  p.mobile.mobile = true;
  p.bodies[0].enabled = false;  // the decoy: a mobile robot's world has no legs
  return p;
}

BodyParams food_at(const std::string& name, double x, double y) {
  BodyParams b;
  b.name = name;
  b.shape = Shape::kFood;
  b.behaviour = Behaviour::kStationary;
  b.x_m = x;
  b.y_m = y;
  return b;
}

double robot_radius(const ArenaParams& p) { return 0.5 * std::hypot(p.robot.length_m, p.robot.width_m); }

}  // namespace

TEST(Mobile, ForwardIntoTheWallStopsAtContactAndBumpsEachStepItPushes) {
  const ArenaParams p = mobile_params();
  ArenaState s = make_arena(p, 0.0);  // facing east
  core::Rng world(1, core::Stream::kWorld);
  const double contact = p.wall_radius_m - robot_radius(p);  // 2 - 0.275
  int steps = 0;
  while (!s.events.bumped && steps < 1000) {
    step(p, s, MotorCommand{0.0, p.mobile.max_speed_mps}, world);
    ++steps;
  }
  ASSERT_TRUE(s.events.bumped);
  // 0.03 m a step: 57 free steps reach 1.71 m, the 58th stops at contact, 1.725 m, and is a bump.
  EXPECT_EQ(steps, 58);
  EXPECT_NEAR(s.robot_pos.x, contact, 1e-12);
  EXPECT_NEAR(s.robot_pos.y, 0.0, 1e-15);
  EXPECT_NEAR(s.events.moved_m, contact - 57 * 0.03, 1e-12);
  for (int k = 0; k < 5; ++k) {  // pushing on: one bump a step, no motion
    step(p, s, MotorCommand{0.0, p.mobile.max_speed_mps}, world);
    EXPECT_TRUE(s.events.bumped);
    EXPECT_EQ(s.events.moved_m, 0.0);
    EXPECT_NEAR(s.robot_pos.x, contact, 1e-12);
  }
  step(p, s, MotorCommand{0.0, -p.mobile.max_speed_mps}, world);  // backing away is free
  EXPECT_FALSE(s.events.bumped);
  EXPECT_NEAR(s.robot_pos.x, contact - 0.03, 1e-12);
}

TEST(Mobile, ATurnInPlaceMovesNothing) {
  const ArenaParams p = mobile_params();
  ArenaState s = make_arena(p, 0.3);
  core::Rng world(1, core::Stream::kWorld);
  for (int k = 0; k < 20; ++k) {
    step(p, s, MotorCommand{core::deg_to_rad(65.0), 0.0}, world);
    EXPECT_EQ(s.robot_pos.x, 0.0);
    EXPECT_EQ(s.robot_pos.y, 0.0);
    EXPECT_FALSE(s.events.bumped);
    EXPECT_FALSE(s.events.still);
    EXPECT_EQ(s.events.moved_m, 0.0);
  }
  EXPECT_NEAR(s.heading_rad, core::wrap_angle(0.3 + 20 * 0.1 * core::deg_to_rad(65.0)), 1e-12);
  step(p, s, MotorCommand{0.0, 0.0}, world);
  EXPECT_TRUE(s.events.still);
}

TEST(Mobile, AFixedRobotIgnoresTheDriveGroup) {
  ArenaParams p = mobile_params();
  p.mobile.mobile = false;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  step(p, s, MotorCommand{0.0, 0.3}, world);
  EXPECT_EQ(s.robot_pos.x, 0.0);
  EXPECT_TRUE(s.events.still);
}

TEST(Mobile, ItStopsAtContactWithASolidBodyAndDrivesOverFood) {
  ArenaParams p = mobile_params();
  BodyParams box = paper_stationary_decoy();
  box.enabled = true;
  box.x_m = 1.0;
  box.y_m = 0.0;
  p.bodies = {box, food_at("food", 0.0, 1.0)};
  p.food.reach_m = 0.01;  // not eaten on the way: this test drives over it
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  for (int k = 0; k < 100; ++k) step(p, s, MotorCommand{0.0, 0.3}, world);
  EXPECT_NEAR(s.robot_pos.x, 1.0 - 2 * robot_radius(p), 1e-12);  // two Pioneers' bounding circles touch
  EXPECT_TRUE(s.events.bumped);
  // North toward the food: nothing stops it there.
  ArenaState n = make_arena(p, 0.5 * kPi);
  for (int k = 0; k < 40; ++k) step(p, n, MotorCommand{0.0, 0.3}, world);
  EXPECT_NEAR(n.robot_pos.y, 1.2, 1e-9);
  EXPECT_FALSE(n.events.bumped);
}

TEST(Food, WithinReachItVanishesAndComesBackAfterItsStepsClearOfEverything) {
  ArenaParams p = mobile_params();
  BodyParams box = paper_stationary_decoy();
  box.enabled = true;
  p.bodies = {box, food_at("food", 0.3, 0.0)};  // within the 0.35 m reach of the robot at the centre
  p.food.respawn_steps = 5;
  p.drives.enabled = true;
  p.drives.energy_start = 0.5;
  ArenaState s = make_arena(p, kPi);  // facing away
  start_trial(p, s, 1);
  core::Rng world(3, core::Stream::kWorld);
  step(p, s, MotorCommand{}, world);
  EXPECT_EQ(s.events.meals, 1);
  EXPECT_FALSE(s.bodies[1].present);
  EXPECT_DOUBLE_EQ(s.drives.energy, 0.5 - p.drives.energy_decay + p.drives.food_energy);
  for (int k = 0; k < 4; ++k) {  // away for respawn_steps steps
    step(p, s, MotorCommand{}, world);
    EXPECT_FALSE(s.bodies[1].present) << "step " << k + 2;
    EXPECT_EQ(s.events.meals, 0);
  }
  step(p, s, MotorCommand{}, world);  // the fifth step after the meal: back
  ASSERT_TRUE(s.bodies[1].present);
  const core::Vec2 at = s.bodies[1].pos;
  EXPECT_NE(at.x, 0.3);
  const double food_r = 0.5 * std::hypot(0.2, 0.2);
  EXPECT_LT(core::norm(at) + food_r, p.wall_radius_m);
  EXPECT_GT(core::norm(at - s.robot_pos), p.food.reach_m);
  EXPECT_GT(core::norm(at - s.bodies[0].pos), food_r + robot_radius(p));
  // The place comes from the world stream: the same seed, the same place.
  ArenaState t = make_arena(p, kPi);
  start_trial(p, t, 1);
  core::Rng again(3, core::Stream::kWorld);
  for (int k = 0; k < 6; ++k) step(p, t, MotorCommand{}, again);
  EXPECT_EQ(t.bodies[1].pos.x, at.x);
  EXPECT_EQ(t.bodies[1].pos.y, at.y);
}

TEST(Food, EatenFoodStaysGoneAcrossATrialStartUntilItsTimeIsUp) {
  ArenaParams p = mobile_params();
  p.bodies = {food_at("food", 0.3, 0.0)};
  p.food.respawn_steps = 10;
  ArenaState s = make_arena(p, 0.0);
  start_trial(p, s, 1);
  core::Rng world(3, core::Stream::kWorld);
  step(p, s, MotorCommand{}, world);
  ASSERT_FALSE(s.bodies[0].present);
  start_trial(p, s, 2);
  EXPECT_FALSE(s.bodies[0].present);
}

TEST(Mobile, ResetPoseEachTrialPutsTheRobotBackNeverKeepsIt) {
  ArenaParams p = mobile_params();
  ArenaState s = make_arena(p, 0.25);
  core::Rng world(1, core::Stream::kWorld);
  for (int k = 0; k < 10; ++k) step(p, s, MotorCommand{0.5, 0.3}, world);
  const core::Vec2 moved = s.robot_pos;
  start_trial(p, s, 2);
  EXPECT_EQ(s.robot_pos.x, moved.x);  // never (the default)
  p.mobile.reset_pose = ResetPose::kEachTrial;
  start_trial(p, s, 3);
  EXPECT_EQ(s.robot_pos.x, 0.0);
  EXPECT_EQ(s.robot_pos.y, 0.0);
  EXPECT_DOUBLE_EQ(s.heading_rad, 0.25);
}

TEST(Mobile, WithoutALegBodyALegIsTrialStepsLong) {
  ArenaParams p = mobile_params();
  p.trial_steps = 7;
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  for (int k = 0; k < 6; ++k) {
    step(p, s, MotorCommand{}, world);
    EXPECT_FALSE(s.leg_done);
  }
  step(p, s, MotorCommand{}, world);
  EXPECT_TRUE(s.leg_done);
}

TEST(Mobile, BearingsAreFromTheRobotWhereItIs) {
  ArenaParams p = mobile_params();
  BodyParams box = paper_stationary_decoy();
  box.enabled = true;
  box.x_m = 1.0;
  box.y_m = 1.0;
  p.bodies = {box};
  ArenaState s = make_arena(p, 0.0);
  s.robot_pos = {1.0, 0.0};
  s.heading_rad = 0.0;  // facing east; the body is due north of it: 90 degrees left
  EXPECT_NEAR(bearing_rad(s, 0), 0.5 * kPi, 1e-15);
  s.heading_rad = 0.5 * kPi;
  EXPECT_NEAR(bearing_rad(s, 0), 0.0, 1e-15);
  s.robot_pos = {0.0, 0.0};  // from the centre it is 45 degrees to the right of north
  EXPECT_NEAR(bearing_rad(s, 0), -0.25 * kPi, 1e-15);
}

TEST(Mobile, SaveAndRestoreCarryThePoseTheDrivesAndTheFoodTimers) {
  ArenaParams p = mobile_params();
  p.bodies = {food_at("a", 0.3, 0.0), food_at("b", -1.0, 0.5)};
  p.drives.enabled = true;
  ArenaState s = make_arena(p, 0.1);
  start_trial(p, s, 1);
  core::Rng world(5, core::Stream::kWorld);
  for (int k = 0; k < 30; ++k) step(p, s, MotorCommand{0.3, 0.2}, world);
  core::ByteWriter out;
  save_arena(s, out);
  ArenaState r = make_arena(p, 0.0);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_arena(r, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  core::Rng w2 = world;
  for (int k = 0; k < 400; ++k) {
    step(p, s, MotorCommand{0.3, 0.25}, world);
    step(p, r, MotorCommand{0.3, 0.25}, w2);
  }
  EXPECT_EQ(s.robot_pos.x, r.robot_pos.x);
  EXPECT_EQ(s.robot_pos.y, r.robot_pos.y);
  EXPECT_EQ(s.heading_rad, r.heading_rad);
  EXPECT_EQ(s.drives.energy, r.drives.energy);
  EXPECT_EQ(s.drives.pain, r.drives.pain);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(s.bodies[i].pos.x, r.bodies[i].pos.x);
    EXPECT_EQ(s.bodies[i].present, r.bodies[i].present);
    EXPECT_EQ(s.motion[i].food_timer, r.motion[i].food_timer);
  }
}

TEST(Drives, TheirRulesStepByStepOnAScriptedPath) {
  ArenaParams p = mobile_params();
  p.drives.enabled = true;
  p.drives.energy_start = 0.2;
  p.drives.energy_decay = 0.01;
  p.drives.pain_decay = 0.25;
  p.drives.restless_rate = 0.1;
  p.drives.restless_decay = 0.3;
  p.drives.w_energy = 2.0;
  p.drives.w_pain = 0.5;
  p.drives.w_restless = 1.5;
  ArenaState s = make_arena(p, 0.0);
  EXPECT_DOUBLE_EQ(s.drives.wellbeing, 2.0 * 0.2);
  core::Rng world(1, core::Stream::kWorld);
  s.robot_pos = {p.wall_radius_m - robot_radius(p), 0.0};  // against the wall, facing it
  double energy = 0.2, pain = 0.0, restless = 0.0;
  // The script: push (a bump), stand still three times, turn twice, push again, then 25 still steps.
  struct Move {
    MotorCommand command;
    bool bump, still;
  };
  std::vector<Move> script = {
      {{0.0, 0.3}, true, false},  {{}, false, true},           {{}, false, true},        {{}, false, true},
      {{0.5, 0.0}, false, false}, {{-0.5, 0.0}, false, false}, {{0.0, 0.3}, true, false}};
  for (int k = 0; k < 25; ++k) script.push_back({{}, false, true});
  for (std::size_t k = 0; k < script.size(); ++k) {
    const Move& m = script[k];
    // Push once more after turning away and back: heading back to 0 by the two opposite turns.
    step(p, s, m.command, world);
    energy = std::max(0.0, energy - 0.01);
    pain = m.bump ? 1.0 : std::max(0.0, pain - 0.25);
    restless = m.still ? std::min(1.0, restless + 0.1) : std::max(0.0, restless - 0.3);
    ASSERT_EQ(s.events.bumped, m.bump) << "step " << k;
    ASSERT_EQ(s.events.still, m.still) << "step " << k;
    EXPECT_NEAR(s.drives.energy, energy, 1e-12) << "step " << k;
    EXPECT_NEAR(s.drives.pain, pain, 1e-12) << "step " << k;
    EXPECT_NEAR(s.drives.restless, restless, 1e-12) << "step " << k;
    EXPECT_NEAR(s.drives.wellbeing, 2.0 * energy - 0.5 * pain - 1.5 * restless, 1e-12) << "step " << k;
  }
  EXPECT_EQ(s.drives.energy, 0.0);    // 32 steps of 0.01 from 0.2: starving, clamped at 0
  EXPECT_EQ(s.drives.restless, 1.0);  // 25 still steps: clamped at 1
}

TEST(Drives, OffTheyStayPutAndWellBeingIsZero) {
  ArenaParams p = mobile_params();
  ArenaState s = make_arena(p, 0.0);
  core::Rng world(1, core::Stream::kWorld);
  for (int k = 0; k < 10; ++k) step(p, s, MotorCommand{}, world);
  EXPECT_EQ(s.drives.energy, 1.0);
  EXPECT_EQ(s.drives.restless, 0.0);
  EXPECT_EQ(s.drives.wellbeing, 0.0);
}
