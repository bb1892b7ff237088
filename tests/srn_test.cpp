#include "autotelic/learn/srn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"

namespace {

using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;

using Tensor = std::vector<float> SrnTensors::*;

struct NamedTensor {
  const char* name;
  Tensor tensor;
};

constexpr NamedTensor kAllTensors[] = {
    {"w_min_h", &SrnTensors::w_min_h}, {"w_s_h", &SrnTensors::w_s_h},       {"w_c_h", &SrnTensors::w_c_h},
    {"b_h", &SrnTensors::b_h},         {"w_h_mout", &SrnTensors::w_h_mout}, {"b_mout", &SrnTensors::b_mout},
    {"w_h_p", &SrnTensors::w_h_p},     {"b_p", &SrnTensors::b_p},
};
constexpr NamedTensor kMotorTensors[] = {
    {"w_s_h", &SrnTensors::w_s_h},       {"w_c_h", &SrnTensors::w_c_h},   {"b_h", &SrnTensors::b_h},
    {"w_h_mout", &SrnTensors::w_h_mout}, {"b_mout", &SrnTensors::b_mout},
};
constexpr NamedTensor kPredictionTensors[] = {
    {"w_min_h", &SrnTensors::w_min_h}, {"w_s_h", &SrnTensors::w_s_h}, {"w_c_h", &SrnTensors::w_c_h},
    {"b_h", &SrnTensors::b_h},         {"w_h_p", &SrnTensors::w_h_p}, {"b_p", &SrnTensors::b_p},
};

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool same_bits(const SrnTensors& a, const SrnTensors& b) {
  for (const NamedTensor& t : kAllTensors) {
    if (!same_bits(a.*t.tensor, b.*t.tensor)) return false;
  }
  return true;
}

// A network small enough for finite differences, with weights large enough that every term matters.
SrnParams small_params() {
  SrnParams p;
  p.state = 12;
  p.context = 4;
  p.hidden = 5;
  p.motor_out = 3;
  p.prediction = 19;  // one full block of 16 lanes and a tail
  p.init_range = 0.5f;
  p.flat_spot = 0.0f;
  p.momentum = 0.0f;
  return p;
}

std::vector<float> uniform_values(int n, Rng& rng, double lo, double hi) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(rng.uniform(lo, hi));
  return v;
}

// A sparse input like the camera's: about a third of the values exactly 0.
std::vector<float> sparse_values(int n, Rng& rng) {
  std::vector<float> v(n, 0.0f);
  for (float& x : v) {
    if (rng.uniform() < 0.35) x = static_cast<float>(rng.uniform(0.1, 1.0));
  }
  return v;
}

// A 40 x 10 camera image: background 0 and a 4 x 5 decoy at column `left`, 20 nonzero pixels.
std::vector<float> decoy_image(int left) {
  std::vector<float> s(400, 0.0f);
  for (int row = 3; row < 8; ++row) {
    for (int col = left; col < left + 4; ++col)
      s[row * 40 + col] = (col == left || col == left + 3) ? 0.5f : 1.0f;
  }
  return s;
}

// Compares the weight change of one backprop pass with -eta times the finite-difference gradient of
// half_squared_error (flat_spot 0, momentum 0: then backprop is exactly gradient descent).
template <class Loss, class Pass>
void expect_follows_gradient(const Srn& start, std::span<const NamedTensor> tensors, Loss loss, Pass pass,
                             float eta) {
  constexpr float kStep = 4e-3f;    // finite-difference half step in weight units
  constexpr double kAbsTol = 2e-5;  // float rounding of the loss and of the weight change
  constexpr double kRelTol = 2e-3;  // truncation error of the central difference
  Srn after = start;
  pass(after);
  int checked = 0, nonzero = 0;
  for (const NamedTensor& t : tensors) {
    const std::vector<float>& before = start.w.*t.tensor;
    for (std::size_t i = 0; i < before.size(); ++i) {
      Srn probe = start;
      float& w = (probe.w.*t.tensor)[i];
      const float plus = before[i] + kStep, minus = before[i] - kStep;
      w = plus;
      const double loss_plus = loss(probe);
      w = minus;
      const double loss_minus = loss(probe);
      const double gradient = (loss_plus - loss_minus) / (static_cast<double>(plus) - minus);
      const double change = static_cast<double>((after.w.*t.tensor)[i]) - before[i];
      EXPECT_NEAR(change, -eta * gradient, kAbsTol + kRelTol * std::abs(eta * gradient))
          << t.name << "[" << i << "]";
      ++checked;
      nonzero += change != 0.0;
    }
  }
  EXPECT_GT(nonzero, checked / 2);  // the check is not passed by weights that never move
}

