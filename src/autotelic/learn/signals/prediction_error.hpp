#pragma once
// "prediction-error" (docs/how-to/signals.md; the scalar route): novelty seeking with the SRN as the forward
// model of Pathak et al.'s ICM. interest_t = sum over pixels of (S_t - P_(t-1))^2, turned into r by
// reinforcement comparison and tau by the boredom rule. The baseline a noisy TV is known to trap.

#include <memory>

#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

std::unique_ptr<Signal> make_prediction_error(const CentroidParams& centroid, const ComparisonParams& params);

/// sum over cells of (s[i] - p[i])^2 in double, in a fixed order (8 lanes, then pairwise): the learner's
/// tss and prediction-error's interest.
double squared_error(std::span<const float> s, std::span<const float> p);

/// prediction-error's interest: squared_error over P with one predicted bank (the paper's camera); with
/// several, each bank's squared error over its cell count times its weight, summed (docs/how-to/senses.md).
double fused_squared_error(const SignalInput& in);

}  // namespace autotelic::learn
