// The intrinsic curiosity module's networks (learn/icm_net.hpp): both losses' gradients against central
// finite differences on every network's weights, the input gradient they rest on, save and restore, no
// allocation per step, and an inverse model that learns which level moved the image.

#include "autotelic/learn/icm_net.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace {

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using namespace autotelic::learn;

using Tensor = std::vector<float> MlpTensors::*;

struct NamedTensor {
  const char* name;
  Tensor tensor;
};

constexpr NamedTensor kTensors[] = {{"w1", &MlpTensors::w1}, {"b1", &MlpTensors::b1},
                                    {"w2", &MlpTensors::w2}, {"b2", &MlpTensors::b2},
                                    {"w3", &MlpTensors::w3}, {"b3", &MlpTensors::b3}};

using Network = Mlp IcmNet::*;

std::string saved(const IcmNet& net) {
  ByteWriter out;
  save_icm(net, out);
  return out.bytes();
}

// Pixels uniform in [0, 1], about a third of them 0 (the camera image is mostly background, and the passes
// skip zero inputs).
std::vector<float> random_image(int n, Rng& rng) {
  std::vector<float> s(n);
  for (float& v : s) v = rng.uniform() < 0.33 ? 0.0f : static_cast<float>(rng.uniform());
  return s;
}

// Networks small enough to check every weight by finite differences, biases moved off 0 so that their
// gradients are checked away from the initial point as well.
IcmNet small_net(Rng& rng, double beta = 0.2) {
  IcmParams p;
  p.inputs = 12;
  p.features = 4;
  p.hidden = 5;
  p.actions = 3;
  p.rate = 1.0f;  // the weight change of one step is then the gradient itself
  p.beta = beta;
  IcmNet net = make_icm(p, rng);
  for (Network m : {&IcmNet::encoder, &IcmNet::inverse, &IcmNet::forward}) {
    for (Tensor b : {&MlpTensors::b1, &MlpTensors::b2, &MlpTensors::b3}) {
      for (float& v : (net.*m).w.*b) v = static_cast<float>(rng.uniform(-0.3, 0.3));
    }
  }
  return net;
}

// Compares every weight's change in one icm_observe of network `m` with -rate times the central finite
// difference of `weight` * (the loss `which` picks), each loss measured by icm_observe without training.
void expect_follows_gradient(const IcmNet& start, Network m, double weight, double (*which)(const IcmLosses&),
                             const std::vector<float>& s_prev, int level, const std::vector<float>& s) {
  constexpr float kStep = 1e-2f;    // half step in weight units: the losses are float sums near 1
  constexpr double kAbsTol = 2e-4;  // float rounding of the losses over 2 kStep, in gradient units
  constexpr double kRelTol = 2e-3;  // the central difference's truncation error
  IcmNet after = start;
  icm_observe(after, s_prev, level, s);
  const double rate = start.params.rate;
  int checked = 0, moved = 0;
  for (const NamedTensor& t : kTensors) {
    const std::vector<float>& before = (start.*m).w.*t.tensor;
    for (std::size_t i = 0; i < before.size(); ++i) {
      IcmNet probe = start;
      float& w = ((probe.*m).w.*t.tensor)[i];
      const float plus = before[i] + kStep, minus = before[i] - kStep;
      w = plus;
      const double loss_plus = weight * which(icm_observe(probe, s_prev, level, s, false));
      w = minus;
      const double loss_minus = weight * which(icm_observe(probe, s_prev, level, s, false));
      const double numeric = (loss_plus - loss_minus) / (static_cast<double>(plus) - minus);
      const double analytic = -(static_cast<double>(((after.*m).w.*t.tensor)[i]) - before[i]) / rate;
      EXPECT_NEAR(analytic, numeric, kAbsTol + kRelTol * std::abs(numeric)) << t.name << "[" << i << "]";
      ++checked;
      moved += std::abs(analytic) > 1e-3;
    }
  }
  EXPECT_GT(moved, checked / 2);  // the check is not passed by weights that never move
}