TEST(MakeSrn, SameSeedGivesSameWeights) {
  Rng a(7, Stream::kNetworkInit), b(7, Stream::kNetworkInit);
  EXPECT_TRUE(same_bits(make_srn(SrnParams{}, a).w, make_srn(SrnParams{}, b).w));
}

TEST(MakeSrn, DifferentSeedsGiveDifferentWeights) {
  Rng a(7, Stream::kNetworkInit), b(8, Stream::kNetworkInit);
  const Srn na = make_srn(SrnParams{}, a), nb = make_srn(SrnParams{}, b);
  for (const NamedTensor& t : kAllTensors) EXPECT_FALSE(same_bits(na.w.*t.tensor, nb.w.*t.tensor)) << t.name;
}

TEST(MakeSrn, WeightsFillTheInitRange) {
  Rng rng(3, Stream::kNetworkInit);
  const Srn net = make_srn(SrnParams{}, rng);
  const float r = net.params.init_range;
  for (const NamedTensor& t : kAllTensors) {
    const std::vector<float>& v = net.w.*t.tensor;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    EXPECT_GE(*lo, -r) << t.name;
    EXPECT_LE(*hi, r) << t.name;
    if (v.size() >= 100) {  // large tensors reach both ends of the range
      EXPECT_LT(*lo, -0.9f * r) << t.name;
      EXPECT_GT(*hi, 0.9f * r) << t.name;
    }
  }
}

TEST(MakeSrn, DrawsTensorsInSrnTensorsOrder) {
  const SrnParams p = small_params();
  Rng rng(11), replay(11);
  const Srn net = make_srn(p, rng);
  for (const NamedTensor& t : kAllTensors) {
    for (float w : net.w.*t.tensor) {
      ASSERT_EQ(w, static_cast<float>(replay.uniform(-double{p.init_range}, double{p.init_range}))) << t.name;
    }
  }
  EXPECT_EQ(rng, replay);  // and draws nothing else
}

TEST(MakeSrn, MomentumTermsAndActivationsStartAtZero) {
  Rng rng(3);
  const Srn net = make_srn(SrnParams{}, rng);
  for (const NamedTensor& t : kAllTensors) {
    const std::vector<float>& dw = net.dw.*t.tensor;
    EXPECT_EQ(dw.size(), (net.w.*t.tensor).size()) << t.name;
    EXPECT_TRUE(std::all_of(dw.begin(), dw.end(), [](float x) { return x == 0.0f; })) << t.name;
  }
  EXPECT_EQ(net.prediction.size(), 400u);
  EXPECT_EQ(net.motor_out.size(), 8u);
}

TEST(Sigmoid, MatchesTheLogisticFunction) {
  constexpr double kRelTol = 4e-7;  // a few float ulps
  for (double x = -15.0; x <= 15.0; x += 0.001) {
    const float net = static_cast<float>(x);
    const double exact = 1.0 / (1.0 + std::exp(-static_cast<double>(net)));
    ASSERT_NEAR(sigmoid(net), exact, kRelTol * exact) << net;
  }
}

TEST(Sigmoid, ClipsTheNetInputAtFifteen) {
  EXPECT_EQ(sigmoid(40.0f), sigmoid(15.0f));
  EXPECT_EQ(sigmoid(-40.0f), sigmoid(-15.0f));
  EXPECT_GT(sigmoid(-14.9f), sigmoid(-15.0f));  // near 1 a float cannot tell 14.9 from 15
  EXPECT_GT(sigmoid(-15.0f), 0.0f);
  EXPECT_EQ(sigmoid(0.0f), 0.5f);
}

