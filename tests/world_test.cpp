// The world as the step sees it (sim/world.hpp): observe renders S_t, act turns and moves, and the camera's
// per-body facts agree with the arena's.

#include "autotelic/sim/world.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "autotelic/sim/motor.hpp"

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;

World facing_north_with_both_decoys() {
  ArenaParams arena;
  arena.bodies[1].enabled = true;
  return make_world(arena, CameraParams{}, kPi / 2);  // the decoy starts due north: dead ahead
}

}  // namespace

TEST(World, ObserveRendersTheDecoyAheadIntoTheImage) {
  World w = facing_north_with_both_decoys();
  core::Rng rng(1, core::Stream::kWorld);
  observe(w, rng);
  float mass = 0.0f;
  for (float v : w.frame.image.data) mass += v;
  EXPECT_GT(mass, 0.0f);
  EXPECT_TRUE(decoy_in_view(w));
  EXPECT_NEAR(seen_decoy_bearing_rad(w), 0.0, 1e-12);
}

TEST(World, TheCamerasBearingsAreTheArenasBearings) {
  World w = facing_north_with_both_decoys();
  core::Rng rng(1, core::Stream::kWorld);
  for (int k = 0; k < 300; ++k) {
    observe(w, rng);
    for (int b = 0; b < static_cast<int>(w.state.bodies.size()); ++b) {
      EXPECT_EQ(seen_bearing_rad(w, b), bearing_rad(w.state, b)) << "step " << k << " body " << b;
    }
    act(w, k % 9, rng);
  }
}

TEST(World, ActTurnsTheRobotByItsMotorLevel) {
  World w = facing_north_with_both_decoys();
  core::Rng rng(1, core::Stream::kWorld);
  const double before = w.state.heading_rad;
  act(w, 0, rng);  // fast left
  EXPECT_NEAR(w.state.heading_rad - before, w.arena.dt_s * motor_turn_rate_rad_s(0, w.arena.max_turn_deg_s),
              1e-12);
  const double still = w.state.heading_rad;
  act(w, kStopLevel, rng);
  EXPECT_EQ(w.state.heading_rad, still);
}

TEST(World, ABodyBehindTheRobotIsNotInView) {
  World w = facing_north_with_both_decoys();
  core::Rng rng(1, core::Stream::kWorld);
  observe(w, rng);
  EXPECT_FALSE(in_view(w, 1));  // the stationary decoy at (1, 0) m is 90 degrees right, outside the lens
  w.state.heading_rad = 0.0;    // face east, toward it
  observe(w, rng);
  EXPECT_TRUE(in_view(w, 1));
  EXPECT_FALSE(decoy_in_view(w));  // and the decoy, due north, is now 90 degrees left
}
