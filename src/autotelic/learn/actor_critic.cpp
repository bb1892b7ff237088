#include "autotelic/learn/actor_critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/kernels.hpp"

namespace autotelic::learn {
namespace {

// Probabilities are kept off 0 and 1 in the logs so that ln pi stays finite when a unit saturates.
constexpr double kProbFloor = 1e-12;

double clamp_prob(double p) { return std::clamp(p, kProbFloor, 1.0 - kProbFloor); }

// Calls f(tensor, trace) for every actor tensor but S->H (kept by row), then g(tensor, trace) for every
// critic one.
template <class F, class G>
void for_each_pair(SrnTensors& w, Traces& z, F&& actor, G&& critic) {
  actor(w.w_c_h, z.w_c_h);
  actor(w.b_h, z.b_h);
  actor(w.w_h_mout, z.w_h_mout);
  actor(w.b_mout, z.b_mout);
  critic(w.w_h_v, z.w_h_v);
  critic(w.b_v, z.b_v);
}

// out.X += scale * d(f)/dX through the last motor pass on (s, c), for the motor pass's tensors X; `out` is
// a Traces or the network's SrnTensors (the same field names). The hidden units' gradients are all made
// from the H->Mout weights before any of them changes.
// With value_grad nonzero the function also has that gradient at V, through H and into H->V and V's bias.
template <class Out>
void add_motor_gradient_to(Srn& net, std::span<const float> s, std::span<const float> c,
                           std::span<const float> unit_grad, float scale, Out& out, float value_grad = 0.0f) {
  const SrnParams& p = net.params;
  AUTOTELIC_ASSERT(static_cast<int>(unit_grad.size()) == p.motor_out);
  AUTOTELIC_ASSERT(static_cast<int>(s.size()) == p.state && static_cast<int>(c.size()) == p.context);
  const int nm = p.motor_out;
  with_paper_size(p.hidden, [&](auto nh) {
    const float* h = net.motor_hidden.data();
    float* gh = net.delta_hidden.data();
    for (int j = 0; j < nh; ++j) {
      float back = 0.0f;
      for (int k = 0; k < nm; ++k)
        back += net.w.w_h_mout[static_cast<std::size_t>(j) * nm + k] * unit_grad[k];
      if (value_grad != 0.0f) back += net.w.w_h_v[static_cast<std::size_t>(j)] * value_grad;
      gh[j] = back * (h[j] * (1.0f - h[j]));
    }
    if (value_grad != 0.0f) {
      for (int j = 0; j < nh; ++j) out.w_h_v[static_cast<std::size_t>(j)] += scale * value_grad * h[j];
      out.b_v[0] += scale * value_grad;
    }
    for (int j = 0; j < nh; ++j) {
      const float a = scale * h[j];
      float* row = &out.w_h_mout[static_cast<std::size_t>(j) * nm];
      for (int k = 0; k < nm; ++k) row[k] += a * unit_grad[k];
    }
    for (int k = 0; k < nm; ++k) out.b_mout[k] += scale * unit_grad[k];
    for (int j = 0; j < nh; ++j) out.b_h[j] += scale * gh[j];
    // The camera image is mostly background (exactly 0): those rows' gradients are exactly 0.
    for_each_nonzero(s, [&](std::size_t i, float v) {
      const float a = scale * v;
      float* row = &out.w_s_h[i * nh];
      for (int j = 0; j < nh; ++j) row[j] += a * gh[j];
      if constexpr (std::is_same_v<Out, Traces>) {
        if (out.row_age[i] < 0) out.live_rows.push_back(static_cast<int>(i));  // capacity: every row
        out.row_age[i] = 0;
      }
    });
    for (std::size_t i = 0; i < c.size(); ++i) {
      const float a = scale * c[i];
      float* row = &out.w_c_h[i * nh];
      for (int j = 0; j < nh; ++j) row[j] += a * gh[j];
    }
  });
}

// w[i] += step * z[i], then z[i] *= decay, over n values.
inline void step_and_decay(float* __restrict w, float* __restrict z, std::size_t n, float step, float decay) {
  if (step != 0.0f) {
    for (std::size_t i = 0; i < n; ++i) w[i] += step * z[i];
  }
  for (std::size_t i = 0; i < n; ++i) z[i] *= decay;
}

void step_and_decay(std::vector<float>& w, std::vector<float>& z, float step, float decay) {
  step_and_decay(w.data(), z.data(), w.size(), step, decay);
}

// The age at which a live S row is cut: the least n with decay^n < kTraceCutoff (never for decay >= 1).
int cutoff_age(float decay) {
  if (decay <= 0.0f) return 1;
  if (decay >= 1.0f) return std::numeric_limits<int>::max();
  return static_cast<int>(std::ceil(std::log(kTraceCutoff) / std::log(static_cast<double>(decay))));
}

// The S->H part of apply_traces: only the live rows, each aged by one step and cut at its cutoff age.
void step_and_decay_rows(std::vector<float>& w, Traces& z, int hidden, float step, float decay) {
  with_paper_size(hidden, [&](auto nh) {
    const int max_age = cutoff_age(decay);
    std::size_t k = 0;
    while (k < z.live_rows.size()) {
      const int i = z.live_rows[k];
      float* zr = &z.w_s_h[static_cast<std::size_t>(i) * nh];
      step_and_decay(&w[static_cast<std::size_t>(i) * nh], zr, static_cast<std::size_t>(nh), step, decay);
      if (++z.row_age[i] >= max_age) {
        std::fill(zr, zr + nh, 0.0f);
        z.row_age[i] = -1;
        z.live_rows[k] = z.live_rows.back();  // rows are independent: their order changes no bit
        z.live_rows.pop_back();
      } else {
        ++k;
      }
    }
  });
}

}  // namespace

Traces make_traces(const SrnParams& p) {
  AUTOTELIC_ASSERT(p.value == 1);
  const auto n = [](int a) { return static_cast<std::size_t>(a); };
  Traces z;
  z.w_s_h.assign(n(p.state) * n(p.hidden), 0.0f);
  z.w_c_h.assign(n(p.context) * n(p.hidden), 0.0f);
  z.b_h.assign(n(p.hidden), 0.0f);
  z.w_h_mout.assign(n(p.hidden) * n(p.motor_out), 0.0f);
  z.b_mout.assign(n(p.motor_out), 0.0f);
  z.w_h_v.assign(n(p.hidden) * n(p.value), 0.0f);
  z.b_v.assign(n(p.value), 0.0f);
  z.row_age.assign(n(p.state), -1);
  z.live_rows.reserve(n(p.state));
  return z;
}

void clear_traces(Traces& z) {
  const std::size_t nh = z.b_h.size();
  for (int i : z.live_rows) {
    std::fill(z.w_s_h.begin() + i * nh, z.w_s_h.begin() + (i + 1) * nh, 0.0f);
    z.row_age[i] = -1;
  }
  z.live_rows.clear();
  for (std::vector<float>* t : {&z.w_c_h, &z.b_h, &z.w_h_mout, &z.b_mout, &z.w_h_v, &z.b_v})
    std::fill(t->begin(), t->end(), 0.0f);
}

float value_of(const Srn& net) {
  AUTOTELIC_ASSERT(net.params.value == 1);
  float v = net.w.b_v[0];
  for (int j = 0; j < net.params.hidden; ++j) v += net.w.w_h_v[j] * net.motor_hidden[j];
  return v;
}

// The kTau policy's steepness is crbp_alpha(tau): alpha_max at tau 0, where CRBP itself thresholds
// (docs/beyond.md: tau 0 is the steepest sigmoid, not a hard threshold, so the policy keeps a gradient).
void bit_probabilities(AcSampling sampling, const CrbpParams& crbp, double tau,
                       std::span<const float> motor_out, std::span<float> probs) {
  AUTOTELIC_ASSERT(probs.size() == motor_out.size());
  if (sampling == AcSampling::kUnit) {
    std::copy(motor_out.begin(), motor_out.end(), probs.begin());
    return;
  }
  const double alpha = crbp_alpha(crbp, tau);
  for (std::size_t k = 0; k < motor_out.size(); ++k) {
    probs[k] = static_cast<float>(1.0 / (1.0 + std::exp(-alpha * (motor_out[k] - 0.5))));
  }
}

void sample_bits(std::span<const float> probs, core::Rng& motor, std::span<float> bits) {
  AUTOTELIC_ASSERT(bits.size() == probs.size());
  for (std::size_t k = 0; k < probs.size(); ++k) bits[k] = motor.uniform() < probs[k] ? 1.0f : 0.0f;
}

double log_probability(std::span<const float> probs, std::span<const float> bits) {
  double sum = 0.0;
  for (std::size_t k = 0; k < probs.size(); ++k) {
    const double p = clamp_prob(probs[k]);
    sum += bits[k] > 0.5f ? std::log(p) : std::log(1.0 - p);
  }
  return sum;
}

double entropy(std::span<const float> probs) {
  double sum = 0.0;
  for (float pf : probs) {
    const double p = clamp_prob(pf);
    sum -= p * std::log(p) + (1.0 - p) * std::log(1.0 - p);
  }
  return sum;
}

void log_probability_gradient(AcSampling sampling, const CrbpParams& crbp, double tau,
                              std::span<const float> motor_out, std::span<const float> probs,
                              std::span<const float> bits, std::span<float> grad) {
  AUTOTELIC_ASSERT(grad.size() == motor_out.size() && probs.size() == motor_out.size());
  // ln pi = sum_k m_k ln p_k + (1 - m_k) ln(1 - p_k), so d ln pi / d p_k = (m_k - p_k) / (p_k (1 - p_k)).
  // kUnit: p = o = sigmoid(net), dp/dnet = p (1 - p), so the gradient is m - o [Williams 1992].
  // kTau: p = sigmoid(alpha (o - 0.5)), dp/do = alpha p (1 - p), do/dnet = o (1 - o).
  const float alpha = sampling == AcSampling::kTau ? static_cast<float>(crbp_alpha(crbp, tau)) : 1.0f;
  for (std::size_t k = 0; k < grad.size(); ++k) {
    const float o = motor_out[k];
    grad[k] = sampling == AcSampling::kUnit ? bits[k] - o : alpha * (bits[k] - probs[k]) * (o * (1.0f - o));
  }
}

void entropy_gradient(AcSampling sampling, const CrbpParams& crbp, double tau,
                      std::span<const float> motor_out, std::span<const float> probs, std::span<float> grad) {
  AUTOTELIC_ASSERT(grad.size() == motor_out.size() && probs.size() == motor_out.size());
  // dH/dp = ln((1 - p) / p); dp/dnet as in log_probability_gradient.
  const double alpha = sampling == AcSampling::kTau ? crbp_alpha(crbp, tau) : 1.0;
  for (std::size_t k = 0; k < grad.size(); ++k) {
    const double p = clamp_prob(probs[k]);
    const double o = motor_out[k];
    const double dp_dnet =
        sampling == AcSampling::kUnit ? p * (1.0 - p) : alpha * p * (1.0 - p) * o * (1.0 - o);
    grad[k] = static_cast<float>(std::log((1.0 - p) / p) * dp_dnet);
  }
}

AUTOTELIC_KERNEL void add_motor_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                                         std::span<const float> unit_grad, Traces& z) {
  add_motor_gradient_to(net, s, c, unit_grad, 1.0f, z);
}

