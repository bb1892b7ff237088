// The actor-critic's pieces (learn/actor_critic.hpp): ln pi's gradient at the units and through the motor
// pass against finite differences for both sampling rules, the critic's TD(lambda) on a hand-computed chain,
// the reward scale, and the traces' save and restore.

#include "autotelic/learn/actor_critic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"

using namespace autotelic;
using namespace autotelic::learn;

namespace {

// A network small enough for finite differences, with a value unit and weights large enough that every
// term matters.
SrnParams small_params() {
  SrnParams p;
  p.state = 12;
  p.context = 4;
  p.hidden = 5;
  p.motor_out = 8;
  p.prediction = 6;
  p.value = 1;
  p.init_range = 0.5f;
  p.flat_spot = 0.0f;
  return p;
}

std::vector<float> inputs(int n, core::Rng& rng, bool sparse) {
  std::vector<float> v(n, 0.0f);
  for (float& x : v) {
    if (!sparse || rng.uniform() < 0.5) x = static_cast<float>(rng.uniform(0.1, 1.0));
  }
  return v;
}

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// ln pi(bits) of the network's motor pass on (s, c), in double from the float pass.
double log_pi(Srn net, AcSampling sampling, double tau, const std::vector<float>& s,
              const std::vector<float>& c, const std::vector<float>& bits) {
  motor_forward(net, s, c);
  std::vector<float> probs(net.params.motor_out);
  bit_probabilities(sampling, CrbpParams{}, tau, net.motor_out, probs);
  return log_probability(probs, bits);
}

double entropy_of(Srn net, AcSampling sampling, double tau, const std::vector<float>& s,
                  const std::vector<float>& c) {
  motor_forward(net, s, c);
  std::vector<float> probs(net.params.motor_out);
  bit_probabilities(sampling, CrbpParams{}, tau, net.motor_out, probs);
  return entropy(probs);
}

struct Tensor {
  const char* name;
  std::vector<float> SrnTensors::*weights;
  std::vector<float> Traces::*trace;
};
constexpr Tensor kActorTensors[] = {{"w_s_h", &SrnTensors::w_s_h, &Traces::w_s_h},
                                    {"w_c_h", &SrnTensors::w_c_h, &Traces::w_c_h},
                                    {"b_h", &SrnTensors::b_h, &Traces::b_h},
                                    {"w_h_mout", &SrnTensors::w_h_mout, &Traces::w_h_mout},
                                    {"b_mout", &SrnTensors::b_mout, &Traces::b_mout}};

// The gradient add_motor_gradient puts into zero traces against central differences of f over every actor
// weight.
template <class F>
void expect_trace_is_gradient(const Srn& start, const Traces& z, F f) {
  constexpr float kStep = 2e-3f;    // half step, weight units
  constexpr double kAbsTol = 2e-4;  // float rounding of the pass and of ln pi
  constexpr double kRelTol = 5e-3;  // truncation error of the central difference
  int checked = 0, nonzero = 0;
  for (const Tensor& t : kActorTensors) {
    const std::vector<float>& w = start.w.*t.weights;
    for (std::size_t i = 0; i < w.size(); ++i) {
      Srn probe = start;
      const float plus = w[i] + kStep, minus = w[i] - kStep;
      (probe.w.*t.weights)[i] = plus;
      const double f_plus = f(probe);
      (probe.w.*t.weights)[i] = minus;
      const double f_minus = f(probe);
      const double numeric = (f_plus - f_minus) / (static_cast<double>(plus) - minus);
      const double analytic = (z.*t.trace)[i];
      EXPECT_NEAR(analytic, numeric, kAbsTol + kRelTol * std::abs(numeric)) << t.name << "[" << i << "]";
      ++checked;
      nonzero += analytic != 0.0;
    }
  }
  EXPECT_GT(nonzero, checked / 2);  // a gradient of zeros would pass nothing
}

void check_log_pi_through_motor_pass(AcSampling sampling, double tau) {
  core::Rng rng(7);
  const Srn start = make_srn(small_params(), rng);
  const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
  Srn net = start;
  motor_forward(net, s, c);
  std::vector<float> probs(8), bits(8), grad(8);
  bit_probabilities(sampling, CrbpParams{}, tau, net.motor_out, probs);
  sample_bits(probs, rng, bits);
  log_probability_gradient(sampling, CrbpParams{}, tau, net.motor_out, probs, bits, grad);
  Traces z = make_traces(net.params);
  add_motor_gradient(net, s, c, grad, z);
  expect_trace_is_gradient(start, z, [&](const Srn& n) { return log_pi(n, sampling, tau, s, c, bits); });
}

void check_log_pi_at_units(AcSampling sampling, double tau) {
  constexpr double kStep = 1e-4;
  constexpr double kTol = 5e-3;  // relative: float p near 0 or 1 (alpha 50) keeps about 3 digits of 1 - p
  core::Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> net(8);
    std::vector<float> o(8), probs(8), bits(8), grad(8);
    for (int k = 0; k < 8; ++k) {
      net[k] = rng.uniform(-3.0, 3.0);
      o[k] = static_cast<float>(logistic(net[k]));
      bits[k] = rng.uniform() < 0.5 ? 1.0f : 0.0f;
    }
    bit_probabilities(sampling, CrbpParams{}, tau, o, probs);
    log_probability_gradient(sampling, CrbpParams{}, tau, o, probs, bits, grad);
    for (int k = 0; k < 8; ++k) {
      // ln pi as a function of unit k's net input alone, in double.
      const auto f = [&](double x) {
        const double p = sampling == AcSampling::kUnit
                             ? logistic(x)
                             : logistic(crbp_alpha(CrbpParams{}, tau) * (logistic(x) - 0.5));
        return bits[k] > 0.5f ? std::log(p) : std::log(1.0 - p);
      };
      const double numeric = (f(net[k] + kStep) - f(net[k] - kStep)) / (2 * kStep);
      EXPECT_NEAR(grad[k], numeric, kTol * (1.0 + std::abs(numeric))) << "unit " << k;
    }
  }
}

}  // namespace

