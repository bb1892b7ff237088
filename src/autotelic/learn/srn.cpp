#include "autotelic/learn/srn.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/kernels.hpp"

namespace autotelic::learn {
namespace {

constexpr float kNetClip = 15.0f;  // docs/model.md, Network: sigmoid(clip(net, -15, 15)), as conx
constexpr int kLanes = 16;         // partial sums of the hidden-delta dot product (srn.hpp)
constexpr int kRowGroup = 6;       // rows added per sweep over the outputs (srn.hpp, output net)

void init_tensor(std::vector<float>& t, std::size_t n, float range, core::Rng& rng) {
  t.resize(n);
  const double r = range;
  for (float& v : t) v = static_cast<float>(rng.uniform(-r, r));
}

// exp(x) for x in [-15, 15] (the clipped net input) from +, -, * and bit operations only, so it is the
// same on every libm and ISA and vectorises: x = n ln2 + r with |r| <= ln2 / 2 (Cody and Waite's two-part
// ln2), e^r from Cephes' expf polynomial (about 1 ulp), 2^n put into the exponent bits. No range checks
// are needed: |n| <= 22.
inline float exp_clipped(float x) {
  constexpr float kLog2e = 1.44269504088896341f;
  constexpr float kRoundShift = 12582912.0f;  // 1.5 * 2^23: t's low mantissa bits then hold round(x log2 e)
  constexpr float kLn2Hi = 0.693359375f;      // 9 bits: n * kLn2Hi is exact
  constexpr float kLn2Lo = -2.12194440e-4f;
  const float t = x * kLog2e + kRoundShift;
  const float n = t - kRoundShift;
  const std::int32_t n_int = std::bit_cast<std::int32_t>(t) - std::bit_cast<std::int32_t>(kRoundShift);
  float r = x - n * kLn2Hi;
  r = r - n * kLn2Lo;
  float poly = 1.9875691500e-4f;
  poly = poly * r + 1.3981999507e-3f;
  poly = poly * r + 8.3334519073e-3f;
  poly = poly * r + 4.1665795894e-2f;
  poly = poly * r + 1.6666665459e-1f;
  poly = poly * r + 5.0000001201e-1f;
  const float e_r = poly * (r * r) + r + 1.0f;
  return e_r * std::bit_cast<float>((n_int + 127) << 23);
}

// clip(net, -15, 15) on the bits: the magnitude of a finite float orders like an integer. A float select
// would keep GCC from vectorising the loops around it (under the default -ftrapping-math); this does
// not. A NaN becomes +-15.
inline float clip_net(float net) {
  constexpr std::int32_t kClipBits = std::bit_cast<std::int32_t>(kNetClip);
  const std::int32_t bits = std::bit_cast<std::int32_t>(net);
  const std::int32_t magnitude = bits & 0x7fffffff;
  const std::int32_t clipped = magnitude > kClipBits ? kClipBits : magnitude;
  return std::bit_cast<float>((bits & static_cast<std::int32_t>(0x80000000u)) | clipped);
}

inline float logistic(float net) { return 1.0f / (1.0f + exp_clipped(-clip_net(net))); }

void logistic_in_place(float* x, int n) {
  for (int k = 0; k < n; ++k) x[k] = logistic(x[k]);
}

// out[k] += a * row[k].
void add_scaled(float* __restrict out, const float* __restrict row, float a, int n) {
  for (int k = 0; k < n; ++k) out[k] += a * row[k];
}

// out[k] += sum_r rows[r][k] * coef[r], the rows added one after the other in increasing r (the same
// roundings as one add_scaled per row). kRowGroup rows share a sweep over out, so out is loaded and
// stored once per group rather than once per row.
void add_rows(float* __restrict out, const float* __restrict rows, const float* __restrict coef, int count,
              int n) {
  const auto row = [&](int r) { return rows + static_cast<std::size_t>(r) * n; };
  int r = 0;
  for (; r + kRowGroup <= count; r += kRowGroup) {
    const float *w0 = row(r), *w1 = row(r + 1), *w2 = row(r + 2), *w3 = row(r + 3), *w4 = row(r + 4),
                *w5 = row(r + 5);
    const float c0 = coef[r], c1 = coef[r + 1], c2 = coef[r + 2], c3 = coef[r + 3], c4 = coef[r + 4],
                c5 = coef[r + 5];
    for (int k = 0; k < n; ++k) {
      float o = out[k];
      o += w0[k] * c0;
      o += w1[k] * c1;
      o += w2[k] * c2;
      o += w3[k] * c3;
      o += w4[k] * c4;
      o += w5[k] * c5;
      out[k] = o;
    }
  }
  for (; r < count; ++r) add_scaled(out, row(r), coef[r], n);
}

// The net input of H from S, C and the bias (srn.hpp): bias, then the nonzero S rows, then the C rows.
AUTOTELIC_KERNEL void hidden_net_from_state(const SrnTensors& w, int nh, std::span<const float> s,
                                            std::span<const float> c, float* __restrict out) {
  with_paper_size(nh, [&](auto n) {
    std::copy(w.b_h.begin(), w.b_h.end(), out);
    for_each_nonzero(s, [&](std::size_t i, float v) { add_scaled(out, &w.w_s_h[i * n], v, n); });
    add_rows(out, w.w_c_h.data(), c.data(), static_cast<int>(c.size()), n);
  });
}

// h = sigmoid(net + Min * w_min_h): the prediction pass's hidden units from the shared net input. Two Min
// units (a mobile robot) are added in increasing order, (net + Min_0 * w_0) + Min_1 * w_1 (srn.hpp).
AUTOTELIC_KERNEL void prediction_hidden(const float* __restrict net, std::span<const float> min,
                                        const float* __restrict w_min_h, float* __restrict h, int nh) {
  with_paper_size(nh, [&](auto n) {
    const float m0 = min[0];
    if (min.size() == 1) {
      for (int j = 0; j < n; ++j) h[j] = logistic(net[j] + m0 * w_min_h[j]);
    } else {
      const float m1 = min[1];
      const float* __restrict w1 = w_min_h + n;
      for (int j = 0; j < n; ++j) h[j] = logistic((net[j] + m0 * w_min_h[j]) + m1 * w1[j]);
    }
  });
}

AUTOTELIC_KERNEL void hidden_activation(const float* __restrict net, float* __restrict h, int nh) {
  with_paper_size(nh, [&](auto n) {
    for (int j = 0; j < n; ++j) h[j] = logistic(net[j]);
  });
}

// out = sigmoid(b + sum_j w[j][.] * h[j]) over one output bank.
AUTOTELIC_KERNEL void output_forward(const float* __restrict w, const float* __restrict b,
                                     const float* __restrict h, int nh, float* __restrict out, int n_out) {
  with_paper_size(n_out, [&](auto n) {
    std::copy(b, b + n, out);
    add_rows(out, w, h, nh, n);
    logistic_in_place(out, n);
  });
}

// ((l0 + l8) ... then + 4, + 2, + 1 apart): the fixed pairwise sum of the lanes (srn.hpp).
float sum_lanes(float* acc) {
  for (int l = 0; l < 8; ++l) acc[l] = acc[l] + acc[l + 8];
  for (int l = 0; l < 4; ++l) acc[l] = acc[l] + acc[l + 4];
  for (int l = 0; l < 2; ++l) acc[l] = acc[l] + acc[l + 2];
  return acc[0] + acc[1];
}

// One weight row of an output bank: returns sum_k w[k] * delta[k] over the weights as they were (the
// hidden unit's back-propagated error) and applies dW = delta[k] * scale (+ momentum * dW_prev).
// Lane l sums the k with k % 16 == l in increasing k.
template <bool kMomentum>
float back_and_update_row(float* __restrict w, float* __restrict dw, const float* __restrict delta,
                          float scale, float momentum, int n) {
  float acc[kLanes] = {};
  int k = 0;
  for (; k + kLanes <= n; k += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const float wv = w[k + l];
      const float dv = delta[k + l];
      acc[l] += wv * dv;
      if constexpr (kMomentum) {
        const float change = dv * scale + momentum * dw[k + l];
        w[k + l] = wv + change;
        dw[k + l] = change;
      } else {
        w[k + l] = wv + dv * scale;
      }
    }
  }
  for (int l = 0; k < n && l < kLanes; ++k, ++l) {
    const float wv = w[k];
    acc[l] += wv * delta[k];
    if constexpr (kMomentum) {
      const float change = delta[k] * scale + momentum * dw[k];
      w[k] = wv + change;
      dw[k] = change;
    } else {
      w[k] = wv + delta[k] * scale;
    }
  }
  return sum_lanes(acc);
}

// back_and_update_row for two rows at once, momentum 0: the same sums per row, but two independent
// chains of additions keep the adder busy, and each delta is loaded once for both rows.
void back_and_update_rows2(float* __restrict w0, float* __restrict w1, const float* __restrict delta,
                           float s0, float s1, int n, float& back0, float& back1) {
  float acc0[kLanes] = {};
  float acc1[kLanes] = {};
  int k = 0;
  for (; k + kLanes <= n; k += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const float dv = delta[k + l];
      const float v0 = w0[k + l];
      const float v1 = w1[k + l];
      acc0[l] += v0 * dv;
      acc1[l] += v1 * dv;
      w0[k + l] = v0 + dv * s0;
      w1[k + l] = v1 + dv * s1;
    }
  }
  for (int l = 0; k < n && l < kLanes; ++k, ++l) {
    const float dv = delta[k];
    const float v0 = w0[k];
    const float v1 = w1[k];
    acc0[l] += v0 * dv;
    acc1[l] += v1 * dv;
    w0[k] = v0 + dv * s0;
    w1[k] = v1 + dv * s1;
  }
  back0 = sum_lanes(acc0);
  back1 = sum_lanes(acc1);
}

