#include "autotelic/learn/reinforcement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "alloc_counter.hpp"

namespace {

using namespace autotelic::learn;

constexpr int kWidth = 40;
constexpr int kHeight = 10;
constexpr double kTol = 1e-12;

// A 40 x 10 grid of zeros with the given cells set to `value`.
std::vector<float> grid(std::initializer_list<std::pair<int, int>> cells, float value = 1.0f) {
  std::vector<float> g(kWidth * kHeight, 0.0f);
  for (auto [col, row] : cells) g[row * kWidth + col] = value;
  return g;
}

const std::vector<float> kNothing = grid({});

// The threshold these hand-made maps are drawn for (SPEC.md's 0.3, not the shipped default).
SignalParams params_at_0_3() {
  SignalParams p;
  p.error_threshold = 0.3;
  return p;
}

// Drives one signal with S_t and P_(t-1) and keeps its map.
struct Driver {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight, -1.0f);

  explicit Driver(const char* name) : signal(make_signal(name, params_at_0_3())) {}
  Feedback step(const std::vector<float>& s, const std::vector<float>& p_prev = kNothing) {
    return signal->step(s, p_prev, map);
  }
};

// A square of 2 x 2 error cells whose centroid is (col + 0.5, row + 0.5).
std::vector<float> square(int col, int row) {
  return grid({{col, row}, {col + 1, row}, {col, row + 1}, {col + 1, row + 1}});
}

TEST(WeightedCentroid, IsTheMeanPositionOfWeightedCells) {
  const Centroid c = weighted_centroid(grid({{2, 1}, {4, 3}}), kWidth, kHeight);
  ASSERT_TRUE(c.present);
  EXPECT_NEAR(c.col, 3.0, kTol);
  EXPECT_NEAR(c.row, 2.0, kTol);
}

TEST(WeightedCentroid, UsesIndexModuloWidthAsColumn) {
  const Centroid c = weighted_centroid(grid({{39, 9}}), kWidth, kHeight);
  EXPECT_NEAR(c.col, 39.0, kTol);
  EXPECT_NEAR(c.row, 9.0, kTol);
}

TEST(WeightedCentroid, WeighsCellsByTheirValue) {
  std::vector<float> w = grid({});
  w[5 * kWidth + 0] = 1.0f;
  w[5 * kWidth + 4] = 3.0f;
  const Centroid c = weighted_centroid(w, kWidth, kHeight);
  EXPECT_NEAR(c.col, 3.0, kTol);
  EXPECT_NEAR(c.row, 5.0, kTol);
}

TEST(WeightedCentroid, IsAbsentWithoutWeight) {
  EXPECT_FALSE(weighted_centroid(kNothing, kWidth, kHeight).present);
}

TEST(DistanceFromCenter, IsEuclideanFromTheMapCentre) {
  EXPECT_NEAR(distance_from_center(SignalParams{}, {true, 22.5, 8.5}), 5.0, kTol);
  EXPECT_NEAR(distance_from_center(SignalParams{}, {true, 19.5, 4.5}), 0.0, kTol);
}

const Centroid kAbsent{};
const Centroid kFar{true, 30.0, 4.5};
const Centroid kNear{true, 25.0, 4.5};
const Centroid kMirrorOfNear{true, 14.0, 4.5};

TEST(CentroidReinforcement, NoCentroidIsPunished) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kNear, kAbsent), -1);
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kAbsent, kAbsent), -1);
}

TEST(CentroidReinforcement, AppearingCentroidIsRewarded) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kAbsent, kFar), 1);
}

TEST(CentroidReinforcement, MovingCloserIsRewarded) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kFar, kNear), 1);
}

TEST(CentroidReinforcement, MovingFartherIsPunished) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kNear, kFar), -1);
}

TEST(CentroidReinforcement, EqualDistanceIsNeutral) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kNear, kMirrorOfNear), 0);
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, true, kNear, kNear), 0);
}

TEST(CentroidReinforcement, FirstMapOfALegIsNeutral) {
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, false, kAbsent, kAbsent), 0);
  EXPECT_EQ(centroid_reinforcement(SignalParams{}, false, kAbsent, kNear), 0);
}

TEST(CentroidTemperature, NoCentroidExploresAt100) {
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, kNear, kAbsent), 100.0);
  EXPECT_EQ(centroid_temperature(SignalParams{}, false, kAbsent, kAbsent), 100.0);
}

TEST(CentroidTemperature, StayedPutOffCentreIs50) {
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, kNear, {true, 25.3, 4.6}), 50.0);
}

TEST(CentroidTemperature, StayedPutButCentredIs0) {
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, {true, 19.9, 4.5}, {true, 20.0, 4.6}), 0.0);
}

TEST(CentroidTemperature, MovedIs0) {
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, kNear, {true, 25.5, 4.5}), 0.0);  // exactly 0.5 apart
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, kFar, kNear), 0.0);
}