TEST(MotorBackprop, FollowsTheFiniteDifferenceGradient) {
  Rng rng(21);
  const Srn net = make_srn(small_params(), rng);
  const std::vector<float> s = sparse_values(12, rng), c = uniform_values(4, rng, 0, 1);
  const std::vector<float> target = {1.0f, 0.0f, 1.0f};
  constexpr float kEta = 0.1f;
  expect_follows_gradient(
      net, kMotorTensors,
      [&](Srn& n) {
        motor_forward(n, s, c);
        return half_squared_error(n.motor_out, target);
      },
      [&](Srn& n) { motor_backprop(n, s, c, target, kEta); }, kEta);
}

TEST(PredictBackprop, FollowsTheFiniteDifferenceGradient) {
  Rng rng(22);
  const Srn net = make_srn(small_params(), rng);
  const std::vector<float> s = sparse_values(12, rng), c = uniform_values(4, rng, 0, 1);
  const std::vector<float> target = sparse_values(19, rng);
  constexpr float kMin = 0.625f;
  constexpr float kEta = 0.1f;
  expect_follows_gradient(
      net, kPredictionTensors,
      [&](Srn& n) {
        predict_forward(n, kMin, s, c);
        return half_squared_error(n.prediction, target);
      },
      [&](Srn& n) { predict_backprop(n, kMin, s, c, target, kEta); }, kEta);
}

// A mobile robot's network (docs/how-to/drives.md): two Min units, turn / 8 and drive / 8, and 16 Mout bits.
TEST(PredictBackprop, FollowsTheFiniteDifferenceGradientWithTwoMotorInputs) {
  SrnParams p = small_params();
  p.motor_in = 2;
  p.motor_out = 16;
  Rng rng(23);
  const Srn net = make_srn(p, rng);
  ASSERT_EQ(net.w.w_min_h.size(), 2u * 5u);
  const std::vector<float> s = sparse_values(12, rng), c = uniform_values(4, rng, 0, 1);
  const std::vector<float> target = sparse_values(19, rng);
  const std::vector<float> min = {0.375f, 0.875f};
  constexpr float kEta = 0.1f;
  expect_follows_gradient(
      net, kPredictionTensors,
      [&](Srn& n) {
        predict_forward(n, min, s, c);
        return half_squared_error(n.prediction, target);
      },
      [&](Srn& n) { predict_backprop(n, min, s, c, target, kEta); }, kEta);
}

TEST(MotorBackprop, FollowsTheFiniteDifferenceGradientWithSixteenMotorBits) {
  SrnParams p = small_params();
  p.motor_in = 2;
  p.motor_out = 16;
  Rng rng(24);
  const Srn net = make_srn(p, rng);
  const std::vector<float> s = sparse_values(12, rng), c = uniform_values(4, rng, 0, 1);
  std::vector<float> target(16);
  for (int k = 0; k < 16; ++k) target[k] = static_cast<float>(k % 3 == 0);
  constexpr float kEta = 0.1f;
  expect_follows_gradient(
      net, kMotorTensors,
      [&](Srn& n) {
        motor_forward(n, s, c);
        return half_squared_error(n.motor_out, target);
      },
      [&](Srn& n) { motor_backprop(n, s, c, target, kEta); }, kEta);
}

// hidden net = (S, C and bias) + Min_0 * w_min_h[0] + Min_1 * w_min_h[1], in that order (srn.hpp).
TEST(PredictForward, AddsTheTwoMotorInputsAfterTheContextInIncreasingOrder) {
  SrnParams p;
  p.motor_in = 2;
  p.motor_out = 16;
  Rng rng(25);
  Srn net = make_srn(p, rng);
  const std::vector<float> s = decoy_image(22), c = uniform_values(30, rng, 0, 1);
  const std::vector<float> min = {0.625f, 0.125f};
  motor_forward(net, s, c);
  const std::vector<float> state_net = net.hidden_net;  // bias, S and C
  predict_forward(net, min, s, c);
  const int nh = p.hidden;
  for (int j = 0; j < nh; ++j) {
    const float expected =
        sigmoid((state_net[j] + min[0] * net.w.w_min_h[j]) + min[1] * net.w.w_min_h[nh + j]);
    EXPECT_EQ(net.pred_hidden[j], expected) << "hidden unit " << j;
  }
  Srn other = net;  // the drive input matters
  const std::vector<float> faster = {0.625f, 1.0f};
  predict_forward(other, faster, s, c);
  EXPECT_FALSE(same_bits(net.prediction, other.prediction));
}

