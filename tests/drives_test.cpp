// drives (learn/signals/drives.hpp): the change of the robot's well-being W_t as the interest of the
// scalar route (or its level), whatever the images.

#include "autotelic/learn/signals/drives.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "signal_test_support.hpp"

using namespace autotelic;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

Feedback step_with(Driver& d, double wellbeing, const std::vector<float>& s = kNothing) {
  SignalInput in{s, kNothing, kNothing, 4};
  in.wellbeing = wellbeing;
  return d.signal->step(in, d.map);
}

struct LevelDriver : Driver {
  LevelDriver() : Driver("drives") {
    SignalParams p = params_at_0_3();
    p.drives.reward = DrivesReward::kLevel;
    signal = make_signal("drives", p);
  }
};

}  // namespace

TEST(Drives, InterestIsTheChangeOfWellbeingSinceThePreviousStep) {
  Driver d("drives");
  const std::vector<double> w = {0.5, 0.7, 0.4, 0.4, -0.3, 0.9};
  EXPECT_EQ(step_with(d, w[0]).interest, 0.0);  // the first step seen has no W_(t-1)
  for (std::size_t t = 1; t < w.size(); ++t) EXPECT_EQ(step_with(d, w[t]).interest, w[t] - w[t - 1]) << t;
}

TEST(Drives, TheFirstStepAfterAResetHasNoChangeAndNoReinforcement) {
  Driver d("drives");
  for (double w : {0.1, 0.2, 0.1, 0.3, 0.2}) step_with(d, w);
  d.signal->reset();
  const Feedback first = step_with(d, 0.9);  // far above the last leg's 0.2: no change is made of it
  EXPECT_EQ(first.interest, 0.0);
  EXPECT_EQ(first.r, 0);
  EXPECT_EQ(step_with(d, 0.95).interest, 0.95 - 0.9);
}

TEST(Drives, AReinforcedChangeIsAboveTheUsualOne) {
  Driver d("drives");
  double w = 0.0;
  for (int k = 0; k < 200; ++k) step_with(d, w += (k % 2 ? 0.01 : -0.01));  // changes of about 0
  EXPECT_EQ(step_with(d, w + 0.5).r, 1);                                    // well-being rose
  EXPECT_EQ(step_with(d, w - 0.5).r, -1);                                   // and fell
}

TEST(Drives, TheFirstStepLeavesTheBaselineAlone) {
  // After a reset the first step holds: the next change is compared with the old baseline, not with 0.
  Driver a("drives"), b("drives");
  for (Driver* d : {&a, &b}) {
    for (int k = 0; k < 100; ++k) step_with(*d, 0.05 * k);  // changes of 0.05: the baseline near 0.05
  }
  b.signal->reset();
  step_with(b, 2.0);
  core::ByteWriter wa, wb;
  a.signal->save(wa);
  b.signal->save(wb);
  // The reinforcement comparison's part (started, b, s) comes first and is untouched.
  constexpr std::size_t kComparisonBytes = 1 + 2 * sizeof(double);
  EXPECT_EQ(wa.bytes().substr(0, kComparisonBytes), wb.bytes().substr(0, kComparisonBytes));
}

TEST(Drives, LevelModeTakesWellbeingItself) {
  LevelDriver d;
  EXPECT_EQ(step_with(d, 0.25).interest, 0.25);  // a level needs no previous step
  EXPECT_EQ(step_with(d, -0.5).interest, -0.5);
  d.signal->reset();
  EXPECT_EQ(step_with(d, 0.75).interest, 0.75);
}

TEST(Drives, LevelModeRewardsAHigherWellbeingThanUsual) {
  LevelDriver d;
  for (int k = 0; k < 200; ++k) step_with(d, k % 2 ? 0.4 : 0.6);
  EXPECT_EQ(step_with(d, 0.9).r, 1);
  EXPECT_EQ(step_with(d, 0.1).r, -1);
}

TEST(Drives, IsOnTheScalarRouteAndDrawsTheErrorMap) {
  Driver d("drives");
  EXPECT_EQ(d.signal->route(), Route::kScalar);
  EXPECT_EQ(d.signal->map_info().kind, MapKind::kError);
  step_with(d, 0.5, square(3, 3));
  EXPECT_FLOAT_EQ(d.map[3 * kWidth + 3], 1.0f);         // E_t = S_t - P_(t-1)
  EXPECT_EQ(step_with(d, 0.5, square(3, 3)).tau, 0.0);  // the boredom rule: something left to learn
  EXPECT_EQ(step_with(d, 0.5).tau, 100.0);              // nothing left
}

TEST(Drives, StateSurvivesSaveAndRestoreMidSequence) {
  Driver a("drives"), b("drives");
  const std::vector<double> w = {0.3, 0.1, 0.6, 0.2, 0.8, 0.8, 0.5, 0.9, 0.0, 0.4};
  for (std::size_t t = 0; t < 5; ++t) step_with(a, w[t]);
  core::ByteWriter out;
  a.signal->save(out);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(b.signal->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  for (std::size_t t = 5; t < w.size(); ++t) {
    const Feedback fa = step_with(a, w[t]), fb = step_with(b, w[t]);
    EXPECT_EQ(fb.interest, w[t] - w[t - 1]) << t;  // W_(t-1) came back with the state
    EXPECT_EQ(fa.interest, fb.interest) << t;
    EXPECT_EQ(fa.r, fb.r) << t;
    EXPECT_EQ(fa.tau, fb.tau) << t;
  }
}

TEST(Drives, ABadStateIsRefused) {
  Driver a("drives");
  step_with(a, 0.5);
  core::ByteWriter out;
  a.signal->save(out);
  std::string bytes = out.bytes();
  bytes[1 + 2 * sizeof(double)] = 7;  // "has a previous step" is 0 or 1
  Driver b("drives");
  core::ByteReader in(bytes);
  EXPECT_NE(b.signal->restore(in), "");
}
