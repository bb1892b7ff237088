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