AUTOTELIC_KERNEL void add_policy_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                                          std::span<const float> unit_grad, float value_grad,
                                          SrnTensors& grad) {
  AUTOTELIC_ASSERT(net.params.value == 1);
  add_motor_gradient_to(net, s, c, unit_grad, 1.0f, grad, value_grad);
}

void add_value_gradient(const Srn& net, Traces& z) {
  for (int j = 0; j < net.params.hidden; ++j) z.w_h_v[j] += net.motor_hidden[j];
  z.b_v[0] += 1.0f;
}

void ascend_motor_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                           std::span<const float> unit_grad, float eta) {
  add_motor_gradient_to(net, s, c, unit_grad, eta, net.w);
  ++net.weight_version;
}

AUTOTELIC_KERNEL void apply_traces(Srn& net, Traces& z, float actor_step, float critic_step, float decay) {
  step_and_decay_rows(net.w.w_s_h, z, net.params.hidden, actor_step, decay);
  for_each_pair(
      net.w, z,
      [&](std::vector<float>& w, std::vector<float>& t) { step_and_decay(w, t, actor_step, decay); },
      [&](std::vector<float>& w, std::vector<float>& t) { step_and_decay(w, t, critic_step, decay); });
  if (actor_step != 0.0f || critic_step != 0.0f) ++net.weight_version;
}