// dW = delta * scale (+ momentum * dW_prev) over one row; scale = eta * a_from.
template <bool kMomentum>
void update_row(float* __restrict w, float* __restrict dw, const float* __restrict delta, float scale,
                float momentum, int n) {
  for (int k = 0; k < n; ++k) {
    if constexpr (kMomentum) {
      const float change = delta[k] * scale + momentum * dw[k];
      w[k] += change;
      dw[k] = change;
    } else {
      w[k] += delta[k] * scale;
    }
  }
}

// One output bank of a pass, with its weights from H and its bias, and the pass's activations.
struct OutputBank {
  float* w;
  float* dw;
  float* b;
  float* db;
  const float* out;
  const float* hidden;
  int n;
};

// The output side of one backprop pass (docs/model.md, Network; conx 6.13 with its flat-spot offset): output
// deltas, then per hidden unit j its delta from the weights before this pass's update, and the update
// of the bank's weights and bias.
template <bool kMomentum>
void backprop_output_impl(const SrnParams& p, const OutputBank& bank, const int n,
                          std::span<const float> target, float eta, float* __restrict delta,
                          float* __restrict delta_hidden) {
  for (int k = 0; k < n; ++k) {
    const float a = bank.out[k];
    delta[k] = (target[k] - a) * (a * (1.0f - a) + p.flat_spot);
  }
  update_row<kMomentum>(bank.b, bank.db, delta, eta, p.momentum, n);
  // Rows go from the last to the first: the forward pass just read them first to last, so the rows it
  // read last are still in the L1 cache. Each row's sums are its own, so the order changes no bit.
  int j = p.hidden;
  if (!kMomentum && n >= kLanes) {
    for (; j >= 2; j -= 2) {
      const std::size_t row = static_cast<std::size_t>(j - 2) * n;
      const float h0 = bank.hidden[j - 2], h1 = bank.hidden[j - 1];
      float back0, back1;
      back_and_update_rows2(bank.w + row, bank.w + row + n, delta, eta * h0, eta * h1, n, back0, back1);
      delta_hidden[j - 2] = back0 * (h0 * (1.0f - h0) + p.flat_spot);
      delta_hidden[j - 1] = back1 * (h1 * (1.0f - h1) + p.flat_spot);
    }
  }
  for (j = j - 1; j >= 0; --j) {
    const std::size_t row = static_cast<std::size_t>(j) * n;
    const float h = bank.hidden[j];
    const float back =
        back_and_update_row<kMomentum>(bank.w + row, bank.dw + row, delta, eta * h, p.momentum, n);
    delta_hidden[j] = back * (h * (1.0f - h) + p.flat_spot);
  }
}

