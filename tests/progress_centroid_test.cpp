// progress-centroid (learn/signals/progress_centroid.hpp): learning progress per pixel as the map of the
// paper's centroid rule, on hand-made errors.

#include "autotelic/learn/signals/progress_centroid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

constexpr int kFull = 30;              // window 10 + theta 20: pushes until a pixel's history is full
constexpr double kProgressTol = 1e-6;  // the map holds floats of double sums

int cell(int col, int row) { return row * kWidth + col; }

// S_t with the given cells at the given errors (P_(t-1) is 0): the error of cell i is s[i].
std::vector<float> errors(std::initializer_list<std::pair<int, float>> cells) {
  std::vector<float> s(kWidth * kHeight, 0.0f);
  for (auto [i, e] : cells) s[i] = e;
  return s;
}

// The error of a pixel that falls from 1 to 0 over `steps` steps, at step t.
float falling(int t, int steps = kFull) { return 1.0f - static_cast<float>(std::min(t, steps)) / steps; }

bool all_zero(const std::vector<float>& map) {
  return std::all_of(map.begin(), map.end(), [](float v) { return v == 0.0f; });
}

}  // namespace

TEST(ProgressCentroid, NoMapUntilTheHistoriesAreFull) {
  Driver d("progress-centroid");
  for (int t = 0; t < kFull - 1; ++t) {
    const Feedback fb = d.step(errors({{cell(5, 5), falling(t)}}));
    EXPECT_TRUE(all_zero(d.map)) << t;
    EXPECT_FALSE(fb.centroid.present) << t;
    EXPECT_EQ(fb.interest, 0.0) << t;
  }
  const Feedback fb = d.step(errors({{cell(5, 5), falling(kFull - 1)}}));
  EXPECT_GT(d.map[cell(5, 5)], 0.02f);
  EXPECT_TRUE(fb.centroid.present);
}

TEST(ProgressCentroid, APixelWhoseErrorFallsCounts) {
  Driver d("progress-centroid");
  std::vector<double> squared;
  Feedback fb;
  for (int t = 0; t < kFull; ++t) {
    const float e = falling(t);
    squared.push_back(static_cast<double>(e * e));
    fb = d.step(errors({{cell(5, 5), e}}));
  }
  // Newest first: mean of e[10 .. 30) minus mean of e[0 .. 20).
  double older = 0.0, newest = 0.0;
  for (int k = 0; k < 20; ++k) newest += squared[kFull - 1 - k];
  for (int k = 10; k < 30; ++k) older += squared[kFull - 1 - k];
  EXPECT_NEAR(d.map[cell(5, 5)], (older - newest) / 20.0, kProgressTol);
  ASSERT_TRUE(fb.centroid.present);
  EXPECT_NEAR(fb.centroid.col, 5.0, kTol);
  EXPECT_NEAR(fb.centroid.row, 5.0, kTol);
  EXPECT_EQ(fb.interest, 1.0);  // one cell above the threshold
}

TEST(ProgressCentroid, APixelWithAHighConstantErrorDoesNotCount) {
  Driver d("progress-centroid");
  for (int t = 0; t < 3 * kFull; ++t) {
    const Feedback fb = d.step(errors({{cell(5, 5), 0.9f}}));
    EXPECT_EQ(d.map[cell(5, 5)], 0.0f) << t;
    EXPECT_FALSE(fb.centroid.present) << t;
  }
}

TEST(ProgressCentroid, APixelWithAHighNoisyErrorDoesNotCount) {
  // i.i.d. errors in [0.79, 0.81]: squared errors within 0.032 of each other, the mean of 20 wobbling far
  // less than the threshold 0.02 (a flicker with this little spread shows no progress).
  Driver d("progress-centroid");
  autotelic::core::Rng rng(3);
  bool wobbled = false;
  for (int t = 0; t < 1000; ++t) {
    const Feedback fb = d.step(errors({{cell(5, 5), static_cast<float>(rng.uniform(0.79, 0.81))}}));
    EXPECT_LE(d.map[cell(5, 5)], 0.02f) << t;
    EXPECT_FALSE(fb.centroid.present) << t;
    wobbled = wobbled || d.map[cell(5, 5)] != 0.0f;
  }
  EXPECT_TRUE(wobbled);  // the noise does reach the map
}

