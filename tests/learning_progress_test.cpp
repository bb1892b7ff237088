// learning-progress (learn/signals/learning_progress.hpp): the fall of the error in the region of each
// transition (motor level x third of the view, or one region), and view_third.

#include "autotelic/learn/signals/learning_progress.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

constexpr int kFull = 30;              // window 10 + theta 20 errors before a region's progress shows
constexpr double kProgressTol = 1e-6;  // a region files float errors

int cell(int col, int row) { return row * kWidth + col; }

// S_t whose squared error against P_(t-1) = 0 is e^2 (one cell at e).
std::vector<float> error_of(float e) {
  std::vector<float> s(kWidth * kHeight, 0.0f);
  s[cell(7, 7)] = e;
  return s;
}

// The error of a transition that is being learned: from 1 to 0 over 60 steps.
float falling(int t) { return 1.0f - static_cast<float>(t) / 60.0f; }

// S_(t-1) whose visual centroid lies in column `col` (-1: nothing in view).
std::vector<float> seen_at(int col) { return col < 0 ? kNothing : grid({{col, 3}}, 0.8f); }

struct Lp {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Lp(LpRegions regions = LpRegions::kMotorView) {
    SignalParams p = params_at_0_3();
    p.learning_progress.regions = regions;
    signal = make_signal("learning-progress", p);
  }
  Feedback step(float e, int level_prev = 4, int seen_col = -1) {
    const std::vector<float> s = error_of(e), s_prev = seen_at(seen_col);
    return signal->step({s, kNothing, s_prev, level_prev}, map);
  }
};

// The progress of errors e(0), e(1), ... after `n` of them: mean(e^2[10 .. 30)) - mean(e^2[0 .. 20)),
// newest first.
template <class F>
double expected_progress(F e, int n) {
  double newest = 0.0, older = 0.0;
  auto sq = [&](int k) {
    const float v = e(n - 1 - k);
    return static_cast<double>(v * v);
  };
  for (int k = 0; k < 20; ++k) newest += sq(k);
  for (int k = 10; k < 30; ++k) older += sq(k);
  return (older - newest) / 20.0;
}

}  // namespace

TEST(ViewThird, SaysWhereTheVisualCentroidLies) {
  EXPECT_EQ(view_third(kNothing, kWidth), 0);
  EXPECT_EQ(view_third(grid({{0, 0}}), kWidth), 1);
  EXPECT_EQ(view_third(grid({{13, 9}}), kWidth), 1);  // 13 < 40 / 3
  EXPECT_EQ(view_third(grid({{14, 0}}), kWidth), 2);
  EXPECT_EQ(view_third(grid({{26, 0}}), kWidth), 2);  // 26 < 80 / 3
  EXPECT_EQ(view_third(grid({{27, 0}}), kWidth), 3);
  EXPECT_EQ(view_third(grid({{39, 5}}), kWidth), 3);
  EXPECT_EQ(view_third(grid({{0, 0}, {39, 0}}), kWidth), 2);            // centroid 19.5
  EXPECT_EQ(view_third(grid({{13, 0}, {13, 1}, {14, 0}}), kWidth), 2);  // exactly 40 / 3: centre
  EXPECT_EQ(view_third(grid({{26, 0}, {27, 1}, {27, 0}}), kWidth), 3);  // exactly 80 / 3: right
  EXPECT_EQ(view_third(grid({{30, 0}}, -0.5f), kWidth), 0);             // only pixels above 0 count
}

TEST(LearningProgress, NothingBeforeARegionIsFull) {
  Lp lp;
  for (int t = 0; t < kFull - 1; ++t) EXPECT_EQ(lp.step(falling(t)).interest, 0.0) << t;
  EXPECT_GT(lp.step(falling(kFull - 1)).interest, 0.0);
}

