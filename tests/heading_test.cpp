#include "autotelic/sim/senses/heading.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/core/vec2.hpp"

using namespace autotelic;
using namespace autotelic::sim;

namespace {

constexpr double kPi = std::numbers::pi;
// A cell is a float, and a cell's direction and a heading in degrees round differently in radians: values
// within this of the exact ones.
constexpr double kCellTol = 1e-6;

using Cells = std::array<float, kHeadingCells>;

Cells compass(double heading_deg, const HeadingParams& p = {}) {
  Cells out{};
  sense_heading(p, core::deg_to_rad(heading_deg), out);
  return out;
}

}  // namespace

TEST(Heading, OnACellsDirectionThatCellReadsOneAndTheOthersZero) {
  for (int k = 0; k < kHeadingCells; ++k) {
    const Cells c = compass(30.0 * k);
    for (int i = 0; i < kHeadingCells; ++i) EXPECT_NEAR(c[i], i == k ? 1.0 : 0.0, kCellTol) << k << " " << i;
  }
}

TEST(Heading, HalfwayBetweenTwoCellsEachReadsAHalf) {
  const Cells c = compass(45.0);  // between 30 (cell 1) and 60 (cell 2)
  for (int i = 0; i < kHeadingCells; ++i) EXPECT_NEAR(c[i], i == 1 || i == 2 ? 0.5 : 0.0, kCellTol) << i;
}

TEST(Heading, TheBumpFallsLinearlyFromTheHeading) {
  const Cells c = compass(100.0);  // 10 deg past cell 3 (90), 20 deg short of cell 4 (120)
  EXPECT_NEAR(c[3], 1.0 - 10.0 / 30.0, kCellTol);
  EXPECT_NEAR(c[4], 1.0 - 20.0 / 30.0, kCellTol);
}

TEST(Heading, TheBumpWrapsAcrossEast) {
  const Cells c = compass(-15.0);  // 345 deg: between cell 11 (330) and cell 0 (0)
  for (int i = 0; i < kHeadingCells; ++i) EXPECT_NEAR(c[i], i == 0 || i == 11 ? 0.5 : 0.0, kCellTol) << i;
  EXPECT_EQ(compass(-15.0), compass(345.0));
}

TEST(Heading, RandomHeadingsPeakAtTheNearestCellAndSumToOne) {
  core::Rng rng(12);
  for (int t = 0; t < 1000; ++t) {
    const double deg = rng.uniform(-720.0, 720.0);
    const Cells c = compass(deg);
    const int nearest = static_cast<int>(std::lround(deg / 30.0) % 12 + 12) % 12;
    EXPECT_EQ(std::max_element(c.begin(), c.end()) - c.begin(), nearest) << deg;
    double sum = 0.0;
    int lit = 0;
    for (float v : c) {
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
      sum += v;
      lit += v > 0.0f;
    }
    EXPECT_NEAR(sum, 1.0, 2 * kCellTol) << deg;  // a bump as wide as the spacing: the two nearest share it
    EXPECT_LE(lit, 2) << deg;
  }
}

TEST(Heading, AWiderBumpReachesFartherCells) {
  HeadingParams p;
  p.bump_width_deg = 90.0;
  const Cells c = compass(0.0, p);
  const std::array<double, kHeadingCells> want = {1.0, 2.0 / 3, 1.0 / 3, 0, 0,       0,
                                                  0,   0,       0,       0, 1.0 / 3, 2.0 / 3};
  for (int i = 0; i < kHeadingCells; ++i) EXPECT_NEAR(c[i], want[i], kCellTol) << i;
}

TEST(Heading, NeverAllocates) {
  Cells out{};
  const long before = autotelic::testing_support::allocations();
  sense_heading(HeadingParams{}, 1.234, out);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}
