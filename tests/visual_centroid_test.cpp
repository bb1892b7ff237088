// Experiment 1's signal (learn/signals/visual_centroid.hpp) on hand-made images.

#include "autotelic/learn/signals/visual_centroid.hpp"

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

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

TEST(VisualCentroid, SaysItsMapIsTheImage) {
  const Driver d("visual-centroid");
  EXPECT_EQ(d.signal->map_info().kind, MapKind::kImage);
  EXPECT_EQ(d.signal->map_info().threshold, 0.0);
}

}  // namespace