TEST(MotorBackprop, LeavesThePredictionWeightsUnchanged) {
  Rng rng(5);
  SrnParams p;
  p.momentum = 0.5f;  // the momentum path touches every tensor it may touch
  Srn net = make_srn(p, rng);
  const std::vector<float> s = decoy_image(17), c(30, 0.5f), target = {1, 0, 1, 1, 0, 0, 1, 0};
  predict_backprop(net, 0.5f, s, c, s, 0.1f);  // nonzero dw everywhere the prediction pass reaches
  const Srn before = net;
  motor_backprop(net, s, c, target, 0.5f);
  for (Tensor t : {&SrnTensors::w_min_h, &SrnTensors::w_h_p, &SrnTensors::b_p}) {
    EXPECT_TRUE(same_bits(net.w.*t, before.w.*t));
    EXPECT_TRUE(same_bits(net.dw.*t, before.dw.*t));
  }
  EXPECT_FALSE(same_bits(net.w.w_h_mout, before.w.w_h_mout));
}

TEST(PredictBackprop, LeavesTheMotorWeightsUnchanged) {
  Rng rng(6);
  SrnParams p;
  p.momentum = 0.5f;
  Srn net = make_srn(p, rng);
  const std::vector<float> s = decoy_image(17), c(30, 0.5f), target = {1, 0, 1, 1, 0, 0, 1, 0};
  motor_backprop(net, s, c, target, 0.5f);
  const Srn before = net;
  predict_backprop(net, 0.5f, s, c, decoy_image(18), 0.1f);
  for (Tensor t : {&SrnTensors::w_h_mout, &SrnTensors::b_mout}) {
    EXPECT_TRUE(same_bits(net.w.*t, before.w.*t));
    EXPECT_TRUE(same_bits(net.dw.*t, before.dw.*t));
  }
  EXPECT_FALSE(same_bits(net.w.w_h_p, before.w.w_h_p));
}

TEST(MotorBackprop, CachedForwardPassGivesTheSameBitsAsAFreshOne) {
  Rng rng(8);
  const Srn start = make_srn(SrnParams{}, rng);
  const std::vector<float> s = decoy_image(20), c = uniform_values(30, rng, 0, 1);
  const std::vector<float> target = {0, 0, 1, 1, 0, 1, 1, 0};
  Srn cached = start, fresh = start;
  motor_forward(cached, s, c);
  ASSERT_EQ(cached.motor_version, cached.weight_version);
  motor_backprop(cached, s, c, target, 0.5f);
  ASSERT_NE(fresh.motor_version, fresh.weight_version);
  motor_backprop(fresh, s, c, target, 0.5f);
  EXPECT_TRUE(same_bits(cached.w, fresh.w));
  EXPECT_TRUE(same_bits(cached.motor_out, fresh.motor_out));
}

TEST(PredictBackprop, CachedForwardPassGivesTheSameBitsAsAFreshOne) {
  Rng rng(9);
  const Srn start = make_srn(SrnParams{}, rng);
  const std::vector<float> s = decoy_image(20), c = uniform_values(30, rng, 0, 1), next = decoy_image(21);
  Srn cached = start, fresh = start;
  motor_forward(cached, s, c);
  predict_forward_after_motor(cached, 0.75f);
  predict_backprop(cached, 0.75f, s, c, next, 0.1f);
  predict_backprop(fresh, 0.75f, s, c, next, 0.1f);
  EXPECT_TRUE(same_bits(cached.w, fresh.w));
  EXPECT_TRUE(same_bits(cached.pred_hidden, fresh.pred_hidden));
}

// The run loop's order: step 7's motor pass is on S_t, C_t; step 6 of the next step then changes the
// shared weights, so a motor pass cached before it must not be reused.
TEST(MotorBackprop, RunsTheForwardPassAgainAfterAnyWeightUpdate) {
  Rng rng(10);
  const Srn start = make_srn(SrnParams{}, rng);
  const std::vector<float> s = decoy_image(15), c = uniform_values(30, rng, 0, 1);
  const std::vector<float> target = {1, 1, 1, 1, 0, 0, 0, 0};
  Srn stale = start, reference = start;
  motor_forward(stale, s, c);
  predict_backprop(stale, 0.5f, s, c, decoy_image(16), 0.1f);
  motor_backprop(stale, s, c, target, 0.5f);
  predict_backprop(reference, 0.5f, s, c, decoy_image(16), 0.1f);
  motor_forward(reference, s, c);
  motor_backprop(reference, s, c, target, 0.5f);
  EXPECT_TRUE(same_bits(stale.w, reference.w));
}

