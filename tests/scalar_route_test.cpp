// The scalar route (learn/signals/scalar_route.hpp): reinforcement comparison against a running baseline
// and spread for r, the paper's boredom rule (or a constant) for tau.

#include "autotelic/learn/signals/scalar_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using namespace autotelic::learn;

namespace {

constexpr double kTol = 1e-12;
constexpr float kThreshold = 0.3f;

// An error map of 40 x 10 zeros with cell 0 set to `first`.
std::vector<float> map_with(float first = 0.0f) {
  std::vector<float> m(400, 0.0f);
  m[0] = first;
  return m;
}

const std::vector<float> kBusy = map_with(0.9f);  // something in view is unpredicted: tau 0

// Rate 0.5, dead zone 0.5: b and s move by halves, numbers exact in binary.
ComparisonParams halves() {
  ComparisonParams p;
  p.rate = 0.5;
  p.dead_zone = 0.5;
  return p;
}

}  // namespace

TEST(ScalarRoute, TheFirstInterestOnlySetsTheBaseline) {
  ScalarRoute route(halves(), kThreshold);
  EXPECT_FALSE(route.started());
  const Feedback fb = route.follow(10.0, kBusy);
  EXPECT_EQ(fb.r, 0);
  EXPECT_EQ(fb.interest, 10.0);
  EXPECT_TRUE(route.started());
  EXPECT_EQ(route.baseline(), 10.0);
  EXPECT_EQ(route.spread(), 0.0);
}

TEST(ScalarRoute, MoreInterestThanTheBaselineIsRewarded) {
  ScalarRoute route(halves(), kThreshold);
  route.follow(10.0, kBusy);
  EXPECT_EQ(route.follow(12.0, kBusy).r, 1);  // band 0: any rise counts
}

TEST(ScalarRoute, LessInterestThanTheBaselineIsPunished) {
  ScalarRoute route(halves(), kThreshold);
  route.follow(10.0, kBusy);
  EXPECT_EQ(route.follow(8.0, kBusy).r, -1);
}

TEST(ScalarRoute, EqualToTheBaselineIsNeutral) {
  ScalarRoute route(halves(), kThreshold);
  route.follow(10.0, kBusy);
  EXPECT_EQ(route.follow(10.0, kBusy).r, 0);
}

TEST(ScalarRoute, BaselineAndSpreadMoveByTheRate) {
  ScalarRoute route(halves(), kThreshold);
  route.follow(10.0, kBusy);
  route.follow(12.0, kBusy);                  // deviation 2
  EXPECT_NEAR(route.baseline(), 11.0, kTol);  // 10 + 0.5 * 2
  EXPECT_NEAR(route.spread(), 1.0, kTol);     // 0 + 0.5 * (2 - 0)
  route.follow(9.0, kBusy);                   // deviation -2
  EXPECT_NEAR(route.baseline(), 10.0, kTol);  // 11 - 0.5 * 2
  EXPECT_NEAR(route.spread(), 1.5, kTol);     // 1 + 0.5 * (2 - 1)
}

TEST(ScalarRoute, TheDeadZoneIsTheSpreadTimesItsFactorOnEitherSide) {
  // b 11, s 1 after 10, 12; the band is 11 +- 0.5.
  auto primed = [] {
    ScalarRoute route(halves(), kThreshold);
    route.follow(10.0, kBusy);
    route.follow(12.0, kBusy);
    return route;
  };
  EXPECT_EQ(primed().follow(11.5, kBusy).r, 0);  // on the edge: inside
  EXPECT_EQ(primed().follow(10.5, kBusy).r, 0);
  EXPECT_EQ(primed().follow(11.25, kBusy).r, 0);
  EXPECT_EQ(primed().follow(11.625, kBusy).r, 1);
  EXPECT_EQ(primed().follow(10.375, kBusy).r, -1);
}

TEST(ScalarRoute, TheDefaultsUseRateAHundredthAndATenthOfTheSpread) {
  ScalarRoute route(ComparisonParams{}, kThreshold);
  route.follow(0.0, kBusy);
  route.follow(100.0, kBusy);  // b 1, s 1
  EXPECT_NEAR(route.baseline(), 1.0, kTol);
  EXPECT_NEAR(route.spread(), 1.0, kTol);
  EXPECT_EQ(route.follow(1.05, kBusy).r, 0);  // band 0.1
  EXPECT_EQ(route.follow(1.2, kBusy).r, 1);
}

