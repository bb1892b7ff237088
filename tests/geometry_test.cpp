#include "autotelic/sim/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "autotelic/core/rng.hpp"

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A Pioneer's box (0.44 x 0.33 m) at `pos`, its length along `heading_rad`.
Body pioneer(core::Vec2 pos, double heading_rad) {
  Body b;
  b.pos = pos;
  b.heading_rad = heading_rad;
  b.length_m = RobotShape{}.length_m;
  b.width_m = RobotShape{}.width_m;
  return b;
}

}  // namespace

TEST(Geometry, RayBoxRangeHitsTheNearFace) {
  const Body b = pioneer({2.0, 0.0}, 0.0);
  EXPECT_NEAR(ray_box_range({0, 0}, 0.0, b), 2.0 - 0.22, 1e-12);
  EXPECT_EQ(ray_box_range({0, 0}, kPi / 2, b), kInf);
}

TEST(Geometry, ARayFromInsideTheBoxMeetsItAtOnce) {
  const Body b = pioneer({0.1, 0.05}, 0.4);
  EXPECT_EQ(ray_box_range({0, 0}, 2.0, b), 0.0);
  EXPECT_EQ(ray_box_range(box_frame(b), {0, 0}, core::unit(2.0)), 0.0);
}

TEST(Geometry, DepthIsHowFarTheRayRunsInsideTheBox) {
  const Body b = pioneer({2.0, 0.0}, 0.0);
  double depth = -1.0;
  EXPECT_NEAR(ray_box_range(box_frame(b), {0, 0}, {1.0, 0.0}, &depth), 2.0 - 0.22, 1e-12);
  EXPECT_NEAR(depth, 0.44, 1e-12) << "straight through its length";
  EXPECT_EQ(ray_box_range(box_frame(b), {0, 0}, {0.0, 1.0}, &depth), kInf);
  EXPECT_EQ(depth, 0.0) << "a miss";
}

TEST(Geometry, BoxFrameRaysAgreeWithAngleRays) {
  // Rays from random points at random boxes: the frame overload is within a few ulps of the angle one.
  constexpr double kAgree_m = 1e-12;
  core::Rng rng(18);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Body b = pioneer({rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)}, rng.uniform(-kPi, kPi));
    const core::Vec2 origin{rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
    const double dir = std::atan2(b.pos.y - origin.y, b.pos.x - origin.x) + rng.uniform(-0.3, 0.3);
    const double exact = ray_box_range(origin, dir, b);
    const double framed = ray_box_range(box_frame(b, core::unit(b.heading_rad)), origin, core::unit(dir));
    if (std::isinf(exact) || std::isinf(framed)) {
      EXPECT_EQ(exact, framed) << "a hit in one is a hit in the other, but at a grazing corner";
      continue;
    }
    ++hits;
    EXPECT_NEAR(framed, exact, kAgree_m);
  }
  EXPECT_GT(hits, 1000);
}
