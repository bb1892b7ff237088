#include "autotelic/learn/icm_net.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

std::size_t n(int a) { return static_cast<std::size_t>(a); }

}  // namespace

IcmNet make_icm(const IcmParams& params, core::Rng& init) {
  AUTOTELIC_ASSERT(params.inputs >= 1 && params.features >= 1 && params.hidden >= 1 && params.actions >= 2);
  IcmNet net;
  net.params = params;
  const int f = params.features, a = params.actions;
  net.encoder = make_mlp(params.inputs, params.hidden, f, 1.0, init);
  net.inverse = make_mlp(2 * f, params.hidden, a, 1.0, init);
  net.forward = make_mlp(f + a, params.hidden, f, 1.0, init);
  net.encoder_grad = zero_tensors_like(net.encoder);
  net.inverse_grad = zero_tensors_like(net.inverse);
  net.forward_grad = zero_tensors_like(net.forward);
  net.phi_prev.assign(n(f), 0.0f);
  net.phi.assign(n(f), 0.0f);
  net.prev_h1.assign(n(params.hidden), 0.0f);
  net.prev_h2.assign(n(params.hidden), 0.0f);
  net.inverse_in.assign(n(2 * f), 0.0f);
  net.forward_in.assign(n(f + a), 0.0f);
  net.probs.assign(n(a), 0.0f);
  net.d_logits.assign(n(a), 0.0f);
  net.d_forward.assign(n(f), 0.0f);
  net.d_inverse_in.assign(n(2 * f), 0.0f);
  return net;
}

void icm_encode(IcmNet& net, std::span<const float> x, std::span<float> phi) {
  AUTOTELIC_ASSERT(static_cast<int>(phi.size()) == net.params.features);
  mlp_forward(net.encoder, x);
  std::copy(net.encoder.y.begin(), net.encoder.y.end(), phi.begin());
}