TEST(PredictBackprop, KeepsTheHiddenPatternOfItsForwardPass) {
  Rng rng(12);
  const Srn start = make_srn(SrnParams{}, rng);
  const std::vector<float> s = decoy_image(19), c = uniform_values(30, rng, 0, 1);
  Srn probe = start;
  predict_forward(probe, 0.25f, s, c);
  const std::vector<float> hidden = probe.pred_hidden;
  Srn net = start;
  predict_backprop(net, 0.25f, s, c, decoy_image(20), 0.1f);
  EXPECT_TRUE(same_bits(net.pred_hidden, hidden));  // C_t: the pattern of step 6, not of the new weights
  predict_forward(net, 0.25f, s, c);
  EXPECT_FALSE(same_bits(net.pred_hidden, hidden));
}

TEST(PredictForwardAfterMotor, GivesTheSameBitsAsPredictForward) {
  Rng rng(13);
  Srn a = make_srn(SrnParams{}, rng);
  Srn b = a;
  const std::vector<float> s = decoy_image(22), c = uniform_values(30, rng, 0, 1);
  motor_forward(a, s, c);
  predict_forward_after_motor(a, 0.375f);
  predict_forward(b, 0.375f, s, c);
  EXPECT_TRUE(same_bits(a.pred_hidden, b.pred_hidden));
  EXPECT_TRUE(same_bits(a.prediction, b.prediction));
  EXPECT_EQ(a.pred_version, a.weight_version);
}

TEST(PredictForwardAfterMotor, GivesTheSameBitsAsPredictForwardWithTwoMotorInputs) {
  SrnParams p;
  p.motor_in = 2;
  p.motor_out = 16;
  Rng rng(15);
  Srn a = make_srn(p, rng);
  Srn b = a;
  const std::vector<float> s = decoy_image(22), c = uniform_values(30, rng, 0, 1);
  const std::vector<float> min = {0.375f, 0.75f};
  motor_forward(a, s, c);
  ASSERT_EQ(a.motor_out.size(), 16u);
  predict_forward_after_motor(a, min);
  predict_forward(b, min, s, c);
  EXPECT_TRUE(same_bits(a.pred_hidden, b.pred_hidden));
  EXPECT_TRUE(same_bits(a.prediction, b.prediction));
}

TEST(PredictForward, LeavesTheMotorPassHiddenNetAlone) {
  Rng rng(14);
  Srn net = make_srn(SrnParams{}, rng);
  const std::vector<float> s = decoy_image(22), c = uniform_values(30, rng, 0, 1);
  motor_forward(net, s, c);
  const std::vector<float> motor_net = net.hidden_net;
  predict_forward(net, 0.5f, decoy_image(5), c);
  EXPECT_TRUE(same_bits(net.hidden_net, motor_net));
}