AUTOTELIC_KERNEL void backprop_output(const SrnParams& p, OutputBank bank, std::span<const float> target,
                                      float eta, float* delta, float* delta_hidden) {
  if (p.momentum == 0.0f) {
    with_paper_size(
        bank.n, [&](auto n) { backprop_output_impl<false>(p, bank, n, target, eta, delta, delta_hidden); });
  } else {
    backprop_output_impl<true>(p, bank, bank.n, target, eta, delta, delta_hidden);
  }
}

// The input side of one backprop pass: b_h, S->H, C->H and, for the prediction pass (`min` not empty),
// Min->H. With momentum 0 the S rows of zero inputs are skipped: their dW is exactly 0.
template <bool kMomentum>
void update_inputs_impl(Srn& net, const int nh, std::span<const float> min, std::span<const float> s,
                        std::span<const float> c, float eta) {
  const float m = net.params.momentum;
  const float* dh = net.delta_hidden.data();
  update_row<kMomentum>(net.w.b_h.data(), net.dw.b_h.data(), dh, eta, m, nh);
  for (std::size_t i = 0; i < min.size(); ++i) {
    update_row<kMomentum>(&net.w.w_min_h[i * nh], &net.dw.w_min_h[i * nh], dh, eta * min[i], m, nh);
  }
  if constexpr (kMomentum) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      update_row<true>(&net.w.w_s_h[i * nh], &net.dw.w_s_h[i * nh], dh, eta * s[i], m, nh);
    }
  } else {
    for_each_nonzero(s, [&](std::size_t i, float v) {
      update_row<false>(&net.w.w_s_h[i * nh], nullptr, dh, eta * v, 0.0f, nh);
    });
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    update_row<kMomentum>(&net.w.w_c_h[i * nh], &net.dw.w_c_h[i * nh], dh, eta * c[i], m, nh);
  }
}

