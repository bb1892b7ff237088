// The curiosity module (learn/curiosity.hpp): the paper's forward model beside a world, its signals read its
// predictions, and step 6 trains it on every transition.

#include "autotelic/learn/curiosity.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/signals/prediction_error.hpp"

using namespace autotelic;

namespace {

constexpr double kTol = 1e-12;

std::vector<float> image(std::uint64_t seed) {
  core::Rng rng(seed, core::Stream::kWorld);
  std::vector<float> s(400);
  for (float& v : s) v = rng.uniform(0.0, 1.0) < 0.2 ? 0.8f : 0.0f;
  return s;
}

learn::Curiosity make(std::vector<learn::CuriosityTerm> terms) {
  return learn::make_curiosity({}, 0.1f, {}, terms, 7);
}

}  // namespace

TEST(Curiosity, PredictionErrorsRewardIsTheSquaredErrorOfItsOwnPrediction) {
  learn::Curiosity cur = make({{"prediction-error", 1.0}});
  learn::begin_leg_curiosity(cur);
  const std::vector<float> s = image(1), next = image(2);
  learn::predict(cur, 0.25f, 2, s);
  const std::vector<float> p = cur.net.prediction;
  const learn::CuriosityStep out = learn::observe(cur, next, 0.0);
  EXPECT_TRUE(out.compared);
  EXPECT_NEAR(out.reward, learn::squared_error(next, p), kTol);
  EXPECT_NEAR(out.tss, out.reward, kTol);
}

TEST(Curiosity, WeightsScaleAndSumTheParts) {
  learn::Curiosity one = make({{"prediction-error", 1.0}});
  learn::Curiosity two = make({{"prediction-error", 0.5}, {"external-score", 2.0}});
  for (learn::Curiosity* c : {&one, &two}) {
    learn::begin_leg_curiosity(*c);
    learn::predict(*c, 0.5f, 4, image(3));
  }
  const double pe = learn::observe(one, image(4), 0.3).reward;
  EXPECT_NEAR(learn::observe(two, image(4), 0.3).reward, 0.5 * pe + 2.0 * 0.3, kTol);
}

TEST(Curiosity, StepSixLearnsARepeatedTransition) {
  learn::Curiosity cur = make({{"prediction-error", 1.0}});
  const std::vector<float> s = image(5), next = image(6);
  double first = 0.0, last = 0.0;
  for (int k = 0; k < 200; ++k) {
    learn::begin_leg_curiosity(cur);
    learn::predict(cur, 0.5f, 4, s);
    last = learn::observe(cur, next, 0.0).tss;
    if (k == 0) first = last;
  }
  EXPECT_LT(last, 0.1 * first);
}

TEST(Curiosity, ALegStartForgetsThePredictionButNotTheWeights) {
  learn::Curiosity cur = make({{"prediction-error", 1.0}});
  learn::predict(cur, 0.5f, 4, image(7));
  learn::observe(cur, image(8), 0.0);
  const std::vector<float> trained = cur.net.w.w_h_p;
  learn::predict(cur, 0.5f, 4, image(8));
  learn::begin_leg_curiosity(cur);
  const learn::CuriosityStep out = learn::observe(cur, image(9), 0.0);
  EXPECT_FALSE(out.compared);
  EXPECT_EQ(out.reward, 0.0);
  EXPECT_EQ(cur.net.w.w_h_p, trained);
  for (float c : cur.c) EXPECT_EQ(c, 0.5f);
}

TEST(Curiosity, StartsFromTheWeightsOfTheSeedsNetworkInitStream) {
  learn::Curiosity cur = make({{"rnd", 1.0}});
  core::Rng init(7, core::Stream::kNetworkInit);
  const learn::Srn net = learn::make_srn({}, init);
  EXPECT_EQ(cur.net.w.w_s_h, net.w.w_s_h);
  EXPECT_EQ(cur.net.w.w_h_p, net.w.w_h_p);
}

TEST(Curiosity, ATransitionNeverAllocates) {
  learn::Curiosity cur =
      make({{"prediction-error", 1.0}, {"rnd", 1.0}, {"learning-progress", 1.0}, {"error-centroid", 1.0}});
  const std::vector<float> s = image(10), next = image(11);
  learn::predict(cur, 0.5f, 4, s);
  learn::observe(cur, next, 0.0);
  const long before = testing_support::allocations();
  for (int k = 0; k < 20; ++k) {
    learn::predict(cur, 0.5f, 4, k % 2 ? s : next);
    learn::observe(cur, k % 2 ? next : s, 0.0);
  }
  EXPECT_EQ(testing_support::allocations(), before);
}

