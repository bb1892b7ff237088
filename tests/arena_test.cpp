#include "autotelic/sim/arena.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
  EXPECT_NEAR(decoy_bearing_rad(s), kPi / 2, 1e-12);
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

TEST(Arena, WithoutALegBodyLegsEndAtTheirStepLimit) {
  ArenaParams p;
  p.bodies[0].carries_legs = false;
  p.max_leg_steps = 25;
  ArenaState s = make_arena(p, 0.0);
  EXPECT_EQ(s.leg_body, -1);
  core::Rng world(1, core::Stream::kWorld);
  int steps = 0;
  while (!s.leg_done) {
    step(p, s, 0.0, world);
    ++steps;
  }
  EXPECT_EQ(steps, 25);
  EXPECT_EQ(decoy_bearing_rad(s), 0.0);
}