// A plain dense implementation of the passes with the arithmetic order documented in srn.hpp: every
// input row is used, zero or not, and every weight updated.
struct Reference {
  static void hidden_net(const Srn& n, std::span<const float> s, std::span<const float> c,
                         std::vector<float>& out) {
    const int nh = n.params.hidden;
    out = n.w.b_h;
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (int j = 0; j < nh; ++j) out[j] += s[i] * n.w.w_s_h[i * nh + j];
    }
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (int j = 0; j < nh; ++j) out[j] += c[i] * n.w.w_c_h[i * nh + j];
    }
  }
  static void outputs(const std::vector<float>& w, const std::vector<float>& b, const std::vector<float>& h,
                      std::vector<float>& out) {
    const std::size_t n_out = b.size();
    out = b;
    for (std::size_t j = 0; j < h.size(); ++j) {
      for (std::size_t k = 0; k < n_out; ++k) out[k] += w[j * n_out + k] * h[j];
    }
    for (float& a : out) a = sigmoid(a);
  }
  static float lanes16_dot(const float* w, const float* d, std::size_t n) {
    float lane[16] = {};
    for (std::size_t k = 0; k < n; ++k) lane[k % 16] += w[k] * d[k];
    for (int width = 8; width >= 1; width /= 2) {
      for (int l = 0; l < width; ++l) lane[l] = lane[l] + lane[l + width];
    }
    return lane[0];
  }
  static void update(float& w, float& dw, float delta, float scale, float momentum) {
    const float change = momentum != 0.0f ? delta * scale + momentum * dw : delta * scale;
    w += change;
    if (momentum != 0.0f) dw = change;
  }
  // One backprop pass given the pass's hidden and output activations; `min` not empty for the prediction
  // pass.
  static void backprop(Srn& n, std::vector<float> SrnTensors::*w_out, std::vector<float> SrnTensors::*b_out,
                       const std::vector<float>& hidden, const std::vector<float>& out,
                       std::span<const float> target, std::span<const float> min, std::span<const float> s,
                       std::span<const float> c, float eta) {
    const SrnParams& p = n.params;
    const float m = p.momentum;
    const std::size_t n_out = out.size();
    std::vector<float> delta(n_out), dh(p.hidden);
    for (std::size_t k = 0; k < n_out; ++k)
      delta[k] = (target[k] - out[k]) * (out[k] * (1.0f - out[k]) + p.flat_spot);
    for (std::size_t k = 0; k < n_out; ++k) update((n.w.*b_out)[k], (n.dw.*b_out)[k], delta[k], eta, m);
    for (int j = 0; j < p.hidden; ++j) {
      float* row = &(n.w.*w_out)[j * n_out];
      dh[j] = lanes16_dot(row, delta.data(), n_out) * (hidden[j] * (1.0f - hidden[j]) + p.flat_spot);
      for (std::size_t k = 0; k < n_out; ++k)
        update(row[k], (n.dw.*w_out)[j * n_out + k], delta[k], eta * hidden[j], m);
    }
    const int nh = p.hidden;
    for (int j = 0; j < nh; ++j) update(n.w.b_h[j], n.dw.b_h[j], dh[j], eta, m);
    for (std::size_t i = 0; i < min.size(); ++i) {
      for (int j = 0; j < nh; ++j)
        update(n.w.w_min_h[i * nh + j], n.dw.w_min_h[i * nh + j], dh[j], eta * min[i], m);
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (int j = 0; j < nh; ++j)
        update(n.w.w_s_h[i * nh + j], n.dw.w_s_h[i * nh + j], dh[j], eta * s[i], m);
    }
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (int j = 0; j < nh; ++j)
        update(n.w.w_c_h[i * nh + j], n.dw.w_c_h[i * nh + j], dh[j], eta * c[i], m);
    }
  }
  static void motor_backprop(Srn& n, std::span<const float> s, std::span<const float> c,
                             std::span<const float> target, float eta) {
    std::vector<float> net_in, hidden, out;
    hidden_net(n, s, c, net_in);
    hidden = net_in;
    for (float& h : hidden) h = sigmoid(h);
    outputs(n.w.w_h_mout, n.w.b_mout, hidden, out);
    backprop(n, &SrnTensors::w_h_mout, &SrnTensors::b_mout, hidden, out, target, {}, s, c, eta);
  }
  // The Min units are added after C, in increasing order (srn.hpp).
  static void predict_backprop(Srn& n, std::span<const float> min, std::span<const float> s,
                               std::span<const float> c, std::span<const float> target, float eta) {
    const int nh = n.params.hidden;
    std::vector<float> net_in, hidden, out;
    hidden_net(n, s, c, net_in);
    for (std::size_t i = 0; i < min.size(); ++i) {
      for (int j = 0; j < nh; ++j) net_in[j] += min[i] * n.w.w_min_h[i * nh + j];
    }
    hidden = net_in;
    for (float& h : hidden) h = sigmoid(h);
    outputs(n.w.w_h_p, n.w.b_p, hidden, out);
    backprop(n, &SrnTensors::w_h_p, &SrnTensors::b_p, hidden, out, target, min, s, c, eta);
  }
};