TEST(ActorGradient, LogPiAtTheUnitsMatchesFiniteDifferencesUnitSampling) {
  check_log_pi_at_units(AcSampling::kUnit, 0.0);
}

TEST(ActorGradient, LogPiAtTheUnitsMatchesFiniteDifferencesTauSampling) {
  check_log_pi_at_units(AcSampling::kTau, 0.0);   // alpha_max: the steepest sigmoid
  check_log_pi_at_units(AcSampling::kTau, 60.0);  // a milder one
}

TEST(ActorGradient, LogPiThroughTheMotorPassMatchesFiniteDifferencesUnitSampling) {
  check_log_pi_through_motor_pass(AcSampling::kUnit, 0.0);
}

TEST(ActorGradient, LogPiThroughTheMotorPassMatchesFiniteDifferencesTauSampling) {
  check_log_pi_through_motor_pass(AcSampling::kTau, 90.0);  // alpha 5: no bit is certain
}

TEST(ActorGradient, EntropyThroughTheMotorPassMatchesFiniteDifferences) {
  for (AcSampling sampling : {AcSampling::kUnit, AcSampling::kTau}) {
    core::Rng rng(11);
    const Srn start = make_srn(small_params(), rng);
    const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
    Srn net = start;
    motor_forward(net, s, c);
    std::vector<float> probs(8), grad(8);
    bit_probabilities(sampling, CrbpParams{}, 90.0, net.motor_out, probs);
    entropy_gradient(sampling, CrbpParams{}, 90.0, net.motor_out, probs, grad);
    Traces z = make_traces(net.params);
    add_motor_gradient(net, s, c, grad, z);
    expect_trace_is_gradient(start, z, [&](const Srn& n) { return entropy_of(n, sampling, 90.0, s, c); });
  }
}

TEST(ActorGradient, AscendingStepsTheWeightsByTheGradient) {
  core::Rng rng(5);
  const Srn start = make_srn(small_params(), rng);
  const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
  Srn traced = start, stepped = start;
  motor_forward(traced, s, c);
  motor_forward(stepped, s, c);
  std::vector<float> grad = {0.5f, -0.25f, 0.125f, 1.0f, -1.0f, 0.0f, 0.75f, -0.5f};
  Traces z = make_traces(start.params);
  add_motor_gradient(traced, s, c, grad, z);
  constexpr float kEta = 0.5f;
  ascend_motor_gradient(stepped, s, c, grad, kEta);
  EXPECT_NE(stepped.weight_version, start.weight_version);
  for (const Tensor& t : kActorTensors) {
    for (std::size_t i = 0; i < (start.w.*t.weights).size(); ++i) {
      EXPECT_FLOAT_EQ((stepped.w.*t.weights)[i], (start.w.*t.weights)[i] + kEta * (z.*t.trace)[i])
          << t.name << "[" << i << "]";
    }
  }
}