TEST(CentroidTemperature, NeedsAPreviousCentroidToStayPut) {
  EXPECT_EQ(centroid_temperature(SignalParams{}, false, kNear, kNear), 0.0);
  EXPECT_EQ(centroid_temperature(SignalParams{}, true, kAbsent, kNear), 0.0);
}

TEST(ErrorCentroid, WritesTheErrorMap) {
  Driver d("error-centroid");
  std::vector<float> s = grid({{3, 3}}), p = grid({{3, 3}, {4, 4}}, 0.25f);
  d.step(s, p);
  EXPECT_FLOAT_EQ(d.map[3 * kWidth + 3], 0.75f);
  EXPECT_FLOAT_EQ(d.map[4 * kWidth + 4], -0.25f);
  EXPECT_FLOAT_EQ(d.map[0], 0.0f);
}

TEST(ErrorCentroid, FirstMapAfterResetLearnsNothing) {
  Driver d("error-centroid");
  const Feedback with = d.step(square(30, 2));
  EXPECT_EQ(with.r, 0);
  EXPECT_EQ(with.tau, 0.0);
  d.signal->reset();
  const Feedback without = d.step(kNothing);
  EXPECT_EQ(without.r, 0);
  EXPECT_EQ(without.tau, 100.0);
}

TEST(ErrorCentroid, NoCentroidIsPunishedAt100) {
  Driver d("error-centroid");
  d.step(square(30, 2));
  const Feedback fb = d.step(kNothing);
  EXPECT_EQ(fb.r, -1);
  EXPECT_EQ(fb.tau, 100.0);
  EXPECT_FALSE(fb.centroid.present);
}

TEST(ErrorCentroid, PerfectPredictionIsPunished) {
  Driver d("error-centroid");
  d.step(square(30, 2));
  const Feedback fb = d.step(square(10, 2), square(10, 2));
  EXPECT_EQ(fb.r, -1);
  EXPECT_EQ(fb.tau, 100.0);
}

TEST(ErrorCentroid, NoneThenSomeIsRewarded) {
  Driver d("error-centroid");
  d.step(kNothing);
  const Feedback fb = d.step(square(30, 2));
  EXPECT_EQ(fb.r, 1);
  EXPECT_EQ(fb.tau, 0.0);
}

TEST(ErrorCentroid, CloserIsRewarded) {
  Driver d("error-centroid");
  d.step(square(30, 2));
  EXPECT_EQ(d.step(square(25, 2)).r, 1);
}

TEST(ErrorCentroid, FartherIsPunished) {
  Driver d("error-centroid");
  d.step(square(25, 2));
  EXPECT_EQ(d.step(square(30, 2)).r, -1);
}

TEST(ErrorCentroid, EqualDistanceIsNeutral) {
  Driver d("error-centroid");
  d.step(square(25, 2));                  // centroid (25.5, 2.5): 6 right of the centre, 2 up
  EXPECT_EQ(d.step(square(13, 6)).r, 0);  // (13.5, 6.5): its mirror image through the centre
}

TEST(ErrorCentroid, StayedPutOffCentreHeatsTo50) {
  Driver d("error-centroid");
  d.step(square(30, 2));
  const Feedback fb = d.step(square(30, 2));
  EXPECT_EQ(fb.r, 0);
  EXPECT_EQ(fb.tau, 50.0);
}

TEST(ErrorCentroid, StayedPutButCentredStaysAt0) {
  Driver d("error-centroid");
  d.step(square(19, 4));  // (19.5, 4.5): the centre
  EXPECT_EQ(d.step(square(19, 4)).tau, 0.0);
}

TEST(ErrorCentroid, MovedStaysAt0) {
  Driver d("error-centroid");
  d.step(square(30, 2));
  EXPECT_EQ(d.step(square(29, 2)).tau, 0.0);
}

TEST(ErrorCentroid, ThresholdIsStrictlyGreater) {
  Driver d("error-centroid");
  const std::vector<float> at = grid({{5, 5}}, 0.3f);
  EXPECT_FALSE(d.step(at).centroid.present);
  EXPECT_FALSE(d.step(grid({{5, 5}}, 1.0f), grid({{5, 5}}, 0.7f)).centroid.present);  // 1 - 0.7f == 0.3f
  EXPECT_TRUE(d.step(grid({{5, 5}}, std::nextafter(0.3f, 1.0f))).centroid.present);
}

TEST(ErrorCentroid, OverPredictionDoesNotCount) {
  Driver d("error-centroid");
  EXPECT_FALSE(d.step(kNothing, grid({{5, 5}}, 1.0f)).centroid.present);  // error -1
}

TEST(ErrorCentroid, CountsEveryCellAboveThresholdAlike) {
  Driver d("error-centroid");
  std::vector<float> s = grid({});
  s[2 * kWidth + 10] = 0.4f;
  s[2 * kWidth + 30] = 1.0f;
  const Feedback fb = d.step(s);
  EXPECT_NEAR(fb.centroid.col, 20.0, kTol);
}