// Steps 5 and 6 over a few steps of a decoy moving across the image, in the library and the reference;
// `motor_in` 2 is a mobile robot's network (Min: turn / 8, drive / 8; Mout: 16 bits).
void expect_matches_reference(float momentum, int motor_in = 1) {
  SrnParams p;
  p.momentum = momentum;
  p.motor_in = motor_in;
  p.motor_out = 8 * motor_in;
  Rng rng(31);
  Srn lib = make_srn(p, rng);
  Srn ref = lib;
  std::vector<float> c(30, 0.5f);
  std::vector<float> motor_target(p.motor_out);
  for (int k = 0; k < p.motor_out; ++k) motor_target[k] = static_cast<float>(k % 3 != 1);
  for (int step = 0; step < 6; ++step) {
    const std::vector<float> s = decoy_image(10 + 3 * step), next = decoy_image(13 + 3 * step);
    const std::vector<float> min_both = {0.125f * static_cast<float>(step),
                                         0.125f * static_cast<float>(7 - step)};
    const std::span<const float> min = std::span<const float>(min_both).first(motor_in);
    motor_backprop(lib, s, c, motor_target, 0.5f);
    if (motor_in == 1) {
      predict_backprop(lib, min[0], s, c, next, 0.1f);  // the paper's single-unit overload
    } else {
      predict_backprop(lib, min, s, c, next, 0.1f);
    }
    Reference::motor_backprop(ref, s, c, motor_target, 0.5f);
    Reference::predict_backprop(ref, min, s, c, next, 0.1f);
    ASSERT_TRUE(same_bits(lib.w, ref.w)) << "step " << step;
    if (momentum != 0.0f) {
      ASSERT_TRUE(same_bits(lib.dw, ref.dw)) << "step " << step;
    }
    c = lib.pred_hidden;
  }
}

TEST(Srn, SparsePathGivesTheBitsOfTheDenseReference) { expect_matches_reference(0.0f); }

TEST(Srn, MomentumPathGivesTheBitsOfTheDenseReference) { expect_matches_reference(0.9f); }

TEST(Srn, TwoMotorInputsGiveTheBitsOfTheDenseReference) { expect_matches_reference(0.0f, 2); }

TEST(Srn, TwoMotorInputsWithMomentumGiveTheBitsOfTheDenseReference) { expect_matches_reference(0.9f, 2); }

TEST(Srn, MomentumAddsTheScaledPreviousChange) {
  constexpr float kMomentum = 0.5f;
  constexpr float kTol = 1e-7f;
  SrnParams p;
  p.momentum = kMomentum;
  Rng rng(41);
  Srn net = make_srn(p, rng);
  const std::vector<float> c(30, 0.5f), first = decoy_image(12), second = decoy_image(14);
  predict_backprop(net, 0.5f, first, c, second, 0.1f);
  const SrnTensors previous = net.dw;
  // The plain gradient step of the second pass: the same network without momentum.
  Srn plain = net;
  plain.params.momentum = 0.0f;
  const SrnTensors before = plain.w;
  predict_backprop(plain, 0.5f, second, c, first, 0.1f);
  predict_backprop(net, 0.5f, second, c, first, 0.1f);
  int with_history = 0;
  for (const NamedTensor& t : kPredictionTensors) {
    for (std::size_t i = 0; i < (net.w.*t.tensor).size(); ++i) {
      const float gradient_step = (plain.w.*t.tensor)[i] - (before.*t.tensor)[i];
      const float expected = gradient_step + kMomentum * (previous.*t.tensor)[i];
      ASSERT_NEAR((net.dw.*t.tensor)[i], expected, kTol) << t.name << "[" << i << "]";
      with_history += (previous.*t.tensor)[i] != 0.0f;
    }
  }
  // S rows lit by the first image but not the second move by momentum alone: the dense path.
  EXPECT_GT(with_history, 1000);
  const std::size_t row = (3 * 40 + 12) * 30;  // a pixel of the first decoy only
  ASSERT_EQ(second[3 * 40 + 12], 0.0f);
  EXPECT_NE(net.dw.w_s_h[row], 0.0f);
  EXPECT_FLOAT_EQ(net.dw.w_s_h[row], kMomentum * previous.w_s_h[row]);
}

