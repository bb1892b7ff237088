// The shared reward rule (learn/reward.hpp): each named scaling on a short sequence worked by hand, the
// routes of signal_reward, and the actor-critic's ac.reward_norm naming the same scalings as before.

#include "autotelic/learn/reward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

#include "autotelic/learn/actor_critic.hpp"

using namespace autotelic;
using learn::RewardScaling;

namespace {

constexpr double kTol = 1e-12;

}  // namespace

TEST(RewardScaling, NoneReturnsTheRewardAndKeepsNoStatistics) {
  learn::RewardScale scale;
  EXPECT_EQ(learn::scale_reward(RewardScaling::kNone, {}, scale, 2.5), 2.5);
  EXPECT_EQ(learn::scale_reward(RewardScaling::kNone, {}, scale, -1.0), -1.0);
  EXPECT_EQ(scale.count, 0);
}

// 1, 3, 2 at rate 0.01 (rates 1, 1/2, 1/3: plain averages). n = 1: mean 1, variance 0, reward 0. n = 2:
// d = 2, mean 2, variance (1/2)(0 + (1/2) 4) = 1: reward 3 / 1. n = 3: d = 0, mean 2, variance
// (2/3)(1 + 0) = 2/3: reward 2 / sqrt(2/3).
TEST(RewardScaling, InterestStdDividesByTheRunningSpreadOfTheRewards) {
  learn::RewardScale scale;
  const learn::RewardScaleParams params{.rate = 0.01, .gamma = 0.5};
  EXPECT_EQ(learn::scale_reward(RewardScaling::kInterestStd, params, scale, 1.0), 0.0);
  EXPECT_NEAR(learn::scale_reward(RewardScaling::kInterestStd, params, scale, 3.0), 3.0, kTol);
  EXPECT_NEAR(learn::scale_reward(RewardScaling::kInterestStd, params, scale, 2.0),
              2.0 / std::sqrt(2.0 / 3.0), kTol);
  EXPECT_EQ(scale.discounted_return, 0.0);  // the gamma is not used
}

TEST(RewardScaling, InterestStdIsTheActorCriticsScaledReward) {
  learn::RewardScale a, b;
  for (double r : {0.3, 1.7, 0.2, 0.9, 4.0, 0.0}) {
    EXPECT_EQ(learn::scale_reward(RewardScaling::kInterestStd, {.rate = 0.01}, a, r),
              learn::scaled_reward(b, 0.01, r));
  }
}

// 1, 2, 2 with gamma 0.5: G = 1, 2.5, 3.25. n = 1: variance 0, reward 0. n = 2: d = 1.5, mean 1.75, variance
// (1/2)(0 + (1/2) 2.25) = 0.5625, sd 0.75: reward 2 / 0.75. n = 3: d = 1.5, mean 2.25, variance
// (2/3)(0.5625 + (1/3) 2.25) = 0.875: reward 2 / sqrt(0.875).
TEST(RewardScaling, ReturnStdDividesByTheRunningSpreadOfTheDiscountedReturn) {
  learn::RewardScale scale;
  const learn::RewardScaleParams params{.rate = 0.01, .gamma = 0.5};
  EXPECT_EQ(learn::scale_reward(RewardScaling::kReturnStd, params, scale, 1.0), 0.0);
  EXPECT_NEAR(learn::scale_reward(RewardScaling::kReturnStd, params, scale, 2.0), 2.0 / 0.75, kTol);
  EXPECT_NEAR(scale.discounted_return, 2.5, kTol);
  EXPECT_NEAR(learn::scale_reward(RewardScaling::kReturnStd, params, scale, 2.0), 2.0 / std::sqrt(0.875),
              kTol);
  EXPECT_NEAR(scale.discounted_return, 3.25, kTol);
  EXPECT_NEAR(scale.mean, 2.25, kTol);
}

// After begin_episode G restarts at 0 (else it would be 0.5 * 3.25 + 1) and the spread is kept: the fourth
// value is G = 1, at rate 1/4 against the mean 2.25 and variance 0.875 of the first three.
TEST(RewardScaling, AnEpisodeRestartsTheReturnAndKeepsTheSpread) {
  learn::RewardScale scale;
  const learn::RewardScaleParams params{.rate = 0.01, .gamma = 0.5};
  for (double r : {1.0, 2.0, 2.0}) learn::scale_reward(RewardScaling::kReturnStd, params, scale, r);
  learn::begin_episode(scale);
  EXPECT_EQ(scale.discounted_return, 0.0);
  EXPECT_EQ(scale.count, 3);
  const double a = 0.25, d = 1.0 - 2.25;
  const double variance = (1.0 - a) * (0.875 + a * d * d);
  EXPECT_NEAR(learn::scale_reward(RewardScaling::kReturnStd, params, scale, 1.0), 1.0 / std::sqrt(variance),
              kTol);
  EXPECT_NEAR(scale.discounted_return, 1.0, kTol);
}

TEST(RewardScaling, AConstantReturnGivesNoReward) {
  learn::RewardScale scale;
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(learn::scale_reward(RewardScaling::kReturnStd, {.rate = 0.01, .gamma = 0.0}, scale, 0.7), 0.0);
}

TEST(SignalReward, AMapRouteSignalGivesItsRAndAMixItsOwnReward) {
  learn::Feedback fb;
  fb.r = -1;
  fb.interest = 12.0;
  fb.reward = 0.25;
  learn::RewardScale scale;
  EXPECT_EQ(learn::signal_reward(learn::Route::kMap, fb, RewardScaling::kInterestStd, {}, scale), -1.0);
  EXPECT_EQ(learn::signal_reward(learn::Route::kMixed, fb, RewardScaling::kInterestStd, {}, scale), 0.25);
  EXPECT_EQ(scale.count, 0);
  EXPECT_EQ(learn::signal_reward(learn::Route::kScalar, fb, RewardScaling::kNone, {}, scale), 12.0);
  EXPECT_EQ(learn::signal_reward(learn::Route::kScalar, fb, RewardScaling::kInterestStd, {}, scale), 0.0);
  EXPECT_EQ(scale.count, 1);
}

TEST(RewardScaling, AcRewardNormStillNamesTheSameScalings) {
  EXPECT_EQ(learn::scaling_of(learn::RewardNorm::kStd), RewardScaling::kInterestStd);
  EXPECT_EQ(learn::scaling_of(learn::RewardNorm::kNone), RewardScaling::kNone);
  EXPECT_EQ(core::name_of(learn::choices(learn::RewardNorm{}), learn::RewardNorm::kStd), "std");
  EXPECT_EQ(core::name_of(learn::choices(learn::RewardNorm{}), learn::RewardNorm::kNone), "none");
  EXPECT_EQ(learn::ActorCriticParams{}.reward_norm, learn::RewardNorm::kStd);
}

TEST(RewardScaling, EveryScalingHasItsName) {
  EXPECT_EQ(core::names_of(learn::choices(RewardScaling{})), "none, interest-std, return-std");
  RewardScaling s = RewardScaling::kNone;
  EXPECT_TRUE(core::parse_named(learn::choices(RewardScaling{}), "return-std", s));
  EXPECT_EQ(s, RewardScaling::kReturnStd);
  EXPECT_FALSE(core::parse_named(learn::choices(RewardScaling{}), "std", s));
}