TEST(ErrorMagnitudeCentroid, WeighsCellsByTheirError) {
  Driver d("error-magnitude-centroid");
  std::vector<float> s = grid({});
  s[2 * kWidth + 10] = 0.4f;
  s[2 * kWidth + 30] = 1.0f;
  s[7 * kWidth + 0] = 0.3f;  // at the threshold: no weight
  const Feedback fb = d.step(s);
  EXPECT_NEAR(fb.centroid.col, (10.0 * 0.4f + 30.0 * 1.0f) / (0.4f + 1.0f), 1e-6);
  EXPECT_NEAR(fb.centroid.row, 2.0, kTol);
}

TEST(ErrorMagnitudeCentroid, FollowsTheSameRules) {
  Driver d("error-magnitude-centroid");
  d.step(square(30, 2));
  EXPECT_EQ(d.step(square(25, 2)).r, 1);
  const Feedback fb = d.step(kNothing);
  EXPECT_EQ(fb.r, -1);
  EXPECT_EQ(fb.tau, 100.0);
}

TEST(VisualCentroid, MapIsTheImage) {
  Driver d("visual-centroid");
  const std::vector<float> s = grid({{3, 3}}, 0.25f);
  d.step(s, grid({{3, 3}}, 0.25f));
  EXPECT_EQ(d.map, s);
}

TEST(VisualCentroid, EveryLitPixelCountsAlike) {
  Driver d("visual-centroid");
  std::vector<float> s = grid({});
  s[1 * kWidth + 10] = 0.01f;
  s[1 * kWidth + 30] = 1.0f;
  EXPECT_NEAR(d.step(s).centroid.col, 20.0, kTol);
}

TEST(VisualCentroid, LearnsNothingWhileOutOfView) {
  Driver d("visual-centroid");
  d.step(square(30, 2));
  const Feedback lost = d.step(kNothing);
  EXPECT_EQ(lost.r, 0);
  EXPECT_EQ(lost.tau, 0.0);
  EXPECT_EQ(d.step(kNothing).r, 0);
  EXPECT_EQ(d.step(square(30, 2)).r, 0);  // back in view: no previous centroid to compare with
}

TEST(VisualCentroid, CloserIsRewardedFartherPunished) {
  Driver d("visual-centroid");
  EXPECT_EQ(d.step(square(30, 2)).r, 0);  // first map
  EXPECT_EQ(d.step(square(25, 2)).r, 1);
  EXPECT_EQ(d.step(square(28, 2)).r, -1);
  EXPECT_EQ(d.step(square(28, 2)).r, 0);
}

TEST(VisualCentroid, TemperatureIsAlways0) {
  Driver d("visual-centroid");
  for (const std::vector<float>& s : {kNothing, square(30, 2), square(30, 2), kNothing, square(5, 5)}) {
    EXPECT_EQ(d.step(s).tau, 0.0);
  }
}

TEST(VisualCentroid, ResetForgetsThePreviousImage) {
  Driver d("visual-centroid");
  d.step(square(30, 2));
  d.signal->reset();
  EXPECT_EQ(d.step(square(25, 2)).r, 0);
}

TEST(MakeSignal, UnknownNameGivesNull) { EXPECT_EQ(make_signal("error-centroids", SignalParams{}), nullptr); }

TEST(MakeSignal, MakesEveryListedSignal) {
  const std::string names = signal_names();
  EXPECT_EQ(names, "error-centroid, error-magnitude-centroid, visual-centroid");
  for (const char* name : {"error-centroid", "error-magnitude-centroid", "visual-centroid"}) {
    const auto signal = make_signal(name, SignalParams{});
    ASSERT_NE(signal, nullptr) << name;
    EXPECT_EQ(signal->name(), name);
  }
}

TEST(MakeSignal, UsesTheGivenThreshold) {
  SignalParams p;
  p.error_threshold = 0.5;
  const auto signal = make_signal("error-centroid", p);
  std::vector<float> map(kWidth * kHeight);
  EXPECT_FALSE(signal->step(grid({{5, 5}}, 0.45f), kNothing, map).centroid.present);
  EXPECT_TRUE(signal->step(grid({{5, 5}}, 0.55f), kNothing, map).centroid.present);
}

TEST(Signal, StepDoesNotAllocate) {
  for (const char* name : {"error-centroid", "error-magnitude-centroid", "visual-centroid"}) {
    Driver d(name);
    const std::vector<float> a = square(30, 2), b = square(25, 3);
    const long before = autotelic::testing_support::allocations();
    d.step(a);
    d.step(b, a);
    d.signal->reset();
    d.step(kNothing, b);
    EXPECT_EQ(autotelic::testing_support::allocations(), before) << name;
  }
}

}  // namespace