double inverse_loss(const IcmLosses& l) { return l.inverse; }
double forward_loss(const IcmLosses& l) { return l.forward; }

struct Transition {
  std::vector<float> s_prev, s;
  int level;
};

Transition random_transition(int inputs, int actions, Rng& rng) {
  Transition t{random_image(inputs, rng), random_image(inputs, rng), 0};
  t.level = static_cast<int>(rng.uniform() * actions);
  return t;
}

// A bright bar 3 columns wide on the 40 x 10 grid, its left column at `col`.
std::vector<float> bar(int col) {
  std::vector<float> g(400, 0.0f);
  for (int row = 0; row < 10; ++row) {
    for (int c = col; c < col + 3; ++c) g[row * 40 + c] = 1.0f;
  }
  return g;
}

// A transition where the level alone says how the bar moved: level - 4 columns (left below 4, right above).
Transition bar_transition(Rng& rng) {
  const int level = static_cast<int>(rng.uniform() * 9);
  const int col = 4 + static_cast<int>(rng.uniform() * 30);  // 4..33: the moved bar stays in view
  return {bar(col), bar(col + level - 4), level};
}

}  // namespace

TEST(MakeIcm, SameStreamSameNetworksAndTheSizesFollowTheParams) {
  Rng a(1), b(1);
  const IcmNet x = make_icm(IcmParams{}, a), y = make_icm(IcmParams{}, b);
  EXPECT_EQ(saved(x), saved(y));
  EXPECT_EQ(x.encoder.in, 400);
  EXPECT_EQ(x.encoder.out, 32);
  EXPECT_EQ(x.inverse.in, 64);
  EXPECT_EQ(x.inverse.out, 9);
  EXPECT_EQ(x.forward.in, 32 + 9);
  EXPECT_EQ(x.forward.out, 32);
  Rng c(2);
  EXPECT_NE(saved(make_icm(IcmParams{}, c)), saved(x));
}

TEST(MlpInputGradient, MatchesFiniteDifferencesOfTheInputs) {
  Rng init(3);
  Mlp net = make_mlp(7, 6, 3, 1.0, init);
  for (float& v : net.w.b1) v = static_cast<float>(init.uniform(-0.5, 0.5));
  std::vector<float> x = {0.5f, -0.25f, 1.0f, 0.1f, -0.8f, 0.3f, 0.6f};
  const std::vector<float> c = {0.9f, -1.1f, 0.4f};  // L = sum_j c_j y_j: dL/dy = c
  auto loss = [&](const std::vector<float>& at) {
    mlp_forward(net, at);
    double l = 0.0;
    for (std::size_t j = 0; j < c.size(); ++j) l += c[j] * static_cast<double>(net.y[j]);
    return l;
  };
  MlpTensors grad = zero_tensors_like(net);
  mlp_forward(net, x);
  mlp_backward(net, x, c, grad);
  std::vector<float> dx(7);
  mlp_input_gradient(net, dx);
  constexpr float kStep = 1e-2f;
  constexpr double kAbsTol = 1e-4, kRelTol = 2e-3;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<float> up = x, down = x;
    up[i] += kStep;
    down[i] -= kStep;
    const double numeric = (loss(up) - loss(down)) / (static_cast<double>(up[i]) - down[i]);
    EXPECT_NEAR(dx[i], numeric, kAbsTol + kRelTol * std::abs(numeric)) << i;
    EXPECT_GT(std::abs(dx[i]), 1e-3) << i;
  }
}

TEST(IcmObserve, TheInverseModelFollowsTheGradientOfItsWeightedLoss) {
  Rng rng(4);
  const IcmNet net = small_net(rng);
  const Transition t = random_transition(12, 3, rng);
  expect_follows_gradient(net, &IcmNet::inverse, 0.8, inverse_loss, t.s_prev, t.level, t.s);
}

TEST(IcmObserve, TheEncoderFollowsTheGradientOfTheWeightedInverseLossThroughBothEnds) {
  Rng rng(5);
  const IcmNet net = small_net(rng);
  const Transition t = random_transition(12, 3, rng);
  expect_follows_gradient(net, &IcmNet::encoder, 0.8, inverse_loss, t.s_prev, t.level, t.s);
}