TEST(ActorPolicy, TauOneHundredIsAFairCoinWithoutGradient) {
  std::vector<float> o = {0.1f, 0.9f, 0.5f, 0.99f, 0.01f, 0.3f, 0.7f, 0.6f}, probs(8), grad(8);
  const std::vector<float> bits = {1, 0, 1, 0, 1, 0, 1, 0};
  bit_probabilities(AcSampling::kTau, CrbpParams{}, 100.0, o, probs);
  log_probability_gradient(AcSampling::kTau, CrbpParams{}, 100.0, o, probs, bits, grad);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(probs[k], 0.5f);
    EXPECT_EQ(grad[k], 0.0f);
  }
}

TEST(ActorPolicy, UnitSamplingDrawsEachBitWithItsActivation) {
  constexpr int kDraws = 20000;
  constexpr double kTol = 0.015;  // about 3 standard errors of a proportion at 20000 draws
  const std::vector<float> o = {0.05f, 0.2f, 0.35f, 0.5f, 0.65f, 0.8f, 0.95f, 0.5f};
  std::vector<float> probs(8), bits(8);
  bit_probabilities(AcSampling::kUnit, CrbpParams{}, 0.0, o, probs);
  core::Rng rng(9);
  std::vector<int> ones(8, 0);
  for (int d = 0; d < kDraws; ++d) {
    sample_bits(probs, rng, bits);
    for (int k = 0; k < 8; ++k) ones[k] += bits[k] > 0.5f;
  }
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(ones[k] / static_cast<double>(kDraws), o[k], kTol) << k;
}

// TD(lambda) on a chain of three transitions with the hidden features set by hand (gamma 0.5, lambda 0.5,
// critic rate 0.5: every number below is a dyadic fraction, exact in float).
//   t=1: V(h1) = 0; z = (1, 0 | 1)
//   t=2: R = 1, V(h2) = 0: delta = 1; w = (0.5, 0), b = 0.5; z *= 0.25 -> (0.25, 0 | 0.25);
//        V(h2) = 0.5; z += (0, 1 | 1) -> (0.25, 1 | 1.25)
//   t=3: R = 0, V(h3) = 1: delta = 0 + 0.5 * 1 - 0.5 = 0; z *= 0.25 -> (0.0625, 0.25 | 0.3125);
//        z += (1, 1 | 1) -> (1.0625, 1.25 | 1.3125)
//   t=4: R = 2, V(h1) = 1: delta = 2 + 0.5 * 1 - 1 = 1.5; w += 0.75 z -> (1.296875, 0.9375),
//        b = 0.5 + 0.984375 = 1.484375
TEST(Critic, TdLambdaOnAHandComputedThreeStepChain) {
  SrnParams p = small_params();
  p.hidden = 2;
  p.context = 2;
  core::Rng rng(1);
  Srn net = make_srn(p, rng);
  Traces z = make_traces(p);
  constexpr float kGamma = 0.5f, kLambda = 0.5f, kEta = 0.5f;
  const std::vector<std::vector<float>> h = {{1, 0}, {0, 1}, {1, 1}, {1, 0}};
  const float rewards[] = {0, 1, 0, 2};
  const float deltas[] = {0, 1, 0, 1.5f};
  float value_prev = 0.0f;
  for (int t = 0; t < 4; ++t) {
    net.motor_hidden = h[t];
    if (t > 0) {
      const float delta = rewards[t] + kGamma * value_of(net) - value_prev;
      EXPECT_EQ(delta, deltas[t]) << "t=" << t + 1;
      apply_traces(net, z, 0.0f, kEta * delta, kGamma * kLambda);
    }
    value_prev = value_of(net);
    add_value_gradient(net, z);
    if (t == 2) {
      EXPECT_EQ(z.w_h_v, (std::vector<float>{1.0625f, 1.25f}));
      EXPECT_EQ(z.b_v[0], 1.3125f);
    }
  }
  EXPECT_EQ(net.w.w_h_v, (std::vector<float>{1.296875f, 0.9375f}));
  EXPECT_EQ(net.w.b_v[0], 1.484375f);
}

