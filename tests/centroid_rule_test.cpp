// The shared map route (learn/signals/centroid_rule.hpp): centroids, the paper's r and tau rules, its state.

#include "autotelic/learn/signals/centroid_rule.hpp"

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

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
  EXPECT_NEAR(distance_from_center(CentroidParams{}, {true, 22.5, 8.5}), 5.0, kTol);
  EXPECT_NEAR(distance_from_center(CentroidParams{}, {true, 19.5, 4.5}), 0.0, kTol);
}

const Centroid kAbsent{};
const Centroid kFar{true, 30.0, 4.5};
const Centroid kNear{true, 25.0, 4.5};
const Centroid kMirrorOfNear{true, 14.0, 4.5};

TEST(CentroidReinforcement, NoCentroidIsPunished) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kNear, kAbsent), -1);
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kAbsent, kAbsent), -1);
}

TEST(CentroidReinforcement, AppearingCentroidIsRewarded) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kAbsent, kFar), 1);
}

TEST(CentroidReinforcement, MovingCloserIsRewarded) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kFar, kNear), 1);
}

TEST(CentroidReinforcement, MovingFartherIsPunished) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kNear, kFar), -1);
}

TEST(CentroidReinforcement, EqualDistanceIsNeutral) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kNear, kMirrorOfNear), 0);
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, true, kNear, kNear), 0);
}

TEST(CentroidReinforcement, FirstMapOfALegIsNeutral) {
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, false, kAbsent, kAbsent), 0);
  EXPECT_EQ(centroid_reinforcement(CentroidParams{}, false, kAbsent, kNear), 0);
}

TEST(CentroidTemperature, NoCentroidExploresAt100) {
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, kNear, kAbsent), 100.0);
  EXPECT_EQ(centroid_temperature(CentroidParams{}, false, kAbsent, kAbsent), 100.0);
}

TEST(CentroidTemperature, StayedPutOffCentreIs50) {
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, kNear, {true, 25.3, 4.6}), 50.0);
}

TEST(CentroidTemperature, StayedPutButCentredIs0) {
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, {true, 19.9, 4.5}, {true, 20.0, 4.6}), 0.0);
}

TEST(CentroidTemperature, MovedIs0) {
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, kNear, {true, 25.5, 4.5}),
            0.0);  // exactly 0.5 apart
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, kFar, kNear), 0.0);
}

TEST(CentroidTemperature, NeedsAPreviousCentroidToStayPut) {
  EXPECT_EQ(centroid_temperature(CentroidParams{}, false, kNear, kNear), 0.0);
  EXPECT_EQ(centroid_temperature(CentroidParams{}, true, kAbsent, kNear), 0.0);
}

TEST(CentroidRoute, CountWeightingGivesTheSameBitsAsWeightedCentroidOverRandomMaps) {
  // count_centroid sums whole numbers in integers; weighted_centroid of the 0/1 weights sums doubles.
  autotelic::core::Rng rng(5);
  CentroidParams p;
  for (int t = 0; t < 500; ++t) {
    std::vector<float> map(kWidth * kHeight), weights(kWidth * kHeight);
    const double density = rng.uniform();
    for (std::size_t i = 0; i < map.size(); ++i) {
      map[i] = static_cast<float>(rng.uniform(-1.0, 1.0) * (rng.uniform() < density ? 1.0 : 0.0));
      weights[i] = map[i] > 0.2f ? 1.0f : 0.0f;
    }
    CentroidRoute route(p, 0.2f, Weighting::kCount, CentroidRule::kInternal);
    const Centroid a = route.follow(map).centroid;
    const Centroid b = weighted_centroid(weights, kWidth, kHeight);
    ASSERT_EQ(a.present, b.present) << t;
    EXPECT_EQ(a.col, b.col) << t;  // bit for bit
    EXPECT_EQ(a.row, b.row) << t;
  }
}

TEST(CentroidRoute, StateSurvivesSaveAndRestoreBitForBit) {
  CentroidParams p;
  CentroidRoute a(p, 0.3f, Weighting::kCount, CentroidRule::kInternal);
  a.follow(square(30, 2));
  autotelic::core::ByteWriter out;
  a.save(out);
  CentroidRoute b(p, 0.3f, Weighting::kCount, CentroidRule::kInternal);
  autotelic::core::ByteReader in(out.bytes());
  ASSERT_EQ(b.restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  const Feedback fa = a.follow(square(25, 3)), fb = b.follow(square(25, 3));
  EXPECT_EQ(fa.r, fb.r);
  EXPECT_EQ(fa.tau, fb.tau);
  autotelic::core::ByteWriter again;
  b.save(again);
  autotelic::core::ByteWriter again_a;
  a.save(again_a);
  EXPECT_EQ(again.bytes(), again_a.bytes());
  std::string bad = out.bytes();
  bad[0] = 9;
  autotelic::core::ByteReader bad_in(bad);
  EXPECT_NE(b.restore(bad_in), "");
  autotelic::core::ByteReader short_in(std::string_view(out.bytes()).substr(0, 5));
  EXPECT_NE(b.restore(short_in), "");
}

}  // namespace
