// Experiment 2's signals (learn/signals/error_centroid.hpp) on hand-made images and predictions.

#include "autotelic/learn/signals/error_centroid.hpp"

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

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

TEST(ErrorCentroid, SaysItsMapIsTheErrorMapWithItsThreshold) {
  const Driver d("error-centroid");
  EXPECT_EQ(d.signal->map_info().kind, MapKind::kError);
  EXPECT_DOUBLE_EQ(d.signal->map_info().threshold, 0.3f);
}

}  // namespace

namespace {

TEST(ErrorCentroid, InterestIsTheNumberOfCellsAboveTheThreshold) {
  for (const char* name : {"error-centroid", "error-magnitude-centroid"}) {
    Driver d(name);
    std::vector<float> s = square(10, 2);                              // four cells at error 1
    s[7 * kWidth + 30] = 0.3f;                                         // at the threshold: not counted
    s[8 * kWidth + 30] = std::nextafter(0.3f, 1.0f);                   // just above: counted
    EXPECT_EQ(d.step(s, grid({{0, 0}}, 0.9f)).interest, 5.0) << name;  // over-predicted (0, 0) does not count
    EXPECT_EQ(d.step(kNothing).interest, 0.0) << name;
  }
}

}  // namespace