TEST(Srn, MomentumTermsStayZeroWithoutMomentum) {
  Rng rng(42);
  Srn net = make_srn(SrnParams{}, rng);
  const std::vector<float> c(30, 0.5f), s = decoy_image(12), target = {1, 0, 1, 0, 1, 0, 1, 0};
  motor_backprop(net, s, c, target, 0.5f);
  predict_backprop(net, 0.5f, s, c, decoy_image(13), 0.1f);
  for (const NamedTensor& t : kAllTensors) {
    const std::vector<float>& dw = net.dw.*t.tensor;
    EXPECT_TRUE(std::all_of(dw.begin(), dw.end(), [](float x) { return x == 0.0f; })) << t.name;
  }
}

TEST(Srn, BackpropMovesTheOutputsTowardTheTarget) {
  Rng rng(43);
  Srn net = make_srn(SrnParams{}, rng);
  const std::vector<float> c(30, 0.5f), s = decoy_image(12), next = decoy_image(13);
  predict_forward(net, 0.5f, s, c);
  const double before = half_squared_error(net.prediction, next);
  predict_backprop(net, 0.5f, s, c, next, 0.1f);
  predict_forward(net, 0.5f, s, c);
  EXPECT_LT(half_squared_error(net.prediction, next), before);
}

TEST(Srn, PassesDoNotAllocate) {
  Rng rng(44);
  Srn net = make_srn(SrnParams{}, rng);
  const std::vector<float> c(30, 0.5f), s = decoy_image(12), next = decoy_image(13);
  const std::vector<float> target = {1, 0, 1, 0, 1, 0, 1, 0};
  const long before = autotelic::testing_support::allocations();
  motor_backprop(net, s, c, target, 0.5f);
  predict_backprop(net, 0.5f, s, c, next, 0.1f);
  motor_forward(net, next, c);
  predict_forward_after_motor(net, 0.25f);
  predict_forward(net, 0.25f, next, c);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(Srn, PassesWithTwoMotorInputsDoNotAllocate) {
  SrnParams p;
  p.motor_in = 2;
  p.motor_out = 16;
  Rng rng(45);
  Srn net = make_srn(p, rng);
  const std::vector<float> c(30, 0.5f), s = decoy_image(12), next = decoy_image(13);
  std::vector<float> target(16);
  for (int k = 0; k < 16; ++k) target[k] = static_cast<float>(k % 2);
  const std::vector<float> min = {0.25f, 0.625f};
  const long before = autotelic::testing_support::allocations();
  motor_backprop(net, s, c, target, 0.5f);
  predict_backprop(net, min, s, c, next, 0.1f);
  motor_forward(net, next, c);
  predict_forward_after_motor(net, min);
  predict_forward(net, min, next, c);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

// A seeded run of the learning steps pinned by a hash of the weights: any change of arithmetic, of the
// draw order or of the passes changes it. The same on every ISA the kernels are built for.
TEST(Srn, GoldenHashOfASeededRun) {
  Rng rng(2004, Stream::kNetworkInit);
  Srn net = make_srn(SrnParams{}, rng);
  std::vector<float> c(30, 0.5f);
  std::vector<float> target(8);
  for (int step = 0; step < 50; ++step) {
    const std::vector<float> s = decoy_image(step % 36), next = decoy_image((step + 1) % 36);
    for (int b = 0; b < 8; ++b) target[b] = static_cast<float>((step + b) % 3 == 0);
    motor_backprop(net, s, c, target, step % 2 == 0 ? 0.5f : 0.1f);
    predict_backprop(net, static_cast<float>(step % 9) / 8.0f, s, c, next, 0.1f);
    c = net.pred_hidden;
    motor_forward(net, next, c);
    predict_forward_after_motor(net, static_cast<float>((step + 1) % 9) / 8.0f);
  }
  std::uint64_t h = autotelic::core::fnv1a64({});
  for (const NamedTensor& t : kAllTensors) {
    const std::vector<float>& v = net.w.*t.tensor;
    h = autotelic::core::fnv1a64(
        std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)), h);
  }
  h = autotelic::core::fnv1a64(std::string_view(reinterpret_cast<const char*>(net.prediction.data()),
                                                net.prediction.size() * sizeof(float)),
                               h);
  EXPECT_EQ(h, 0xabbb0054731dce5fULL) << std::hex << h;
}

}  // namespace