TEST(Critic, ApplyingTracesLeavesTheActorAloneAtAZeroActorStep) {
  core::Rng rng(2);
  Srn net = make_srn(small_params(), rng);
  const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
  motor_forward(net, s, c);
  Traces z = make_traces(net.params);
  const std::vector<float> grad(8, 0.5f);
  add_motor_gradient(net, s, c, grad, z);
  add_value_gradient(net, z);
  const Srn before = net;
  const Traces z_before = z;
  apply_traces(net, z, 0.0f, 0.25f, 0.5f);
  EXPECT_EQ(net.w.w_s_h, before.w.w_s_h);
  EXPECT_EQ(net.w.w_c_h, before.w.w_c_h);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(net.w.w_h_v[j], 0.25f * z_before.w_h_v[j]);
  for (std::size_t i = 0; i < z.w_s_h.size(); ++i)
    EXPECT_EQ(z.w_s_h[i], 0.5f * z_before.w_s_h[i]);  // all decay
}

// A live S row, stepped and decayed each step, then cut once decay^age < kTraceCutoff: the weights it moved
// are those of the dense rule until then.
TEST(Traces, AnSRowFallsWithTheOthersUntilItIsCut) {
  core::Rng rng(8);
  Srn net = make_srn(small_params(), rng);
  std::vector<float> s(12, 0.0f), c = inputs(4, rng, false);
  s[3] = 0.5f;
  motor_forward(net, s, c);
  Traces z = make_traces(net.params);
  add_motor_gradient(net, s, c, std::vector<float>(8, 0.5f), z);
  ASSERT_EQ(z.live_rows, std::vector<int>{3});
  const std::vector<float> row0(z.w_s_h.begin() + 15, z.w_s_h.begin() + 20);
  constexpr float kDecay = 0.5f;  // 0.5^27 < 1e-8 <= 0.5^26
  std::vector<float> w = net.w.w_s_h, dense = row0;
  for (int step = 1; step <= 26; ++step) {
    apply_traces(net, z, 0.125f, 0.0f, kDecay);
    for (int j = 0; j < 5; ++j) {
      w[15 + j] += 0.125f * dense[j];
      dense[j] *= kDecay;
    }
    EXPECT_EQ(net.w.w_s_h, w) << step;
    EXPECT_EQ(z.live_rows.size(), 1u) << step;
  }
  apply_traces(net, z, 0.125f, 0.0f, kDecay);
  EXPECT_TRUE(z.live_rows.empty());
  EXPECT_EQ(z.row_age[3], -1);
  for (float v : z.w_s_h) EXPECT_EQ(v, 0.0f);
}

TEST(Traces, ClearingEmptiesEveryTrace) {
  core::Rng rng(3);
  Srn net = make_srn(small_params(), rng);
  const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
  motor_forward(net, s, c);
  Traces z = make_traces(net.params);
  add_motor_gradient(net, s, c, std::vector<float>(8, 0.5f), z);
  add_value_gradient(net, z);
  clear_traces(z);
  const Traces zero = make_traces(net.params);
  EXPECT_EQ(z.w_s_h, zero.w_s_h);
  EXPECT_EQ(z.w_c_h, zero.w_c_h);
  EXPECT_EQ(z.w_h_v, zero.w_h_v);
  EXPECT_EQ(z.row_age, zero.row_age);
  EXPECT_TRUE(z.live_rows.empty());
}