TEST(IcmObserve, TheForwardModelFollowsTheGradientOfItsWeightedLoss) {
  Rng rng(6);
  const IcmNet net = small_net(rng);
  const Transition t = random_transition(12, 3, rng);
  expect_follows_gradient(net, &IcmNet::forward, 0.2, forward_loss, t.s_prev, t.level, t.s);
}

TEST(IcmObserve, TheForwardLossTrainsNeitherTheEncoderNorTheInverseModel) {
  Rng rng(7);
  const IcmNet start = small_net(rng, 1.0);  // beta 1: the inverse loss weighs nothing
  IcmNet net = start;
  const Transition t = random_transition(12, 3, rng);
  icm_observe(net, t.s_prev, t.level, t.s);
  EXPECT_EQ(net.encoder.w.w1, start.encoder.w.w1);
  EXPECT_EQ(net.encoder.w.b3, start.encoder.w.b3);
  EXPECT_EQ(net.inverse.w.w1, start.inverse.w.w1);
  EXPECT_NE(net.forward.w.w3, start.forward.w.w3);
}

TEST(IcmObserve, MeasuresBeforeItLearnsAndWithoutTrainingChangesNothing) {
  Rng rng(8);
  IcmNet net = small_net(rng);
  const Transition t = random_transition(12, 3, rng);
  const std::string before = saved(net);
  const IcmLosses a = icm_observe(net, t.s_prev, t.level, t.s, false);
  EXPECT_EQ(saved(net), before);
  const IcmLosses b = icm_observe(net, t.s_prev, t.level, t.s);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.inverse, b.inverse);
  EXPECT_NE(saved(net), before);
  std::vector<float> phi(4);
  icm_encode(net, t.s, phi);
  const IcmLosses c = icm_observe(net, t.s_prev, t.level, t.s, false);
  EXPECT_EQ(net.phi, phi);  // phi(S_t) of the encoder as it is
  EXPECT_LT(c.inverse, a.inverse);
  EXPECT_LT(c.forward, a.forward);
}

