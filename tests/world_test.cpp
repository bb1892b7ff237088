// The world as the step sees it (sim/world.hpp): observe renders S_t, act turns and moves, and the camera's
// per-body facts agree with the arena's.

#include "autotelic/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <utility>

#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/sonar.hpp"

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

// A mobile robot off the centre (docs/how-to/drives.md): the camera and the sonar ride on it. Robot at (1,
// 0.5) facing north, one box at (0.5, 1.2): by hand its bearing is atan2(0.7, -0.5) - pi/2 = 0.6202 rad (35.5
// degrees left); from the centre it would be atan2(1.2, 0.5) - pi/2 = -0.3948 rad (22.6 degrees right).
namespace {

World off_centre_robot_and_one_box() {
  ArenaParams arena;
  BodyParams box = paper_stationary_decoy();
  box.enabled = true;
  box.x_m = 0.5;
  box.y_m = 1.2;
  arena.bodies = {box};
  arena.mobile.mobile = true;
  SensesParams senses;
  senses.names = {"camera", "sonar"};
  World w = make_world(arena, CameraParams{}, senses, kPi / 2);
  w.state.robot_pos = {1.0, 0.5};
  return w;
}

// The ray (of CameraParams::rays, clockwise from the lens's left edge) whose span holds `bearing_rad`.
int ray_at(const CameraParams& p, double bearing_rad) {
  const double fov = p.fov_deg * kPi / 180.0;
  return static_cast<int>(std::floor((0.5 * fov - bearing_rad) / (fov / p.rays)));
}

}  // namespace

TEST(World, AnOffCentreRobotSeesABodyAtItsOwnBearing) {
  World w = off_centre_robot_and_one_box();
  core::Rng rng(1, core::Stream::kWorld);
  observe(w, rng);
  const double by_hand = std::atan2(1.2 - 0.5, 0.5 - 1.0) - kPi / 2;
  EXPECT_NEAR(by_hand, 0.6202494859828215, 1e-12);
  EXPECT_NEAR(seen_bearing_rad(w, 0), by_hand, 1e-12);
  ASSERT_TRUE(in_view(w, 0));
  // Its centre's ray is ray 32 of 160, gray column 8 of 40 (four rays a column); the ray where the centre
  // would put it, and the gray column there, show nothing.
  const int ray = ray_at(w.camera, by_hand), from_centre = ray_at(w.camera, -0.3947911196997615);
  EXPECT_EQ(ray, 32);
  EXPECT_EQ(from_centre, 110);
  EXPECT_EQ(w.frame.column_body[ray], 0);
  EXPECT_EQ(w.frame.column_body[from_centre], -1);
  const int per_column = w.camera.rays / w.camera.width;
  const auto column_mass = [&](int col) {
    float mass = 0.0f;
    for (int r = 0; r < w.frame.image.height; ++r) mass += w.frame.image.at(col, r);
    return mass;
  };
  EXPECT_GT(column_mass(ray / per_column), 0.0f);
  EXPECT_EQ(column_mass(from_centre / per_column), 0.0f);
  EXPECT_EQ(column_mass(w.camera.width - 1), 0.0f);  // 60 degrees right: only the wall, unpainted
}

TEST(World, AnOffCentreRobotsSonarReadsTheWallFromWhereItIs) {
  World w = off_centre_robot_and_one_box();
  core::Rng rng(1, core::Stream::kWorld);
  observe(w, rng);
  const std::span<const float> sonar = bank_cells(std::as_const(w), 1);
  ASSERT_EQ(sonar.size(), static_cast<std::size_t>(kSonarCells));
  // Cells 0 and 15 face east (-90 degrees from north). From (1, 0.5) along angle t the wall is
  // -(cos t + 0.5 sin t) + sqrt((cos t + 0.5 sin t)^2 + 2.75) away, falling with t up to atan(0.5): the
  // nearest of the cone's five rays (-7.5 to 7.5 degrees) is its left edge, t = 7.5 degrees, 0.9097 m.
  const double t = 7.5 * kPi / 180.0, od = std::cos(t) + 0.5 * std::sin(t);
  const double by_hand = -od + std::sqrt(od * od + 2.75);
  EXPECT_NEAR(by_hand, wall_range_along(w.arena.wall_radius_m, w.state.robot_pos, core::unit(t)), 1e-12);
  EXPECT_NEAR(by_hand, 0.9097, 1e-4);
  const double max_m = w.senses.sonar_ring.max_range_m;
  constexpr double kCellTol = 1e-6;  // a cell is a float
  EXPECT_NEAR(sonar[0], 1.0 - by_hand / max_m, kCellTol);
  EXPECT_NEAR(sonar[15], 1.0 - by_hand / max_m, kCellTol);
  // Cell 5 (30 degrees left, its cone 22.5 to 37.5) faces the box, 0.86 m centre to centre: its near face is
  // nearer than that and no nearer than the centre less half the box's diagonal.
  const double centre_m = std::hypot(0.5, 0.7), half_diagonal_m = 0.5 * std::hypot(0.44, 0.33);
  const double cell5_m = (1.0 - sonar[5]) * max_m;
  EXPECT_LT(cell5_m, centre_m);
  EXPECT_GT(cell5_m, centre_m - half_diagonal_m - kCellTol * max_m);
}
