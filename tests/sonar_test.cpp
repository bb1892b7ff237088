#include "autotelic/sim/senses/sonar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/geometry.hpp"

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWall_m = 2.0;  // the paper's wall
// A cell is a float: a double range turned into one is within this of its exact value.
constexpr double kCellTol = 1e-6;

// A Pioneer's box (0.44 x 0.33 m) at `pos`, its length along `heading_rad`.
Body pioneer(core::Vec2 pos, double heading_rad, float gray = 1.0f) {
  Body b;
  b.pos = pos;
  b.heading_rad = heading_rad;
  b.length_m = RobotShape{}.length_m;
  b.width_m = RobotShape{}.width_m;
  b.gray = gray;
  return b;
}

using Cells = std::array<float, kSonarCells>;

Cells sense(const SonarParams& p, double wall_m, core::Vec2 eye, double heading_rad,
            std::span<const Body> bodies) {
  Cells out{};
  core::Rng rng(1, core::Stream::kWorld);
  sense_sonar(p, wall_m, eye, heading_rad, bodies, rng, out);
  return out;
}

// The sonar by its definition, ray by ray from angles: each ray's range is the nearest of wall_range and
// every present body's ray_box_range (the angle overload), capped at max_range.
Cells reference(const SonarParams& p, double wall_m, core::Vec2 eye, double heading_rad,
                std::span<const Body> bodies) {
  Cells out{};
  for (int k = 0; k < kSonarCells; ++k) {
    double range = p.max_range_m;
    for (int j = 0; j < p.rays; ++j) {
      const double offset_deg = p.rays == 1 ? 0.0 : -0.5 * p.cone_deg + j * p.cone_deg / (p.rays - 1);
      const double dir = heading_rad + core::deg_to_rad(kSonarBearingDeg[k] + offset_deg);
      range = std::min(range, wall_range(wall_m, eye, dir));
      for (const Body& b : bodies) {
        if (b.present) range = std::min(range, ray_box_range(eye, dir, b));
      }
    }
    out[k] = static_cast<float>(1.0 - range / p.max_range_m);
  }
  return out;
}

// The cells of a 5 m sonar against the paper's 2 m wall alone, from the centre.
constexpr float kWallCell = 1.0f - 2.0f / 5.0f;

}  // namespace

TEST(Sonar, BodyInFrontConesReadsTheRangeToItsNearFace) {
  const Body b = pioneer({1.0, 0.0}, 0.0);
  const Cells c = sense(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&b, 1));
  // The sonars at -10 and +10 deg (cells 3 and 4): their rays at -/+2.5, 6.25 and 10 deg meet the near face
  // x = 1 - 0.22 (|y| <= 0.165 there); the 13.75 deg and 17.5 deg rays pass beside it. The nearest is the
  // inner edge ray's, 2.5 deg off the heading.
  const double range = (1.0 - 0.22) / std::cos(core::deg_to_rad(2.5));
  EXPECT_NEAR(c[3], 1.0 - range / 5.0, kCellTol);
  EXPECT_NEAR(c[4], 1.0 - range / 5.0, kCellTol);
  for (int k : {0, 1, 2, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}) EXPECT_NEAR(c[k], kWallCell, kCellTol) << k;
}

TEST(Sonar, BodyOutsideEveryConeLeavesTheWall) {
  // At 1.5 m its bounding circle (0.275 m) spans 70 -/+ 10.6 deg: between the cones of the 50 and 90 deg
  // sonars (42.5..57.5 and 82.5..97.5).
  const double bearing = core::deg_to_rad(70.0);
  const Body b = pioneer(1.5 * core::unit(bearing), bearing + 0.5 * kPi);
  const Cells c = sense(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&b, 1));
  for (int k = 0; k < kSonarCells; ++k) EXPECT_NEAR(c[k], 1.0 - 2.0 / 5.0, kCellTol) << k;
}

TEST(Sonar, GrayZeroBodyIsFeltLikeAWhiteOne) {
  const Body white = pioneer({1.0, 0.0}, 0.0, 1.0f), black = pioneer({1.0, 0.0}, 0.0, 0.0f);
  const Cells felt = sense(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&black, 1));
  EXPECT_EQ(felt, sense(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&white, 1)));
  EXPECT_GT(felt[3], kWallCell + 0.1f);
}

TEST(Sonar, GrayZeroBodyIsNotSeenByTheCamera) {
  const Body black = pioneer({1.0, 0.0}, 0.5 * kPi, 0.0f);
  CameraParams p;
  CameraFrame f = make_camera_frame(p);
  render(p, {0, 0}, 0.0, std::span(&black, 1), f);
  EXPECT_TRUE(std::all_of(f.image.data.begin(), f.image.data.end(), [](float v) { return v == 0.0f; }));
}