TEST(LearningProgress, ARegionWhoseErrorFallsShowsItsProgress) {
  Lp lp;
  Feedback fb;
  for (int t = 0; t < 50; ++t) fb = lp.step(falling(t));
  EXPECT_GT(fb.interest, 0.0);
  EXPECT_NEAR(fb.interest, expected_progress(falling, 50), kProgressTol);
}

TEST(LearningProgress, ARegionOfConstantErrorShowsNoProgress) {
  Lp lp;
  for (int t = 0; t < 3 * kFull; ++t) EXPECT_EQ(lp.step(0.9f).interest, 0.0) << t;
}

TEST(LearningProgress, ARegionOfNoisyErrorShowsProgressNearZero) {
  // i.i.d. errors in [0.7, 0.9]: squared errors in [0.49, 0.81]. The progress, a difference of two means of
  // 20, has a spread of about 0.02; a falling region's (ARegionWhoseErrorFallsShowsItsProgress) is ~0.3.
  Lp lp;
  autotelic::core::Rng rng(8);
  double sum = 0.0, largest = 0.0;
  int shown = 0;
  for (int t = 0; t < 3000; ++t) {
    const double interest = lp.step(static_cast<float>(rng.uniform(0.7, 0.9))).interest;
    if (t + 1 < kFull) continue;
    sum += interest;
    largest = std::max(largest, std::abs(interest));
    ++shown;
  }
  EXPECT_LT(std::abs(sum / shown), 0.005);
  EXPECT_LT(largest, 0.1);
  EXPECT_GT(largest, 0.0);
}

TEST(LearningProgress, TransitionsAreFiledByMotorLevel) {
  // Level 2 learns (falling errors), level 6 does not (constant), interleaved step by step.
  Lp lp;
  Feedback at2, at6;
  for (int t = 0; t < kFull; ++t) {
    at2 = lp.step(falling(t), 2);
    at6 = lp.step(0.9f, 6);
  }
  EXPECT_NEAR(at2.interest, expected_progress(falling, kFull), kProgressTol);
  EXPECT_EQ(at6.interest, 0.0);
  EXPECT_EQ(lp.step(falling(kFull), 5).interest, 0.0);  // level 5's region is empty
}

TEST(LearningProgress, TransitionsAreFiledByTheThirdOfTheViewOfTheImageBefore) {
  // The left third of S_(t-1) learns; S_t's own content (at column 7, the left third) does not choose.
  Lp lp;
  Feedback fb;
  for (int t = 0; t < kFull; ++t) fb = lp.step(falling(t), 4, 3);
  EXPECT_GT(fb.interest, 0.0);
  EXPECT_EQ(lp.step(falling(kFull), 4, 20).interest, 0.0);  // centre: empty
  EXPECT_EQ(lp.step(falling(kFull), 4, 35).interest, 0.0);  // right: empty
  EXPECT_EQ(lp.step(falling(kFull), 4, -1).interest, 0.0);  // nothing in view: empty
  EXPECT_GT(lp.step(falling(kFull), 4, 3).interest, 0.0);   // left again
}

TEST(LearningProgress, GlobalFilesEveryTransitionInOneRegion) {
  Lp lp(LpRegions::kGlobal);
  Feedback fb;
  for (int t = 0; t < kFull; ++t) fb = lp.step(falling(t), t % 9, t % 3 == 0 ? -1 : 13 * (t % 3));
  EXPECT_NEAR(fb.interest, expected_progress(falling, kFull), kProgressTol);
}

TEST(LearningProgress, TauIsTheBoredomRule) {
  Lp lp;
  EXPECT_EQ(lp.step(0.0f).tau, 100.0);
  EXPECT_EQ(lp.step(0.9f).tau, 0.0);
}

TEST(LearningProgress, WritesTheErrorMap) {
  Lp lp;
  lp.step(0.75f);
  EXPECT_FLOAT_EQ(lp.map[cell(7, 7)], 0.75f);
  EXPECT_EQ(lp.signal->map_info().kind, MapKind::kError);
}