namespace {

// S of two banks, a predicted one of 3 cells and an input-only one of 2 after it: S has 5 cells, P 3.
core::BankLayout two_banks() {
  core::BankLayout l;
  l.banks.push_back({"camera", 3, 1, true, 1.0, 0, 0, {}});
  l.banks.push_back({"heading", 2, 1, false, 1.0, 3, -1, {}});
  l.s_size = 5;
  l.p_size = 3;
  return l;
}

learn::SrnParams shape_of(const core::BankLayout& l) {
  learn::SrnParams p;
  p.state = l.s_size;
  p.prediction = l.p_size;
  p.hidden = p.context = 4;
  return p;
}

}  // namespace

TEST(Curiosity, WithSeveralBanksItReadsAllOfSAndComparesThePredictedBanks) {
  const core::BankLayout layout = two_banks();
  const std::vector<learn::CuriosityTerm> terms{{"prediction-error", 1.0}};
  learn::Curiosity cur = learn::make_curiosity(shape_of(layout), 0.1f, {}, terms, 7, layout);
  learn::begin_leg_curiosity(cur);
  const std::vector<float> s{0.1f, 0.2f, 0.3f, 0.9f, 0.8f}, next{0.4f, 0.5f, 0.6f, 0.7f, 0.1f};
  learn::predict(cur, 0.5f, 4, s);
  ASSERT_EQ(cur.net.prediction.size(), 3u);
  const std::vector<float> p = cur.net.prediction;
  const std::vector<float> target(next.begin(), next.begin() + 3);
  const learn::CuriosityStep out = learn::observe(cur, next, 0.0);
  EXPECT_NEAR(out.tss, learn::squared_error(target, p), kTol);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(cur.error[i], target[i] - p[i]);
}

TEST(Curiosity, WithSeveralBanksTheInputOnlyBankChangesThePredictionNotTheTarget) {
  const core::BankLayout layout = two_banks();
  const std::vector<learn::CuriosityTerm> terms{{"prediction-error", 1.0}};
  learn::Curiosity a = learn::make_curiosity(shape_of(layout), 0.1f, {}, terms, 7, layout);
  learn::Curiosity b = learn::make_curiosity(shape_of(layout), 0.1f, {}, terms, 7, layout);
  learn::predict(a, 0.5f, 4, std::vector<float>{0.1f, 0.2f, 0.3f, 0.0f, 0.0f});
  learn::predict(b, 0.5f, 4, std::vector<float>{0.1f, 0.2f, 0.3f, 1.0f, 1.0f});
  EXPECT_NE(a.net.prediction, b.net.prediction);  // the heading is an input
  const std::vector<float> pa = a.net.prediction, pb = b.net.prediction;
  const std::vector<float> target{0.4f, 0.5f, 0.6f};
  EXPECT_NEAR(learn::observe(a, std::vector<float>{0.4f, 0.5f, 0.6f, 0.0f, 0.0f}, 0.0).tss,
              learn::squared_error(target, pa), kTol);
  EXPECT_NEAR(learn::observe(b, std::vector<float>{0.4f, 0.5f, 0.6f, 1.0f, 1.0f}, 0.0).tss,
              learn::squared_error(target, pb), kTol);
}

// RewardScaling::kInterestStd (learn/reward.hpp): each scalar-route part's interest over its own running
// spread, a map-route part's r as it is; the unscaled twin module shows each part's raw value.
TEST(Curiosity, InterestStdScalesEachScalarPartOverItsOwnSpread) {
  const std::vector<learn::CuriosityTerm> terms{
      {"prediction-error", 0.5}, {"rnd", 2.0}, {"error-centroid", 1.0}};
  learn::Curiosity raw = make(terms), scaled = make(terms);
  scaled.scaling = learn::RewardScaling::kInterestStd;
  scaled.scale_params.rate = 0.05;
  learn::begin_leg_curiosity(raw);
  learn::begin_leg_curiosity(scaled);
  std::vector<learn::RewardScale> expected(2);
  int scaled_steps = 0;
  for (int k = 0; k < 60; ++k) {
    const std::vector<float> s = image(10 + k % 7), next = image(10 + (k + 1) % 7);
    learn::predict(raw, 0.125f * (k % 9), k % 9, s);
    learn::predict(scaled, 0.125f * (k % 9), k % 9, s);
    const learn::CuriosityStep a = learn::observe(raw, next, 0.0);
    const learn::CuriosityStep b = learn::observe(scaled, next, 0.0);
    ASSERT_EQ(a.interest, b.interest) << "step " << k;
    const double pe = learn::scaled_reward(expected[0], 0.05, raw.part_reward[0]);
    const double rnd = learn::scaled_reward(expected[1], 0.05, raw.part_reward[1]);
    ASSERT_EQ(scaled.part_reward[0], pe) << "step " << k;
    ASSERT_EQ(scaled.part_reward[1], rnd) << "step " << k;
    ASSERT_EQ(scaled.part_reward[2], raw.part_reward[2]) << "step " << k;  // the map route's r
    ASSERT_NEAR(b.reward, 0.5 * pe + 2.0 * rnd + raw.part_reward[2], kTol) << "step " << k;
    scaled_steps += pe != raw.part_reward[0];
  }
  EXPECT_GT(scaled_steps, 50);
}
