#include "autotelic/learn/crbp.hpp"

#include <cmath>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {

double crbp_alpha(const CrbpParams& params, double tau) {
  AUTOTELIC_ASSERT(tau >= 0.0 && tau <= 100.0);
  return params.alpha_max * (1.0 - tau / 100.0);
}

double crbp_bit_probability(const CrbpParams& params, double tau, double x) {
  // At tau = 0 the paper's translation is deterministic (docs/model.md, CRBP with temperature).
  if (tau == 0.0) return x > 0.5 ? 1.0 : 0.0;
  const double alpha = crbp_alpha(params, tau);
  // A fair coin at alpha 0 (tau 100, the step after a perfect prediction): exp(+-0) is exactly 1, so this
  // is the formula's own value, without the call.
  if (alpha == 0.0) return 0.5;
  return 1.0 / (1.0 + std::exp(-alpha * (x - 0.5)));
}

void crbp_binarise(const CrbpParams& params, std::span<const float> activations, double tau, core::Rng& motor,
                   std::span<float> bits) {
  AUTOTELIC_ASSERT(bits.size() == activations.size());
  // Step 7: one uniform per bit, in bit order, so the motor stream advances by exactly the bank size.
  for (std::size_t i = 0; i < activations.size(); ++i) {
    const double x = activations[i];
    const bool one = tau == 0.0 ? x > 0.5 : motor.uniform() < crbp_bit_probability(params, tau, x);
    bits[i] = one ? 1.0f : 0.0f;
  }
}

void crbp_target(std::span<const float> action, int r, std::span<float> target) {
  AUTOTELIC_ASSERT(r != 0);
  AUTOTELIC_ASSERT(target.size() == action.size());
  // Step 4: reward trains toward M_(t-1), punishment toward its complement (Ackley & Littman's CRBP).
  for (std::size_t i = 0; i < action.size(); ++i) target[i] = r > 0 ? action[i] : 1.0f - action[i];
}

}  // namespace autotelic::learn
