#include "autotelic/learn/crbp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/srn.hpp"

namespace {

using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;

TEST(CrbpAlpha, FallsLinearlyFromAlphaMaxToZero) {
  const CrbpParams p;
  EXPECT_DOUBLE_EQ(crbp_alpha(p, 0.0), 50.0);
  EXPECT_DOUBLE_EQ(crbp_alpha(p, 50.0), 25.0);
  EXPECT_DOUBLE_EQ(crbp_alpha(p, 100.0), 0.0);
}

TEST(CrbpBitProbability, IsTheSigmoidOfTheActivation) {
  const CrbpParams p;
  EXPECT_DOUBLE_EQ(crbp_bit_probability(p, 50.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(crbp_bit_probability(p, 50.0, 0.6), 1.0 / (1.0 + std::exp(-25.0 * 0.1)));
  constexpr double kTol = 1e-15;  // double rounding of 1 - p
  EXPECT_NEAR(crbp_bit_probability(p, 50.0, 0.4), 1.0 - crbp_bit_probability(p, 50.0, 0.6), kTol);
}

TEST(CrbpBitProbability, IsAFairCoinAtTau100) {
  const CrbpParams p;
  for (double x : {0.0, 0.2, 0.5, 0.9, 1.0}) EXPECT_EQ(crbp_bit_probability(p, 100.0, x), 0.5) << x;
}

TEST(CrbpBitProbability, IsTheStepRuleAtTau0) {
  const CrbpParams p;
  EXPECT_EQ(crbp_bit_probability(p, 0.0, 0.5), 0.0);
  EXPECT_EQ(crbp_bit_probability(p, 0.0, 0.5000001), 1.0);
  EXPECT_EQ(crbp_bit_probability(p, 0.0, 0.1), 0.0);
}

TEST(CrbpBinarise, AtTau0IsActivationAboveOneHalfAndDrawsNothing) {
  const std::vector<float> x = {0.5f, std::nextafter(0.5f, 1.0f), std::nextafter(0.5f, 0.0f), 0.0f, 1.0f,
                                0.9f};
  std::vector<float> bits(x.size());
  Rng motor(1, Stream::kMotor);
  const Rng before = motor;
  crbp_binarise(CrbpParams{}, x, 0.0, motor, bits);
  EXPECT_EQ(bits, (std::vector<float>{0, 1, 0, 0, 1, 1}));
  EXPECT_EQ(motor, before);
}

TEST(CrbpBinarise, DrawsOneUniformPerBitInBitOrder) {
  const CrbpParams p;
  const std::vector<float> x = {0.1f, 0.5f, 0.55f, 0.9f, 0.3f, 0.7f, 0.45f, 0.6f};
  std::vector<float> bits(x.size());
  Rng motor(2, Stream::kMotor), replay(2, Stream::kMotor);
  for (int round = 0; round < 100; ++round) {
    crbp_binarise(p, x, 50.0, motor, bits);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool one = replay.uniform() < crbp_bit_probability(p, 50.0, x[i]);
      ASSERT_EQ(bits[i], one ? 1.0f : 0.0f) << "round " << round << " bit " << i;
    }
  }
  EXPECT_EQ(motor, replay);
}

TEST(CrbpBinarise, BitFrequenciesMatchTheBitProbability) {
  constexpr int kDraws = 200000;
  constexpr double kSigmas = 5.0;  // a false alarm about once in 3.5 million checks
  const CrbpParams p;
  const std::vector<float> x = {0.02f, 0.3f, 0.45f, 0.5f, 0.52f, 0.6f, 0.8f, 0.98f};
  std::vector<float> bits(x.size());
  for (double tau : {0.0, 25.0, 50.0, 75.0, 100.0}) {
    Rng motor(3, Stream::kMotor);
    std::vector<int> ones(x.size(), 0);
    for (int d = 0; d < kDraws; ++d) {
      crbp_binarise(p, x, tau, motor, bits);
      for (std::size_t i = 0; i < x.size(); ++i) ones[i] += bits[i] == 1.0f;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double prob = crbp_bit_probability(p, tau, x[i]);
      const double sigma = std::sqrt(prob * (1.0 - prob) / kDraws);
      EXPECT_NEAR(static_cast<double>(ones[i]) / kDraws, prob, kSigmas * sigma)
          << "tau " << tau << " x " << x[i];
    }
  }
}

TEST(CrbpTarget, RewardCopiesTheAction) {
  const std::vector<float> action = {1, 0, 0, 1, 1, 0, 1, 0};
  std::vector<float> target(8);
  crbp_target(action, 1, target);
  EXPECT_EQ(target, action);
}

TEST(CrbpTarget, PunishmentComplementsTheAction) {
  const std::vector<float> action = {1, 0, 0, 1, 1, 0, 1, 0};
  std::vector<float> target(8);
  crbp_target(action, -1, target);
  EXPECT_EQ(target, (std::vector<float>{0, 1, 1, 0, 0, 1, 0, 1}));
}

// The probability that step 7 at tau 50 produces exactly `action` from the network's motor pass.
double action_probability(const Srn& net, const std::vector<float>& action) {
  double prob = 1.0;
  for (std::size_t i = 0; i < action.size(); ++i) {
    const double one = crbp_bit_probability(CrbpParams{}, 50.0, net.motor_out[i]);
    prob *= action[i] == 1.0f ? one : 1.0 - one;
  }
  return prob;
}

// Steps 4, 5 and 7 on one fixed input: the action chosen at tau 0, trained toward with reward r and
// the SPEC's rates; returns the probability of that action before and after.
std::pair<double, double> train_on_own_action(int r) {
  Rng init(5, Stream::kNetworkInit);
  Srn net = make_srn(SrnParams{}, init);
  std::vector<float> s(400, 0.0f);
  for (int row = 3; row < 8; ++row) {
    for (int col = 18; col < 22; ++col) s[row * 40 + col] = 1.0f;
  }
  const std::vector<float> c(30, 0.5f);
  motor_forward(net, s, c);
  std::vector<float> action(8), target(8);
  Rng motor(5, Stream::kMotor);
  crbp_binarise(CrbpParams{}, net.motor_out, 0.0, motor, action);
  const double before = action_probability(net, action);
  crbp_target(action, r, target);
  motor_backprop(net, s, c, target, r > 0 ? 0.5f : 0.1f);
  motor_forward(net, s, c);
  return {before, action_probability(net, action)};
}

constexpr double kMinChange = 1.01;  // one pass must move the probability by at least 1 %

TEST(Crbp, RewardMakesTheActionMoreLikely) {
  const auto [before, after] = train_on_own_action(+1);
  EXPECT_GT(after, before * kMinChange);
}

TEST(Crbp, PunishmentMakesTheActionLessLikely) {
  const auto [before, after] = train_on_own_action(-1);
  EXPECT_LT(after, before / kMinChange);
}

}  // namespace
