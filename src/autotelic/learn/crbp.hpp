#pragma once
// Complementary Reinforcement Backpropagation with the paper's computational temperature tau.

#include <span>

#include "autotelic/core/keys.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// How Mout activations become motor bits (step 7).
struct CrbpParams {
  double alpha_max = 50.0;  ///< steepness at tau = 0+: alpha = alpha_max * (1 - tau / 100) [SPEC default]
};

/// CRBP's config key (`learning.alpha_max`).
template <class V>
void visit_keys(CrbpParams& p, core::Keys<V>& v) {
  v.key("learning.alpha_max", p.alpha_max, "CRBP steepness: alpha = alpha_max (1 - tau / 100)",
        core::closed(0, 1000));
}

/// The steepness alpha(tau) of the binarising sigmoid; 0 at tau = 100 (a fair coin).
double crbp_alpha(const CrbpParams& params, double tau);

/// Probability that an activation x becomes a 1 at temperature tau: for tau > 0
/// 1 / (1 + exp(-alpha(tau) * (x - 0.5))); at tau = 0 the deterministic rule, 1 if x > 0.5 else 0.
double crbp_bit_probability(const CrbpParams& params, double tau, double x);

/// Step 7: turns activations into bits (0.0f or 1.0f) in `bits`. At tau = 0 a bit is x > 0.5 and no
/// random number is drawn; otherwise each bit draws one uniform from `motor`.
void crbp_binarise(const CrbpParams& params, std::span<const float> activations, double tau, core::Rng& motor,
                   std::span<float> bits);

/// Step 4: the motor target, the action itself on reward (r > 0), its complement 1 - bit on punishment
/// (r < 0). Undefined for r == 0 (the step is skipped).
void crbp_target(std::span<const float> action, int r, std::span<float> target);

}  // namespace autotelic::learn