TEST(Sonar, GrayZeroBodyHidesNothingFromTheCameraButCountsAsFaced) {
  const Body white = pioneer({1.5, 0.0}, 0.5 * kPi, 1.0f);
  const Body both[] = {pioneer({0.8, 0.0}, 0.5 * kPi, 0.0f), white};  // the black one in front
  CameraParams p;
  CameraFrame alone = make_camera_frame(p), behind = make_camera_frame(p);
  render(p, {0, 0}, 0.0, std::span(&white, 1), alone);
  render(p, {0, 0}, 0.0, std::span(both), behind);
  EXPECT_EQ(behind.image.data, alone.image.data);  // rays pass the gray-0 body by
  EXPECT_TRUE(behind.in_view[0]);                  // ... which the robot faces
  EXPECT_TRUE(behind.in_view[1]);
  CameraFrame away = make_camera_frame(p);
  const Body behind_robot = pioneer({-1.0, 0.0}, 0.5 * kPi, 0.0f);
  render(p, {0, 0}, 0.0, std::span(&behind_robot, 1), away);
  EXPECT_FALSE(away.in_view[0]);
}

TEST(Sonar, AbsentBodyIsNotFelt) {
  Body b = pioneer({1.0, 0.0}, 0.0);
  b.present = false;
  const Cells c = sense(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&b, 1));
  for (int k = 0; k < kSonarCells; ++k) EXPECT_EQ(c[k], kWallCell) << k;
}

TEST(Sonar, BodyBeyondMaxRangeReadsZero) {
  // A wall 10 m away, a body 6 m ahead: both beyond the 5 m the sonars reach.
  const Body b = pioneer({6.0, 0.0}, 0.0);
  const Cells c = sense(SonarParams{}, 10.0, {0, 0}, 0.0, std::span(&b, 1));
  for (int k = 0; k < kSonarCells; ++k) EXPECT_EQ(c[k], 0.0f) << k;
}

TEST(Sonar, OffCentreEyeReadsTheNearestWallOfEachCone) {
  // From (1, 0) facing east the wall along angle t is -cos t + sqrt(cos^2 t + 3) away: nearest along the
  // ray closest to east, 2.5 deg off, for the -10 and +10 deg sonars.
  const double cos_t = std::cos(core::deg_to_rad(2.5));
  const double range = -cos_t + std::sqrt(cos_t * cos_t + 3.0);
  const Cells c = sense(SonarParams{}, kWall_m, {1.0, 0.0}, 0.0, {});
  EXPECT_NEAR(c[3], 1.0 - range / 5.0, kCellTol);
  EXPECT_NEAR(c[4], 1.0 - range / 5.0, kCellTol);
  // Facing west, the cells at 170 and -170 deg look east instead.
  const Cells back = sense(SonarParams{}, kWall_m, {1.0, 0.0}, kPi, {});
  EXPECT_NEAR(back[11], 1.0 - range / 5.0, kCellTol);
  EXPECT_NEAR(back[12], 1.0 - range / 5.0, kCellTol);
}

TEST(Sonar, EachCellFeelsABodyAtItsBearingLeftPositive) {
  // One ray per sonar; a small box 1 m out on each bearing in turn, the robot facing north.
  SonarParams p;
  p.rays = 1;
  const double heading = 0.5 * kPi;
  for (int k = 0; k < kSonarCells; ++k) {
    const double dir = heading + core::deg_to_rad(kSonarBearingDeg[k]);
    Body b = pioneer(core::unit(dir), dir);  // square on to the ray: its near face 0.95 m away
    b.length_m = b.width_m = 0.1;
    const Cells c = sense(p, kWall_m, {0, 0}, heading, std::span(&b, 1));
    for (int i = 0; i < kSonarCells; ++i) {
      const bool same_bearing = kSonarBearingDeg[i] == kSonarBearingDeg[k];  // 90 and -90 have two sonars
      EXPECT_NEAR(c[i], same_bearing ? 1.0 - 0.95 / 5.0 : 1.0 - 2.0 / 5.0, kCellTol) << k << " " << i;
    }
  }
}

TEST(Sonar, CellBearingsAreTheLayoutsInRadians) {
  const std::array<double, kSonarCells> b = sonar_cell_bearings_rad();
  for (int k = 0; k < kSonarCells; ++k) EXPECT_DOUBLE_EQ(b[k], kSonarBearingDeg[k] * kPi / 180.0) << k;
}

TEST(Sonar, NoNoiseDrawsNothing) {
  const Body b = pioneer({1.0, 0.0}, 0.0);
  core::Rng rng(7, core::Stream::kWorld);
  const core::Rng before = rng;
  Cells out{};
  sense_sonar(SonarParams{}, kWall_m, {0, 0}, 0.0, std::span(&b, 1), rng, out);
  EXPECT_EQ(rng, before);
}

TEST(Sonar, NoiseDrawsOneNormalPairPerTwoCells) {
  SonarParams p;
  p.noise_sigma = 0.05;
  core::Rng rng(7, core::Stream::kWorld), expected = rng;
  Cells out{};
  sense_sonar(p, kWall_m, {0, 0}, 0.0, {}, rng, out);
  for (int k = 0; k < kSonarCells; k += 2) {
    double a = 0.0, b = 0.0;
    expected.normal_pair(a, b);
    EXPECT_NEAR(out[k], 1.0 - (2.0 + 0.05 * a) / 5.0, kCellTol) << k;
    EXPECT_NEAR(out[k + 1], 1.0 - (2.0 + 0.05 * b) / 5.0, kCellTol) << k + 1;
  }
  EXPECT_EQ(rng, expected);
}

