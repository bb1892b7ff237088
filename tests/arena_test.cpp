#include "autotelic/sim/arena.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;

// Runs one leg from its start with the developing robot still; returns the steps taken.
int run_leg(const ArenaParams& p, ArenaState& s, Leg leg, double& min_r, double& max_r) {
  start_leg(p, s, leg);
  while (!s.leg_done) {
    step(p, s, 0.0);
    const double r = core::norm(s.decoy.pos);
    min_r = std::min(min_r, r);
    max_r = std::max(max_r, r);
  }
  return s.leg_steps;
}

}  // namespace

TEST(Arena, LegOneStartsDueNorthFacingWestLegTwoFacingEast) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  EXPECT_DOUBLE_EQ(s.decoy.pos.x, 0.0);
  EXPECT_DOUBLE_EQ(s.decoy.pos.y, 1.5);
  EXPECT_DOUBLE_EQ(s.decoy.heading_rad, kPi);
  start_leg(p, s, Leg::kRightward);
  EXPECT_DOUBLE_EQ(s.decoy.pos.y, 1.5);
  EXPECT_DOUBLE_EQ(s.decoy.heading_rad, 0.0);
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
  while (!s.leg_done) {
    step(p, s, 0.0);
    passed_west |= s.decoy.pos.x < -1.3 && std::abs(s.decoy.pos.y) < 0.2;
  }
  EXPECT_TRUE(passed_west);
  EXPECT_LT(s.leg_steps, p.max_leg_steps);
  EXPECT_NEAR(std::atan2(s.decoy.pos.y, s.decoy.pos.x), -kPi / 2, kSouthTolerance_rad);
}

TEST(Arena, RightwardLegGoesClockwiseThroughEastAndEndsDueSouth) {
  const double kSouthTolerance_rad = 0.05;
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  start_leg(p, s, Leg::kRightward);
  bool passed_east = false;
  while (!s.leg_done) {
    step(p, s, 0.0);
    passed_east |= s.decoy.pos.x > 1.3 && std::abs(s.decoy.pos.y) < 0.2;
  }
  EXPECT_TRUE(passed_east);
  EXPECT_LT(s.leg_steps, p.max_leg_steps);
  EXPECT_NEAR(std::atan2(s.decoy.pos.y, s.decoy.pos.x), -kPi / 2, kSouthTolerance_rad);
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
  p.decoy.path_radius_m = 1.5;
  ArenaState s = make_arena(p, 0.0);
  const auto ranges = read_ranges(p, s.decoy);
  EXPECT_NEAR(ranges[4], 0.9, 1e-9);  // right-hand sensor, facing west at due north
  double min_r = 10, max_r = 0;
  run_leg(p, s, Leg::kLeftward, min_r, max_r);
  EXPECT_GT(min_r, 1.35);
  EXPECT_LT(max_r, 1.65);
}

TEST(Arena, ObstacleAheadTurnsTheDecoyAwayFromTheWall) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  s.decoy.pos = {0.0, 1.75};
  s.decoy.heading_rad = kPi / 2 - 0.2;  // nearly facing the wall, 0.25 m from it
  s.wall_range_m = read_ranges(p, s.decoy)[4];
  const double before = s.decoy.heading_rad;
  step(p, s, 0.0);
  EXPECT_GT(s.decoy.heading_rad, before);  // leftward leg: wall on the right, so it turns left
}

TEST(Arena, WallRangeFromTheCentreIsTheRadius) {
  EXPECT_NEAR(wall_range(2.0, {0, 0}, 0.3), 2.0, 1e-12);
  EXPECT_NEAR(wall_range(2.0, {0, 1.5}, kPi / 2), 0.5, 1e-12);
  EXPECT_NEAR(wall_range(2.0, {0, 1.5}, -kPi / 2), 3.5, 1e-12);
}

TEST(Arena, DevelopingRobotTurnIsCappedAtMaxRate) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  step(p, s, 100.0);
  EXPECT_NEAR(s.heading_rad, core::deg_to_rad(6.5), 1e-12);
}

TEST(Arena, BearingOfDecoyDueNorthFromAnEastFacingRobotIsLeftNinety) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  EXPECT_NEAR(decoy_bearing_rad(s), kPi / 2, 1e-12);
}

TEST(Arena, StationaryDecoyIsSeenOnlyWhenEnabled) {
  ArenaParams p;
  ArenaState s = make_arena(p, 0.0);
  Body bodies[2];
  EXPECT_EQ(visible_bodies(p, s, bodies), 1);
  p.stationary.enabled = true;
  EXPECT_EQ(visible_bodies(p, s, bodies), 2);
  EXPECT_DOUBLE_EQ(bodies[1].pos.x, p.stationary.x_m);
  EXPECT_FLOAT_EQ(bodies[1].gray, p.stationary.gray);
}