TEST(ProgressCentroid, NoProgressCellsIsTau100AndPunishedAfterTheFirst) {
  Driver d("progress-centroid");
  const Feedback first = d.step(errors({{cell(5, 5), 0.9f}}));
  EXPECT_EQ(first.r, 0);
  EXPECT_EQ(first.tau, 100.0);
  for (int t = 1; t < 2 * kFull; ++t) {
    const Feedback fb = d.step(errors({{cell(5, 5), 0.9f}}));
    EXPECT_EQ(fb.r, -1) << t;
    EXPECT_EQ(fb.tau, 100.0) << t;
  }
}

TEST(ProgressCentroid, ProgressCellsMovingTowardTheCentreAreRewarded) {
  // Pixel A (col 30) falls over the first 30 steps; pixel B (col 20) holds error 1 and drops to 0 at step
  // 30. At step 29 only A counts; at step 30 B joins it and the centroid moves from col 30 toward 19.5.
  Driver d("progress-centroid");
  Feedback fb;
  for (int t = 0; t < kFull; ++t) fb = d.step(errors({{cell(30, 4), falling(t)}, {cell(20, 4), 1.0f}}));
  ASSERT_TRUE(fb.centroid.present);
  EXPECT_NEAR(fb.centroid.col, 30.0, kTol);
  fb = d.step(errors({{cell(30, 4), falling(kFull)}, {cell(20, 4), 0.0f}}));
  ASSERT_TRUE(fb.centroid.present);
  EXPECT_NEAR(fb.centroid.col, 25.0, kTol);
  EXPECT_EQ(fb.r, 1);
  EXPECT_EQ(fb.tau, 0.0);  // it moved
  EXPECT_EQ(fb.interest, 2.0);
}

TEST(ProgressCentroid, ProgressCellsMovingAwayFromTheCentreArePunished) {
  Driver d("progress-centroid");
  Feedback fb;
  for (int t = 0; t < kFull; ++t) fb = d.step(errors({{cell(25, 4), falling(t)}, {cell(35, 4), 1.0f}}));
  EXPECT_NEAR(fb.centroid.col, 25.0, kTol);
  fb = d.step(errors({{cell(25, 4), falling(kFull)}, {cell(35, 4), 0.0f}}));
  EXPECT_NEAR(fb.centroid.col, 30.0, kTol);
  EXPECT_EQ(fb.r, -1);
}

TEST(ProgressCentroid, TheHistoriesSpanALegStart) {
  Driver d("progress-centroid");
  for (int t = 0; t < kFull - 1; ++t) d.step(errors({{cell(5, 5), falling(t)}}));
  d.signal->reset();
  const Feedback fb = d.step(errors({{cell(5, 5), falling(kFull - 1)}}));
  EXPECT_TRUE(fb.centroid.present);  // the 30th error, though the first of this leg
  EXPECT_EQ(fb.r, 0);                // no previous centroid in this leg
}

TEST(ProgressCentroid, SaysItsMapIsProgressWithItsThreshold) {
  SignalParams p;
  p.progress.threshold = 0.05;
  const auto signal = make_signal("progress-centroid", p);
  EXPECT_EQ(signal->map_info().kind, MapKind::kProgress);
  EXPECT_DOUBLE_EQ(signal->map_info().threshold, 0.05f);
}

TEST(ProgressCentroid, UsesTheGivenWindowAndTheta) {
  SignalParams p;
  p.progress.window = {2, 3};
  const auto signal = make_signal("progress-centroid", p);
  std::vector<float> map(kWidth * kHeight);
  for (int t = 0; t < 4; ++t) {
    signal->step({errors({{cell(5, 5), falling(t, 5)}}), kNothing, kNothing, 4}, map);
    EXPECT_EQ(map[cell(5, 5)], 0.0f) << t;
  }
  signal->step({errors({{cell(5, 5), falling(4, 5)}}), kNothing, kNothing, 4}, map);
  EXPECT_GT(map[cell(5, 5)], 0.02f);  // full after window + theta = 5
}
