// PPO's pieces (learn/ppo.cpp): GAE on hand-computed chains, Adam's step on a hand-computed case, the clipped
// surrogate's branches, the categorical heads' gradient against finite differences, gradient-norm clipping,
// the shuffle and the rollout's bytes.

#include "autotelic/learn/ppo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

using namespace autotelic;
using namespace autotelic::learn;

namespace {
constexpr double kFloatTol = 1e-6;
}  // namespace

// Three transitions, gamma 0.9, lambda 0.8, bootstrapped from V = 0.3 after the last.
TEST(Gae, MatchesAHandComputedChain) {
  const std::vector<float> r = {1.0f, 0.0f, 2.0f}, v = {0.5f, 0.2f, 0.1f};
  std::vector<float> adv(3), ret(3);
  gae(r, v, 0.3, 0.9, 0.8, adv, ret);
  const double d2 = 2.0 + 0.9 * 0.3 - 0.1f;   // 2.17
  const double d1 = 0.0 + 0.9 * 0.1f - 0.2f;  // -0.11
  const double d0 = 1.0 + 0.9 * 0.2f - 0.5f;  // 0.68
  const double a2 = d2, a1 = d1 + 0.72 * a2, a0 = d0 + 0.72 * a1;
  EXPECT_NEAR(adv[2], a2, kFloatTol);
  EXPECT_NEAR(adv[1], a1, kFloatTol);
  EXPECT_NEAR(adv[0], a0, kFloatTol);
  EXPECT_NEAR(ret[0], a0 + 0.5f, kFloatTol);
}

// Nothing terminates: a leg or trial boundary inside the rollout changes nothing (the chain runs on), and a
// rollout boundary is a bootstrap from the value after it; with lambda 1 and the bootstrap the true next
// value, two half rollouts give the same advantages at their ends as the chain's one-step deltas say.
TEST(Gae, ARolloutBoundaryBootstrapsFromTheNextValue) {
  const std::vector<float> r = {0.5f, -1.0f, 0.25f, 1.0f}, v = {0.1f, 0.4f, -0.2f, 0.3f};
  std::vector<float> adv(4), ret(4);
  gae(r, v, 0.7, 0.95, 0.9, adv, ret);
  // The first half alone, bootstrapped from V_2: its last delta is the chain's delta_1.
  std::vector<float> adv_half(2), ret_half(2);
  gae(std::span<const float>(r).first(2), std::span<const float>(v).first(2), v[2], 0.95, 0.9, adv_half,
      ret_half);
  EXPECT_NEAR(adv_half[1], r[1] + 0.95 * v[2] - v[1], kFloatTol);
  // The whole chain's A_1 adds gamma lambda A_2 to that delta.
  EXPECT_NEAR(adv[1], adv_half[1] + 0.95 * 0.9 * adv[2], 1e-5);
  // With lambda 0 every advantage is its one-step delta.
  gae(r, v, 0.7, 0.95, 0.0, adv, ret);
  for (int k = 0; k < 4; ++k) {
    const double next = k < 3 ? v[k + 1] : 0.7;
    EXPECT_NEAR(adv[k], r[k] + 0.95 * next - v[k], kFloatTol);
  }
}

// w = 1, g = 0.5, lr 0.1: m = 0.05, v = 0.00025; bias-corrected 0.5 and 0.25; step 0.1 * 0.5 / (0.5 + 1e-5).
TEST(Adam, FirstStepMatchesAHandComputedCase) {
  std::vector<float> w = {1.0f}, g = {0.5f};
  const TensorAndGrad t[] = {{w, g}};
  Adam adam = make_adam(1);
  adam_step(t, adam, 0.1);
  EXPECT_EQ(adam.steps, 1);
  EXPECT_NEAR(adam.m[0], 0.05, kFloatTol);
  EXPECT_NEAR(adam.v[0], 0.00025, 1e-8);  // (1 - 0.999) in float
  EXPECT_NEAR(w[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-5), kFloatTol);
  // A second step with the same gradient: m = 0.095, v = 0.00049975, corrections 0.19 and 0.001999.
  adam_step(t, adam, 0.1);
  const double mhat = 0.095 / 0.19, vhat = 0.00049975 / (1.0 - 0.999 * 0.999);
  EXPECT_NEAR(w[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-5) - 0.1 * mhat / (std::sqrt(vhat) + 1e-5), 1e-5);
}

TEST(Adam, ARateOfZeroChangesNothing) {
  std::vector<float> w = {0.25f, -3.0f}, g = {0.5f, 2.0f};
  const TensorAndGrad t[] = {{w, g}};
  Adam adam = make_adam(2);
  adam_step(t, adam, 0.0);
  EXPECT_EQ(w[0], 0.25f);
  EXPECT_EQ(w[1], -3.0f);
}

TEST(ClipGradients, ScalesOnlyANormAboveTheLimit) {
  std::vector<float> w(2), g = {3.0f, 4.0f};
  const TensorAndGrad t[] = {{w, g}};
  EXPECT_DOUBLE_EQ(clip_gradients(t, 10.0), 5.0);
  EXPECT_EQ(g[0], 3.0f);
  EXPECT_NEAR(clip_gradients(t, 1.0), 5.0, 1e-12);
  EXPECT_NEAR(gradient_norm(t), 1.0, 1e-6);
}