AUTOTELIC_KERNEL void update_inputs(Srn& net, std::span<const float> min, std::span<const float> s,
                                    std::span<const float> c, float eta) {
  if (net.params.momentum == 0.0f) {
    with_paper_size(net.params.hidden, [&](auto nh) { update_inputs_impl<false>(net, nh, min, s, c, eta); });
  } else {
    update_inputs_impl<true>(net, net.params.hidden, min, s, c, eta);
  }
}

void check_inputs(const Srn& net, std::span<const float> s, std::span<const float> c) {
  AUTOTELIC_ASSERT(static_cast<int>(s.size()) == net.params.state);
  AUTOTELIC_ASSERT(static_cast<int>(c.size()) == net.params.context);
  (void)net;
  (void)s;
  (void)c;
}

void check_min(const Srn& net, std::span<const float> min) {
  AUTOTELIC_ASSERT(static_cast<int>(min.size()) == net.params.motor_in);
  (void)net;
  (void)min;
}

}  // namespace

Srn make_srn(const SrnParams& params, core::Rng& init) {
  AUTOTELIC_ASSERT(params.motor_in >= 1 && params.motor_in <= kMaxMotorIn);
  AUTOTELIC_ASSERT(params.value == 0 || params.value == 1);
  Srn net;
  net.params = params;
  const auto n = [](int a) { return static_cast<std::size_t>(a); };
  const std::size_t nh = n(params.hidden);
  // Draw order (srn.hpp): the tensors in SrnTensors order, each in storage order.
  init_tensor(net.w.w_min_h, n(params.motor_in) * nh, params.init_range, init);
  init_tensor(net.w.w_s_h, n(params.state) * nh, params.init_range, init);
  init_tensor(net.w.w_c_h, n(params.context) * nh, params.init_range, init);
  init_tensor(net.w.b_h, nh, params.init_range, init);
  init_tensor(net.w.w_h_mout, nh * n(params.motor_out), params.init_range, init);
  init_tensor(net.w.b_mout, n(params.motor_out), params.init_range, init);
  init_tensor(net.w.w_h_p, nh * n(params.prediction), params.init_range, init);
  init_tensor(net.w.b_p, n(params.prediction), params.init_range, init);
  net.w.w_h_v.assign(nh * n(params.value), 0.0f);
  net.w.b_v.assign(n(params.value), 0.0f);
  net.dw.w_h_v.assign(net.w.w_h_v.size(), 0.0f);
  net.dw.b_v.assign(net.w.b_v.size(), 0.0f);
  net.dw.w_min_h.assign(net.w.w_min_h.size(), 0.0f);
  net.dw.w_s_h.assign(net.w.w_s_h.size(), 0.0f);
  net.dw.w_c_h.assign(net.w.w_c_h.size(), 0.0f);
  net.dw.b_h.assign(net.w.b_h.size(), 0.0f);
  net.dw.w_h_mout.assign(net.w.w_h_mout.size(), 0.0f);
  net.dw.b_mout.assign(net.w.b_mout.size(), 0.0f);
  net.dw.w_h_p.assign(net.w.w_h_p.size(), 0.0f);
  net.dw.b_p.assign(net.w.b_p.size(), 0.0f);
  net.motor_hidden.assign(nh, 0.0f);
  net.motor_out.assign(n(params.motor_out), 0.0f);
  net.pred_hidden.assign(nh, 0.0f);
  net.prediction.assign(n(params.prediction), 0.0f);
  net.hidden_net.assign(nh, 0.0f);
  net.delta_out.assign(n(std::max(params.motor_out, params.prediction)), 0.0f);
  net.delta_hidden.assign(nh, 0.0f);
  return net;
}