TEST(Sonar, NoiseIsTheSameForTheSameSeed) {
  SonarParams p;
  p.noise_sigma = 0.1;
  const Body b = pioneer({1.0, 0.0}, 0.0);
  core::Rng r1(11, core::Stream::kWorld), r2(11, core::Stream::kWorld);
  Cells a{}, c{};
  sense_sonar(p, kWall_m, {0, 0}, 0.3, std::span(&b, 1), r1, a);
  sense_sonar(p, kWall_m, {0, 0}, 0.3, std::span(&b, 1), r2, c);
  EXPECT_EQ(a, c);
  EXPECT_NE(a, sense(SonarParams{}, kWall_m, {0, 0}, 0.3, std::span(&b, 1)));
}

TEST(Sonar, NoisyRangesAreClampedToTheSonarsReach) {
  SonarParams p;
  p.noise_sigma = 20.0;  // m: most ranges land beyond [0, 5] and are clamped
  core::Rng rng(3, core::Stream::kWorld);
  int zeros = 0, ones = 0;
  for (int t = 0; t < 20; ++t) {
    Cells out{};
    sense_sonar(p, kWall_m, {0, 0}, 0.0, {}, rng, out);
    for (float v : out) {
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
      zeros += v == 0.0f;
      ones += v == 1.0f;
    }
  }
  EXPECT_GT(zeros, 0);
  EXPECT_GT(ones, 0);
}

// Random scenes: the eye anywhere inside the wall, bodies of random sizes and poses (some absent, some
// around the eye), random cones and ray counts.
struct Scene {
  SonarParams params;
  core::Vec2 eye;
  double heading_rad = 0.0;
  std::vector<Body> bodies;
};

Scene random_scene(core::Rng& rng) {
  Scene s;
  s.params.cone_deg = rng.uniform() < 0.8 ? rng.uniform(0.0, 60.0) : rng.uniform(60.0, 180.0);
  s.params.rays = 1 + static_cast<int>(rng.uniform() * 9);
  s.params.max_range_m = rng.uniform(1.0, 6.0);
  const double eye_r = rng.uniform(0.0, 1.5), eye_a = rng.uniform(-kPi, kPi);
  s.eye = rng.uniform() < 0.3 ? core::Vec2{} : eye_r * core::unit(eye_a);
  s.heading_rad = rng.uniform(-kPi, kPi);
  const int n = static_cast<int>(rng.uniform() * 5);
  for (int i = 0; i < n; ++i) {
    Body b;
    const double r = rng.uniform(0.0, 1.8), a = rng.uniform(-kPi, kPi);
    b.pos = r * core::unit(a);
    b.heading_rad = rng.uniform(-kPi, kPi);
    b.length_m = rng.uniform(0.02, 0.8);
    b.width_m = rng.uniform(0.02, 0.8);
    b.gray = static_cast<float>(rng.uniform());
    b.present = rng.uniform() < 0.8;
    s.bodies.push_back(b);
  }
  return s;
}

TEST(Sonar, RandomScenesMatchEveryRayTakenOneByOne) {
  core::Rng rng(2004);
  for (int t = 0; t < 2000; ++t) {
    const Scene s = random_scene(rng);
    const Cells got = sense(s.params, kWall_m, s.eye, s.heading_rad, s.bodies);
    const Cells want = reference(s.params, kWall_m, s.eye, s.heading_rad, s.bodies);
    for (int k = 0; k < kSonarCells; ++k)
      ASSERT_NEAR(got[k], want[k], kCellTol) << "scene " << t << " cell " << k;
  }
}

TEST(Sonar, RandomScenesGiveCellsInTheUnitIntervalThatBodiesOnlyRaise) {
  core::Rng rng(42);
  for (int t = 0; t < 2000; ++t) {
    const Scene s = random_scene(rng);
    const Cells with = sense(s.params, kWall_m, s.eye, s.heading_rad, s.bodies);
    const Cells walls = sense(s.params, kWall_m, s.eye, s.heading_rad, {});
    for (int k = 0; k < kSonarCells; ++k) {
      ASSERT_GE(with[k], 0.0f);
      ASSERT_LE(with[k], 1.0f);
      ASSERT_GE(with[k], walls[k]) << "scene " << t << " cell " << k << ": a body only ever shortens a range";
    }
  }
}

TEST(Sonar, NeverAllocates) {
  const std::array<Body, 2> bodies = {pioneer({1.0, 0.0}, 0.0), pioneer({-0.5, 1.0}, 1.0)};
  SonarParams p;
  p.noise_sigma = 0.02;
  core::Rng rng(5, core::Stream::kWorld);
  Cells out{};
  const long before = autotelic::testing_support::allocations();
  sense_sonar(p, kWall_m, {0.3, -0.2}, 0.7, bodies, rng, out);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}
