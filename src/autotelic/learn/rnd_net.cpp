#include "autotelic/learn/rnd_net.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/srn.hpp"

// As in srn.cpp: on x86-64 GCC also builds AVX2 and AVX-512 copies of the two dense kernels, chosen at load
// time; the loops fix every sum's order and -ffp-contract=off forbids fusing, so all copies give the same
// bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(AUTOTELIC_NO_SIMD_CLONES)
#define AUTOTELIC_RND_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), noinline))
#else
#define AUTOTELIC_RND_KERNEL
#endif

namespace autotelic::learn {
namespace {

constexpr double kVarianceFloor = 1e-8;  // sigma = sqrt(var + 1e-8): a constant pixel divides by 1e-4, not 0

std::size_t size_of(int n) { return static_cast<std::size_t>(n); }

void init_tensor(std::vector<float>& t, std::size_t n, double bound, core::Rng& rng) {
  t.resize(n);
  for (float& v : t) v = static_cast<float>(rng.uniform(-bound, bound));
}

// a = 1 / sqrt(fan_in) for a layer's weights and its bias (rnd_net.hpp).
void init_layers(RndLayers& l, const RndParams& p, core::Rng& rng) {
  const double a_in = 1.0 / std::sqrt(static_cast<double>(p.inputs));
  const double a_hidden = 1.0 / std::sqrt(static_cast<double>(p.hidden));
  init_tensor(l.w_xh, size_of(p.inputs) * size_of(p.hidden), a_in, rng);
  init_tensor(l.b_h, size_of(p.hidden), a_in, rng);
  init_tensor(l.w_ho, size_of(p.hidden) * size_of(p.outputs), a_hidden, rng);
  init_tensor(l.b_o, size_of(p.outputs), a_hidden, rng);
}

// out[j] = b[j] + ((acc_0[j] + acc_1[j]) + (acc_2[j] + acc_3[j])), where acc_l[j] sums in[i] * w[i][j]
// over the rows i with i % 4 == l, in increasing i. Four independent sums hide the latency of the
// additions (one chain of n_in dependent additions per output was a third of an rnd step); the columns
// go in blocks of kBlock so that the sums stay in registers. Every SIMD copy gives the same bits.
constexpr int kLanes = 4;
constexpr int kBlock = 16;

// One block of kBlock columns (j0 .. j0 + kBlock) of a layer whose width is a multiple of kBlock: the four
// sums are named arrays of constant size, so they stay in registers.
inline void affine_block(const float* __restrict w, const float* __restrict in, int n_in, int n_out, int j0,
                         float* __restrict sum) {
  float acc0[kBlock] = {}, acc1[kBlock] = {}, acc2[kBlock] = {}, acc3[kBlock] = {};
  const int n4 = n_in - n_in % kLanes;
  for (int i = 0; i < n4; i += kLanes) {
    const float x0 = in[i], x1 = in[i + 1], x2 = in[i + 2], x3 = in[i + 3];
    const float* r0 = w + size_of(i) * size_of(n_out) + j0;
    const float* r1 = r0 + n_out;
    const float* r2 = r1 + n_out;
    const float* r3 = r2 + n_out;
    for (int j = 0; j < kBlock; ++j) {
      acc0[j] += x0 * r0[j];
      acc1[j] += x1 * r1[j];
      acc2[j] += x2 * r2[j];
      acc3[j] += x3 * r3[j];
    }
  }
  float* tail[kLanes] = {acc0, acc1, acc2, acc3};
  for (int i = n4; i < n_in; ++i) {
    const float* row = w + size_of(i) * size_of(n_out) + j0;
    for (int j = 0; j < kBlock; ++j) tail[i - n4][j] += in[i] * row[j];
  }
  for (int j = 0; j < kBlock; ++j) sum[j] = (acc0[j] + acc1[j]) + (acc2[j] + acc3[j]);
}

AUTOTELIC_RND_KERNEL void affine(const float* __restrict w, const float* __restrict b,
                                 const float* __restrict in, int n_in, float* __restrict out, int n_out) {
  int j0 = 0;
  for (; j0 + kBlock <= n_out; j0 += kBlock) {
    float sum[kBlock];
    affine_block(w, in, n_in, n_out, j0, sum);
    for (int j = 0; j < kBlock; ++j) out[j0 + j] = b[j0 + j] + sum[j];
  }
  // Columns past the last whole block (a width that is not a multiple of kBlock): the same sums, one by one.
  for (int j = j0; j < n_out; ++j) {
    float acc[kLanes] = {};
    for (int i = 0; i < n_in; ++i) acc[i % kLanes] += in[i] * w[size_of(i) * size_of(n_out) + j];
    out[j] = b[j] + ((acc[0] + acc[1]) + (acc[2] + acc[3]));
  }
}

void network_forward(const RndParams& p, const RndLayers& l, const float* x, float* hidden, float* out) {
  affine(l.w_xh.data(), l.b_h.data(), x, p.inputs, hidden, p.hidden);
  for (int j = 0; j < p.hidden; ++j) hidden[j] = sigmoid(hidden[j]);
  affine(l.w_ho.data(), l.b_o.data(), hidden, p.hidden, out, p.outputs);
}

// w[j] += delta[j] * scale over one row.
void update_row(float* __restrict w, const float* __restrict delta, float scale, int n) {
  for (int j = 0; j < n; ++j) w[j] += delta[j] * scale;
}

// The input layer's update: row i of w (n_out wide) += delta * (minus_rate * x[i]).
AUTOTELIC_RND_KERNEL void update_input_rows(float* __restrict w, const float* __restrict delta,
                                            const float* __restrict x, float minus_rate, int n_in,
                                            int n_out) {
  for (int i = 0; i < n_in; ++i) update_row(w + size_of(i) * size_of(n_out), delta, minus_rate * x[i], n_out);
}

bool all_finite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

bool all_finite(const RndLayers& l) {
  return all_finite(l.w_xh) && all_finite(l.b_h) && all_finite(l.w_ho) && all_finite(l.b_o);
}

void put_layers(core::ByteWriter& out, const RndLayers& l) {
  for (const std::vector<float>* v : {&l.w_xh, &l.b_h, &l.w_ho, &l.b_o}) out.put_floats(*v);
}

bool get_layers(core::ByteReader& in, RndLayers& l) {
  for (std::vector<float>* v : {&l.w_xh, &l.b_h, &l.w_ho, &l.b_o}) {
    if (!in.get_floats(*v)) return false;
  }
  return true;
}

void put_doubles(core::ByteWriter& out, const std::vector<double>& v) {
  for (double d : v) out.put<double>(d);
}

bool get_doubles(core::ByteReader& in, std::vector<double>& v) {
  return in.take(v.data(), v.size() * sizeof(double));
}

}  // namespace

RndNet make_rnd(const RndParams& params, core::Rng& init) {
  AUTOTELIC_ASSERT(params.inputs > 0 && params.hidden > 0 && params.outputs > 0);
  RndNet net;
  net.params = params;
  // Draw order (rnd_net.hpp): the target, then the predictor.
  init_layers(net.target, params, init);
  init_layers(net.predictor, params, init);
  const std::size_t ni = size_of(params.inputs), nh = size_of(params.hidden), no = size_of(params.outputs);
  net.mean.assign(ni, 0.0);
  net.m2.assign(ni, 0.0);
  net.x.assign(ni, 0.0f);
  net.target_hidden.assign(nh, 0.0f);
  net.target_out.assign(no, 0.0f);
  net.pred_hidden.assign(nh, 0.0f);
  net.pred_out.assign(no, 0.0f);
  net.delta_out.assign(no, 0.0f);
  net.delta_hidden.assign(nh, 0.0f);
  return net;
}

namespace {

// Welford (1962), stable where the naive sum of squares would cancel; 1 / count is taken once, so the loop
// vectorises (each of the SIMD copies gives the same bits).
AUTOTELIC_RND_KERNEL void welford(double* __restrict mean, double* __restrict m2, const float* __restrict s,
                                  std::size_t n, double inv_count) {
  for (std::size_t i = 0; i < n; ++i) {
    const double v = s[i];
    const double d = v - mean[i];
    mean[i] += d * inv_count;
    m2[i] += d * (v - mean[i]);
  }
}

// x = clamp((s - mean) / sigma, -clip, clip), sigma = sqrt(m2 / count + 1e-8), the division and the square
// root in float (both correctly rounded, so every copy gives the same bits; the file is compiled with
// -fno-math-errno so that sqrtf vectorises).
AUTOTELIC_RND_KERNEL void standardise(const double* __restrict mean, const double* __restrict m2,
                                      const float* __restrict s, float* __restrict x, std::size_t n,
                                      double inv_count, float clip) {
  for (std::size_t i = 0; i < n; ++i) {
    const float var = static_cast<float>(m2[i] * inv_count + kVarianceFloor);
    const float z = static_cast<float>(static_cast<double>(s[i]) - mean[i]) / std::sqrt(var);
    x[i] = std::min(clip, std::max(-clip, z));
  }
}

}  // namespace

void rnd_observe(RndNet& net, std::span<const float> s) {
  AUTOTELIC_ASSERT(s.size() == net.mean.size());
  ++net.count;
  welford(net.mean.data(), net.m2.data(), s.data(), s.size(), 1.0 / static_cast<double>(net.count));
}

void rnd_normalise(RndNet& net, std::span<const float> s) {
  AUTOTELIC_ASSERT(s.size() == net.x.size());
  if (net.count == 0) {
    std::fill(net.x.begin(), net.x.end(), 0.0f);
    return;
  }
  standardise(net.mean.data(), net.m2.data(), s.data(), net.x.data(), s.size(),
              1.0 / static_cast<double>(net.count), static_cast<float>(net.params.clip));
}

double rnd_forward(RndNet& net) {
  const RndParams& p = net.params;
  network_forward(p, net.target, net.x.data(), net.target_hidden.data(), net.target_out.data());
  network_forward(p, net.predictor, net.x.data(), net.pred_hidden.data(), net.pred_out.data());
  double sum = 0.0;
  for (int k = 0; k < p.outputs; ++k) {
    const double e = static_cast<double>(net.pred_out[k]) - static_cast<double>(net.target_out[k]);
    sum += e * e;
  }
  return sum / p.outputs;
}

void rnd_train(RndNet& net) {
  const RndParams& p = net.params;
  RndLayers& g = net.predictor;
  const float two_over_k = 2.0f / static_cast<float>(p.outputs);
  const float minus_rate = -p.rate;
  float* d_out = net.delta_out.data();
  float* d_hidden = net.delta_hidden.data();
  for (int k = 0; k < p.outputs; ++k) d_out[k] = two_over_k * (net.pred_out[k] - net.target_out[k]);
  // Hidden deltas from the output weights before this step's change, then the output layer's update.
  for (int j = 0; j < p.hidden; ++j) {
    float* row = g.w_ho.data() + size_of(j) * size_of(p.outputs);
    float back = 0.0f;
    for (int k = 0; k < p.outputs; ++k) back += row[k] * d_out[k];
    const float h = net.pred_hidden[j];
    d_hidden[j] = back * (h * (1.0f - h));
    update_row(row, d_out, minus_rate * h, p.outputs);
  }
  update_row(g.b_o.data(), d_out, minus_rate, p.outputs);
  update_row(g.b_h.data(), d_hidden, minus_rate, p.hidden);
  update_input_rows(g.w_xh.data(), d_hidden, net.x.data(), minus_rate, p.inputs, p.hidden);
}

void save_rnd(const RndNet& net, core::ByteWriter& out) {
  const RndParams& p = net.params;
  for (int n : {p.inputs, p.hidden, p.outputs}) out.put<std::int32_t>(n);
  put_layers(out, net.target);
  put_layers(out, net.predictor);
  out.put<std::uint64_t>(net.count);
  put_doubles(out, net.mean);
  put_doubles(out, net.m2);
}

std::string restore_rnd(RndNet& net, core::ByteReader& in) {
  const RndParams& p = net.params;
  std::int32_t inputs = 0, hidden = 0, outputs = 0;
  if (!in.get(inputs) || !in.get(hidden) || !in.get(outputs)) return "truncated rnd state (sizes)";
  if (inputs != p.inputs || hidden != p.hidden || outputs != p.outputs) {
    return "rnd state of a " + std::to_string(inputs) + "-" + std::to_string(hidden) + "-" +
           std::to_string(outputs) + " network, this one is " + std::to_string(p.inputs) + "-" +
           std::to_string(p.hidden) + "-" + std::to_string(p.outputs);
  }
  // Read into a copy, so that bad bytes leave the net as it was.
  RndNet loaded = net;
  if (!get_layers(in, loaded.target) || !get_layers(in, loaded.predictor)) {
    return "truncated rnd state (weights)";
  }
  if (!in.get(loaded.count) || !get_doubles(in, loaded.mean) || !get_doubles(in, loaded.m2)) {
    return "truncated rnd state (normaliser)";
  }
  if (!all_finite(loaded.target) || !all_finite(loaded.predictor)) return "non-finite rnd weights";
  // m2 is not checked for sign: Welford's update can leave a constant pixel an ulp below 0.
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!std::all_of(loaded.mean.begin(), loaded.mean.end(), finite) ||
      !std::all_of(loaded.m2.begin(), loaded.m2.end(), finite)) {
    return "non-finite rnd normaliser";
  }
  net = std::move(loaded);
  return "";
}

}  // namespace autotelic::learn