void save_actor_critic(const Traces& z, const RewardScale& scale, core::ByteWriter& out) {
  for (const std::vector<float>* t : {&z.w_s_h, &z.w_c_h, &z.b_h, &z.w_h_mout, &z.b_mout, &z.w_h_v, &z.b_v})
    out.put_floats(*t);
  for (int age : z.row_age) out.put<std::int32_t>(age);
  out.put(scale.count);
  out.put(scale.mean);
  out.put(scale.variance);
}

std::string restore_actor_critic(Traces& z, RewardScale& scale, core::ByteReader& in) {
  for (std::vector<float>* t : {&z.w_s_h, &z.w_c_h, &z.b_h, &z.w_h_mout, &z.b_mout, &z.w_h_v, &z.b_v}) {
    if (!in.get_floats(*t)) return "truncated actor-critic traces";
  }
  for (const std::vector<float>* t : {&z.w_s_h, &z.w_c_h, &z.b_h, &z.w_h_mout, &z.b_mout, &z.w_h_v, &z.b_v}) {
    for (float v : *t) {
      if (!std::isfinite(v)) return "non-finite actor-critic trace";
    }
  }
  z.live_rows.clear();
  const std::size_t nh = z.b_h.size();
  for (std::size_t i = 0; i < z.row_age.size(); ++i) {
    std::int32_t age = 0;
    if (!in.get(age)) return "truncated actor-critic trace ages";
    if (age < -1) return "bad actor-critic trace age";
    z.row_age[i] = age;
    if (age >= 0) {
      z.live_rows.push_back(static_cast<int>(i));
    } else if (std::any_of(z.w_s_h.begin() + i * nh, z.w_s_h.begin() + (i + 1) * nh,
                           [](float v) { return v != 0.0f; })) {
      return "actor-critic trace row " + std::to_string(i) + " is not live but not zero";  // a leg start
    }                                                                                      // would keep it
  }
  RewardScale s;
  if (!in.get(s.count) || !in.get(s.mean) || !in.get(s.variance))
    return "truncated actor-critic reward scale";
  if (s.count < 0 || !std::isfinite(s.mean) || !(s.variance >= 0.0) || !std::isfinite(s.variance))
    return "bad actor-critic reward scale";
  scale = s;
  return "";
}

}  // namespace autotelic::learn