float sigmoid(float net) { return logistic(net); }

void motor_forward(Srn& net, std::span<const float> s, std::span<const float> c) {
  check_inputs(net, s, c);
  const SrnParams& p = net.params;
  hidden_net_from_state(net.w, p.hidden, s, c, net.hidden_net.data());
  hidden_activation(net.hidden_net.data(), net.motor_hidden.data(), p.hidden);
  output_forward(net.w.w_h_mout.data(), net.w.b_mout.data(), net.motor_hidden.data(), p.hidden,
                 net.motor_out.data(), p.motor_out);
  net.motor_version = net.weight_version;
}

void predict_forward_after_motor(Srn& net, std::span<const float> min) {
  AUTOTELIC_ASSERT(net.motor_version == net.weight_version);
  check_min(net, min);
  const SrnParams& p = net.params;
  prediction_hidden(net.hidden_net.data(), min, net.w.w_min_h.data(), net.pred_hidden.data(), p.hidden);
  output_forward(net.w.w_h_p.data(), net.w.b_p.data(), net.pred_hidden.data(), p.hidden,
                 net.prediction.data(), p.prediction);
  net.pred_version = net.weight_version;
}

void predict_forward(Srn& net, std::span<const float> min, std::span<const float> s,
                     std::span<const float> c) {
  check_inputs(net, s, c);
  check_min(net, min);
  const SrnParams& p = net.params;
  // The same sums as motor_forward + predict_forward_after_motor, so both give the same bits. The net
  // input goes through delta_hidden (scratch here) so that hidden_net keeps the motor pass's.
  float* net_in = net.delta_hidden.data();
  hidden_net_from_state(net.w, p.hidden, s, c, net_in);
  prediction_hidden(net_in, min, net.w.w_min_h.data(), net.pred_hidden.data(), p.hidden);
  output_forward(net.w.w_h_p.data(), net.w.b_p.data(), net.pred_hidden.data(), p.hidden,
                 net.prediction.data(), p.prediction);
  net.pred_version = net.weight_version;
}

void motor_backprop(Srn& net, std::span<const float> s, std::span<const float> c,
                    std::span<const float> target, float eta) {
  AUTOTELIC_ASSERT(static_cast<int>(target.size()) == net.params.motor_out);
  check_inputs(net, s, c);
  // Step 5 trains on S_(t-1), C_(t-1): the motor pass of step 7 one step ago, if no update came since.
  if (net.motor_version != net.weight_version) motor_forward(net, s, c);
  backprop_output(net.params,
                  {net.w.w_h_mout.data(), net.dw.w_h_mout.data(), net.w.b_mout.data(), net.dw.b_mout.data(),
                   net.motor_out.data(), net.motor_hidden.data(), net.params.motor_out},
                  target, eta, net.delta_out.data(), net.delta_hidden.data());
  update_inputs(net, {}, s, c, eta);
  ++net.weight_version;
}

void predict_backprop(Srn& net, std::span<const float> min, std::span<const float> s,
                      std::span<const float> c, std::span<const float> target, float eta) {
  AUTOTELIC_ASSERT(static_cast<int>(target.size()) == net.params.prediction);
  check_inputs(net, s, c);
  check_min(net, min);
  // Step 6: the prediction pass of step 8 one step ago is reused when step 5 was skipped (r = 0).
  if (net.pred_version != net.weight_version) predict_forward(net, min, s, c);
  backprop_output(net.params,
                  {net.w.w_h_p.data(), net.dw.w_h_p.data(), net.w.b_p.data(), net.dw.b_p.data(),
                   net.prediction.data(), net.pred_hidden.data(), net.params.prediction},
                  target, eta, net.delta_out.data(), net.delta_hidden.data());
  update_inputs(net, min, s, c, eta);
  ++net.weight_version;
}

double half_squared_error(std::span<const float> outputs, std::span<const float> target) {
  AUTOTELIC_ASSERT(outputs.size() == target.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const double e = static_cast<double>(target[k]) - static_cast<double>(outputs[k]);
    sum += e * e;
  }
  return 0.5 * sum;
}

}  // namespace autotelic::learn