TEST(ScalarRoute, BoredomIsTau100WhenNoCellExceedsTheErrorThreshold) {
  const ScalarRoute route(ComparisonParams{}, kThreshold);
  EXPECT_EQ(route.hold(0.0, map_with(0.0f)).tau, 100.0);
  EXPECT_EQ(route.hold(0.0, map_with(kThreshold)).tau, 100.0);  // at the threshold: not above
  EXPECT_EQ(route.hold(0.0, map_with(-0.9f)).tau, 100.0);       // over-predicted: nothing to learn
  EXPECT_EQ(route.hold(0.0, map_with(std::nextafter(kThreshold, 1.0f))).tau, 0.0);
  EXPECT_EQ(route.hold(0.0, kBusy).tau, 0.0);
}

TEST(ScalarRoute, FollowTakesTauFromTheBoredomRuleToo) {
  ScalarRoute route(ComparisonParams{}, kThreshold);
  EXPECT_EQ(route.follow(1.0, map_with(0.0f)).tau, 100.0);
  EXPECT_EQ(route.follow(1.0, kBusy).tau, 0.0);
}

TEST(ScalarRoute, TheConstantRuleGivesItsTauWhateverTheMap) {
  ComparisonParams p;
  p.tau_rule = TauRule::kConstant;
  p.tau = 37.5;
  ScalarRoute route(p, kThreshold);
  EXPECT_EQ(route.follow(1.0, map_with(0.0f)).tau, 37.5);
  EXPECT_EQ(route.follow(2.0, kBusy).tau, 37.5);
  EXPECT_EQ(route.hold(2.0, kBusy).tau, 37.5);
}

TEST(ScalarRoute, HoldGivesNoReinforcementAndLeavesTheBaselineAlone) {
  ScalarRoute route(halves(), kThreshold);
  const Feedback before = route.hold(5.0, kBusy);
  EXPECT_EQ(before.r, 0);
  EXPECT_EQ(before.interest, 5.0);
  EXPECT_FALSE(route.started());  // held steps do not start the comparison
  route.follow(10.0, kBusy);
  route.follow(12.0, kBusy);
  const Feedback held = route.hold(100.0, kBusy);
  EXPECT_EQ(held.r, 0);
  EXPECT_EQ(route.baseline(), 11.0);
  EXPECT_EQ(route.spread(), 1.0);
}

TEST(ScalarRoute, SaveAndRestoreKeepBaselineSpreadAndStart) {
  ScalarRoute a(halves(), kThreshold);
  a.follow(10.0, kBusy);
  a.follow(12.0, kBusy);
  ByteWriter out;
  a.save(out);
  ScalarRoute b(halves(), kThreshold);
  ByteReader in(out.bytes());
  ASSERT_EQ(b.restore(in), "");
  EXPECT_TRUE(b.started());
  EXPECT_EQ(b.baseline(), 11.0);
  EXPECT_EQ(b.spread(), 1.0);
  EXPECT_EQ(a.follow(11.625, kBusy).r, b.follow(11.625, kBusy).r);
  EXPECT_EQ(a.baseline(), b.baseline());
}

TEST(ScalarRoute, ARestoredRouteThatHadNotStartedStartsAtItsFirstInterest) {
  const ScalarRoute a(halves(), kThreshold);
  ByteWriter out;
  a.save(out);
  ScalarRoute b(halves(), kThreshold);
  b.follow(10.0, kBusy);
  ByteReader in(out.bytes());
  ASSERT_EQ(b.restore(in), "");
  EXPECT_FALSE(b.started());
  EXPECT_EQ(b.follow(3.0, kBusy).r, 0);
  EXPECT_EQ(b.baseline(), 3.0);
}

TEST(ScalarRoute, TruncatedOrBadBytesAreAnError) {
  ScalarRoute a(halves(), kThreshold);
  a.follow(10.0, kBusy);
  a.follow(12.0, kBusy);
  ByteWriter out;
  a.save(out);
  const std::string bytes = out.bytes();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ScalarRoute b(halves(), kThreshold);
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(b.restore(in), "") << n;
  }
  ByteWriter negative;
  negative.put<std::uint8_t>(1);
  negative.put(1.0);
  negative.put(-1.0);  // a spread below 0
  ScalarRoute b(halves(), kThreshold);
  ByteReader in(negative.bytes());
  EXPECT_NE(b.restore(in), "");
  EXPECT_FALSE(b.started());
}