TEST(IcmObserve, TheLossesAreTheCrossEntropyAndTheMeanSquaredMiss) {
  Rng rng(9);
  IcmNet net = small_net(rng);
  const Transition t = random_transition(12, 3, rng);
  const IcmLosses l = icm_observe(net, t.s_prev, t.level, t.s, false);
  double z = 0.0;
  for (float y : net.inverse.y) z += std::exp(static_cast<double>(y));
  EXPECT_NEAR(l.inverse, -std::log(std::exp(static_cast<double>(net.inverse.y[t.level])) / z), 1e-12);
  int best = 0;
  for (int k = 1; k < 3; ++k) best = net.inverse.y[k] > net.inverse.y[best] ? k : best;
  EXPECT_EQ(l.predicted, best);
  double sq = 0.0;
  for (int i = 0; i < 4; ++i) sq += std::pow(static_cast<double>(net.forward.y[i]) - net.phi[i], 2);
  EXPECT_NEAR(l.forward, sq / 4, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(net.forward_in[4 + k], k == t.level ? 1.0f : 0.0f);
}

TEST(IcmObserve, TheInverseModelLearnsWhichLevelMovedTheBar) {
  Rng init(10), rng(11);
  IcmNet net = make_icm(IcmParams{}, init);  // the default rate 0.01 (0.05 and above do not settle)
  auto accuracy = [&](int n) {
    int right = 0;
    for (int k = 0; k < n; ++k) {
      const Transition t = bar_transition(rng);
      right += icm_observe(net, t.s_prev, t.level, t.s, false).predicted == t.level;
    }
    return static_cast<double>(right) / n;
  };
  const double before = accuracy(900);
  for (int k = 0; k < 10000; ++k) {
    const Transition t = bar_transition(rng);
    icm_observe(net, t.s_prev, t.level, t.s);
  }
  const double after = accuracy(900);
  EXPECT_LT(before, 0.25);  // chance is 1/9
  EXPECT_GT(after, 0.8);
}

TEST(SaveIcm, RestoreIntoFreshNetworksGivesTheSameBytesAndTheSameLosses) {
  Rng init(12), other(13), rng(14);
  IcmNet net = make_icm(IcmParams{}, init);
  for (int k = 0; k < 20; ++k) {
    const Transition t = random_transition(400, 9, rng);
    icm_observe(net, t.s_prev, t.level, t.s);
  }
  const std::string bytes = saved(net);
  IcmNet copy = make_icm(IcmParams{}, other);
  ByteReader in(bytes);
  ASSERT_EQ(restore_icm(copy, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(copy), bytes);
  for (int k = 0; k < 20; ++k) {
    const Transition t = random_transition(400, 9, rng);
    const IcmLosses a = icm_observe(net, t.s_prev, t.level, t.s),
                    b = icm_observe(copy, t.s_prev, t.level, t.s);
    ASSERT_EQ(a.forward, b.forward) << k;
    ASSERT_EQ(a.inverse, b.inverse) << k;
  }
  EXPECT_EQ(saved(copy), saved(net));
}

TEST(SaveIcm, TruncatedBytesGiveAnErrorAndLeaveTheNetworksAlone) {
  Rng init(15), other(16);
  const std::string bytes = saved(make_icm(IcmParams{}, init));
  IcmNet fresh = make_icm(IcmParams{}, other);
  const std::string fresh_bytes = saved(fresh);
  const std::size_t encoder_end = 16 + 12 + 4 * (400 * 32 + 32 + 32 * 32 + 32 + 32 * 32 + 32);
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{16}, std::size_t{20}, encoder_end,
                          encoder_end + 100, bytes.size() - 4, bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(restore_icm(fresh, in), "") << cut;
    EXPECT_EQ(saved(fresh), fresh_bytes) << cut;
  }
}

TEST(SaveIcm, NetworksOfOtherSizesGiveAnError) {
  Rng a(17), b(18);
  for (int which = 0; which < 3; ++which) {
    IcmParams p;
    if (which == 0) p.features = 16;
    if (which == 1) p.hidden = 31;
    if (which == 2) p.actions = 8;
    const std::string bytes = saved(make_icm(p, a));
    IcmNet net = make_icm(IcmParams{}, b);
    const std::string before = saved(net);
    ByteReader in(bytes);
    EXPECT_NE(restore_icm(net, in), "") << which;
    EXPECT_EQ(saved(net), before) << which;
  }
}

TEST(SaveIcm, NonFiniteWeightsGiveAnError) {
  Rng a(19), b(20);
  IcmNet net = make_icm(IcmParams{}, a);
  net.forward.w.b2[3] = std::nanf("");
  const std::string bytes = saved(net);
  IcmNet fresh = make_icm(IcmParams{}, b);
  ByteReader in(bytes);
  EXPECT_NE(restore_icm(fresh, in), "");
}

TEST(IcmObserve, DoesNotAllocate) {
  Rng init(21), rng(22);
  IcmNet net = make_icm(IcmParams{}, init);
  const Transition t = random_transition(400, 9, rng);
  std::vector<float> phi(32);
  const long before = autotelic::testing_support::allocations();
  icm_observe(net, t.s_prev, t.level, t.s);
  icm_observe(net, t.s_prev, t.level, t.s, false);
  icm_encode(net, t.s, phi);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

// A seeded run pinned by a hash of its saved networks: any change of arithmetic, draw order or update
// changes it.
TEST(IcmNet, GoldenHashOfASeededRun) {
  Rng init(2017), rng(2018);
  IcmNet net = make_icm(IcmParams{}, init);
  for (int k = 0; k < 100; ++k) {
    const Transition t = random_transition(400, 9, rng);
    icm_observe(net, t.s_prev, t.level, t.s);
  }
  EXPECT_EQ(autotelic::core::fnv1a64(saved(net)), 11376908118032130251ULL);
}