IcmLosses icm_observe(IcmNet& net, std::span<const float> s_prev, int level, std::span<const float> s,
                      bool train) {
  const std::size_t f = n(net.params.features), a = n(net.params.actions);
  AUTOTELIC_ASSERT(level >= 0 && n(level) < a);
  IcmLosses losses;

  // Both ends of the transition through the encoder as it is; its activations are left on S_t.
  icm_encode(net, s_prev, net.phi_prev);
  std::copy(net.encoder.h1.begin(), net.encoder.h1.end(), net.prev_h1.begin());  // for its backward
  std::copy(net.encoder.h2.begin(), net.encoder.h2.end(), net.prev_h2.begin());
  icm_encode(net, s, net.phi);

  // The inverse model: softmax cross-entropy of the level, in double from the logits (log-sum-exp).
  std::copy(net.phi_prev.begin(), net.phi_prev.end(), net.inverse_in.begin());
  std::copy(net.phi.begin(), net.phi.end(), net.inverse_in.begin() + static_cast<std::ptrdiff_t>(f));
  mlp_forward(net.inverse, net.inverse_in);
  const std::vector<float>& logits = net.inverse.y;
  std::size_t top = 0;
  for (std::size_t k = 1; k < a; ++k) {
    if (logits[k] > logits[top]) top = k;
  }
  losses.predicted = static_cast<int>(top);
  const double m = logits[top];
  double sum = 0.0;
  for (std::size_t k = 0; k < a; ++k) sum += std::exp(static_cast<double>(logits[k]) - m);
  for (std::size_t k = 0; k < a; ++k) {
    net.probs[k] = static_cast<float>(std::exp(static_cast<double>(logits[k]) - m) / sum);
  }
  losses.inverse = m + std::log(sum) - static_cast<double>(logits[n(level)]);

  // The forward model on phi_(t-1) and the level one-hot, against phi_t.
  std::copy(net.phi_prev.begin(), net.phi_prev.end(), net.forward_in.begin());
  std::fill(net.forward_in.begin() + static_cast<std::ptrdiff_t>(f), net.forward_in.end(), 0.0f);
  net.forward_in[f + n(level)] = 1.0f;
  mlp_forward(net.forward, net.forward_in);
  double sq = 0.0;
  for (std::size_t i = 0; i < f; ++i) {
    const double d = static_cast<double>(net.forward.y[i]) - static_cast<double>(net.phi[i]);
    sq += d * d;
  }
  losses.forward = sq / static_cast<double>(f);
  if (!train) return losses;

  // Gradients, every one from the weights as they are, then one SGD step of each network.
  // (1 - beta) L_inverse: dL/dlogit_k = (1 - beta) (p_k - [k = level]), through the inverse model into
  // both of its inputs, and from there into the encoder, once per end of the transition.
  const float w_inverse = static_cast<float>(1.0 - net.params.beta);
  for (std::size_t k = 0; k < a; ++k) {
    net.d_logits[k] = w_inverse * (net.probs[k] - (k == n(level) ? 1.0f : 0.0f));
  }
  mlp_backward(net.inverse, net.inverse_in, net.d_logits, net.inverse_grad);
  mlp_input_gradient(net.inverse, net.d_inverse_in);
  const std::span<const float> d_in(net.d_inverse_in);
  // The encoder's last pass was on S_t: its backward first, then S_(t-1)'s on that pass's activations.
  mlp_backward(net.encoder, s, d_in.subspan(f, f), net.encoder_grad);
  std::copy(net.prev_h1.begin(), net.prev_h1.end(), net.encoder.h1.begin());
  std::copy(net.prev_h2.begin(), net.prev_h2.end(), net.encoder.h2.begin());
  mlp_backward(net.encoder, s_prev, d_in.subspan(0, f), net.encoder_grad);

  // beta L_forward with phi_t a constant: dL/df_i = beta (2 / F) (f_i - phi_i); the forward model alone.
  const float w_forward = static_cast<float>(net.params.beta * 2.0 / static_cast<double>(f));
  for (std::size_t i = 0; i < f; ++i) net.d_forward[i] = w_forward * (net.forward.y[i] - net.phi[i]);
  mlp_backward(net.forward, net.forward_in, net.d_forward, net.forward_grad);

  mlp_sgd_step(net.encoder, net.encoder_grad, net.params.rate, s, s_prev);
  mlp_sgd_step(net.inverse, net.inverse_grad, net.params.rate);
  mlp_sgd_step(net.forward, net.forward_grad, net.params.rate);
  return losses;
}

void save_icm(const IcmNet& net, core::ByteWriter& out) {
  out.put<std::int32_t>(net.params.inputs);
  out.put<std::int32_t>(net.params.features);
  out.put<std::int32_t>(net.params.hidden);
  out.put<std::int32_t>(net.params.actions);
  save_mlp(net.encoder, out);
  save_mlp(net.inverse, out);
  save_mlp(net.forward, out);
}

std::string restore_icm(IcmNet& net, core::ByteReader& in) {
  std::int32_t sizes[4] = {};
  for (std::int32_t& v : sizes) {
    if (!in.get(v)) return "truncated icm sizes";
  }
  if (sizes[0] != net.params.inputs || sizes[1] != net.params.features || sizes[2] != net.params.hidden ||
      sizes[3] != net.params.actions) {
    return "icm networks of other sizes";
  }
  // Into copies, so that a failure in the second or third network leaves the first as it was.
  Mlp encoder = net.encoder, inverse = net.inverse, forward = net.forward;
  if (std::string e = restore_mlp(encoder, in); !e.empty()) return "icm encoder: " + e;
  if (std::string e = restore_mlp(inverse, in); !e.empty()) return "icm inverse model: " + e;
  if (std::string e = restore_mlp(forward, in); !e.empty()) return "icm forward model: " + e;
  net.encoder = std::move(encoder);
  net.inverse = std::move(inverse);
  net.forward = std::move(forward);
  return "";
}

}  // namespace autotelic::learn