TEST(RewardScale, DividesByTheRunningStandardDeviation) {
  RewardScale scale;
  EXPECT_EQ(scaled_reward(scale, 0.01, 1.0), 0.0);  // one value: no spread yet
  // Second value: rate max(0.01, 1/2) = 0.5; mean 2, variance 0.5 * (0 + 0.5 * 4) = 1.
  EXPECT_DOUBLE_EQ(scaled_reward(scale, 0.01, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(scale.mean, 2.0);
  EXPECT_DOUBLE_EQ(scale.variance, 1.0);
}

TEST(RewardScale, ANearlyConstantInterestGivesNoHugeReward) {
  RewardScale scale;
  for (int k = 0; k < 100; ++k) EXPECT_EQ(scaled_reward(scale, 0.01, 0.7 + (k % 2) * 1e-12), 0.0) << k;
}

TEST(RewardScale, AConstantInterestGivesNoReward) {
  RewardScale scale;
  for (int k = 0; k < 100; ++k) EXPECT_EQ(scaled_reward(scale, 0.01, 0.7), 0.0);
}

TEST(ActorCriticState, SaveAndRestoreGiveTheSameBits) {
  const SrnParams p = small_params();
  Traces z = make_traces(p);
  core::Rng rng(4);
  for (int row : {2, 7}) {
    for (int j = 0; j < 5; ++j) z.w_s_h[row * 5 + j] = static_cast<float>(rng.uniform());
  }
  for (float& v : z.b_v) v = static_cast<float>(rng.uniform());
  z.row_age[2] = 5;
  z.row_age[7] = 0;
  RewardScale scale;
  scaled_reward(scale, 0.01, 2.0);
  scaled_reward(scale, 0.01, 5.0);
  core::ByteWriter out;
  save_actor_critic(z, scale, out);
  Traces back = make_traces(p);
  RewardScale scale_back;
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_actor_critic(back, scale_back, in), "");
  EXPECT_EQ(back.w_s_h, z.w_s_h);
  EXPECT_EQ(back.b_v, z.b_v);
  EXPECT_EQ(back.row_age, z.row_age);
  EXPECT_EQ(back.live_rows, (std::vector<int>{2, 7}));
  EXPECT_EQ(scale_back.count, scale.count);
  EXPECT_EQ(scale_back.mean, scale.mean);
  EXPECT_EQ(scale_back.variance, scale.variance);
}

// A row that is not live is zero (a leg start clears only the live ones); non-finite traces are refused too.
TEST(ActorCriticState, InconsistentOrNonFiniteTracesAreRefused) {
  const SrnParams p = small_params();
  for (int broken = 0; broken < 2; ++broken) {
    Traces z = make_traces(p);
    if (broken == 0) z.w_s_h[3 * 5 + 1] = 0.5f;  // row 3 not live
    if (broken == 1) z.w_c_h[2] = std::numeric_limits<float>::infinity();
    core::ByteWriter out;
    save_actor_critic(z, RewardScale{}, out);
    Traces back = make_traces(p);
    RewardScale scale;
    core::ByteReader in(out.bytes());
    EXPECT_NE(restore_actor_critic(back, scale, in), "") << broken;
  }
}

TEST(ActorCriticState, TruncatedBytesAreRefused) {
  const SrnParams p = small_params();
  Traces z = make_traces(p);
  core::ByteWriter out;
  save_actor_critic(z, RewardScale{}, out);
  const std::string cut = out.bytes().substr(0, out.bytes().size() - 3);
  core::ByteReader in(cut);
  RewardScale scale;
  EXPECT_NE(restore_actor_critic(z, scale, in), "");
}

TEST(ActorCritic, PassesAndUpdatesDoNotAllocate) {
  core::Rng rng(6);
  Srn net = make_srn(small_params(), rng);
  const std::vector<float> s = inputs(12, rng, true), c = inputs(4, rng, false);
  Traces z = make_traces(net.params);
  std::vector<float> probs(8), bits(8), grad(8);
  RewardScale scale;
  const long before = testing_support::allocations();
  for (int k = 0; k < 10; ++k) {
    motor_forward(net, s, c);
    bit_probabilities(AcSampling::kUnit, CrbpParams{}, 0.0, net.motor_out, probs);
    sample_bits(probs, rng, bits);
    log_probability_gradient(AcSampling::kUnit, CrbpParams{}, 0.0, net.motor_out, probs, bits, grad);
    add_motor_gradient(net, s, c, grad, z);
    add_value_gradient(net, z);
    apply_traces(net, z, 0.01f, 0.01f, 0.45f);
    scaled_reward(scale, 0.01, value_of(net));
  }
  EXPECT_EQ(testing_support::allocations(), before);
}