// The clipped surrogate: inside the clip the gradient is -A r; a positive advantage with r above 1 + c, or a
// negative one with r below 1 - c, is clipped (no gradient); the other side of each keeps its gradient.
TEST(ClippedSurrogate, HasTheGradientOnlyWhereTheRatioIsNotClipped) {
  const double c = 0.2;
  Surrogate s = clipped_surrogate(std::log(1.1), 0.0, 2.0, c);
  EXPECT_NEAR(s.d_logp, -2.0 * 1.1, 1e-12);
  EXPECT_FALSE(s.clipped);
  s = clipped_surrogate(std::log(1.5), 0.0, 2.0, c);
  EXPECT_EQ(s.d_logp, 0.0);
  EXPECT_NEAR(s.loss, -2.0 * 1.2, 1e-12);
  EXPECT_TRUE(s.clipped);
  s = clipped_surrogate(std::log(0.5), 0.0, 2.0, c);  // A > 0, r < 1 - c: the unclipped term is the min
  EXPECT_NEAR(s.d_logp, -2.0 * 0.5, 1e-12);
  EXPECT_TRUE(s.clipped);
  s = clipped_surrogate(std::log(0.5), 0.0, -1.0, c);  // A < 0, r < 1 - c: clipped
  EXPECT_EQ(s.d_logp, 0.0);
  s = clipped_surrogate(std::log(1.5), 0.0, -1.0, c);  // A < 0, r > 1 + c: unclipped
  EXPECT_NEAR(s.d_logp, 1.5, 1e-12);
  EXPECT_NEAR(clipped_surrogate(0.3, 0.3, 1.0, c).approx_kl, 0.0, 1e-15);
  EXPECT_NEAR(clipped_surrogate(std::log(2.0), 0.0, 1.0, c).approx_kl, 1.0 - std::log(2.0), 1e-12);
}

// d_logp ln p_k + d_entropy H at the logits, against central finite differences.
TEST(CategoryGradient, MatchesFiniteDifferences) {
  std::vector<float> logits = {0.3f, -1.2f, 0.8f, 0.0f, 2.0f, -0.4f, 0.1f, 0.5f, -2.0f};
  std::vector<float> probs(9), grad(9);
  const int k = 2;
  const double d_logp = 0.7, d_entropy = -0.3;
  auto f = [&](const std::vector<float>& l) {
    std::vector<double> e(l.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < l.size(); ++i) sum += e[i] = std::exp(static_cast<double>(l[i]));
    double h = 0.0;
    for (double x : e) h -= (x / sum) * std::log(x / sum);
    return d_logp * std::log(e[k] / sum) + d_entropy * h;
  };
  softmax(logits, probs);
  category_gradient(probs, k, d_logp, d_entropy, grad);
  for (std::size_t i = 0; i < logits.size(); ++i) {
    std::vector<float> up = logits, down = logits;
    const float eps = 1e-3f;
    up[i] += eps;
    down[i] -= eps;
    const double fd = (f(up) - f(down)) / (static_cast<double>(up[i]) - down[i]);
    EXPECT_NEAR(grad[i], fd, 1e-4) << "logit " << i;
  }
}

TEST(Categorical, SoftmaxSumsToOneAndSamplingFollowsIt) {
  std::vector<float> logits = {0.0f, std::log(3.0f), -50.0f}, probs(3);
  softmax(logits, probs);
  EXPECT_NEAR(probs[0] + probs[1] + probs[2], 1.0, 1e-6);
  core::Rng rng(7);
  int counts[3] = {};
  for (int i = 0; i < 20000; ++i) ++counts[sample_category(probs, rng)];
  EXPECT_NEAR(counts[1] / 20000.0, 0.75, 0.015);
  EXPECT_EQ(counts[2], 0);
  EXPECT_NEAR(log_category(probs, 1), std::log(0.75), 1e-6);
  EXPECT_NEAR(category_entropy(std::vector<float>{0.5f, 0.5f}), std::log(2.0), 1e-12);
}

TEST(Rollout, TheShuffleIsAPermutation) {
  Rollout r = make_rollout(64, 3, 0, 1);
  core::Rng rng(3);
  shuffle_order(r, rng);
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(64);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  EXPECT_NE(r.order, identity);
}

TEST(Rollout, SaveAndRestoreKeepTheStoredTransitions) {
  Rollout a = make_rollout(8, 3, 2, 1);
  a.count = 5;
  a.reward_pending = true;
  for (std::size_t i = 0; i < a.x.size(); ++i) a.x[i] = 0.5f * static_cast<float>(i);
  for (int k = 0; k < 5; ++k) a.logp[k] = -0.1f * k, a.reward[k] = static_cast<float>(k);
  core::ByteWriter out;
  save_rollout(a, out);
  Rollout b = make_rollout(8, 3, 2, 1);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_rollout(b, in), "");
  EXPECT_EQ(b.count, 5);
  EXPECT_TRUE(b.reward_pending);
  EXPECT_TRUE(std::equal(a.x.begin(), a.x.begin() + 15, b.x.begin()));
  EXPECT_EQ(a.logp, b.logp);
  Rollout small = make_rollout(4, 3, 2, 1);  // a count beyond the capacity is refused
  core::ByteReader again(out.bytes());
  EXPECT_NE(restore_rollout(small, again), "");
  core::ByteReader cut(std::string_view(out.bytes()).substr(0, 20));
  EXPECT_NE(restore_rollout(b, cut), "");
}
