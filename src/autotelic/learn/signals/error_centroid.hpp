#pragma once
// Experiment 2's internal signal (docs/model.md, Reinforcement): the error map E_t = S_t - P_(t-1), its cells
// above signal.error_threshold weighed by 1 ("error-centroid") or by their error
// ("error-magnitude-centroid"), their centroid through the paper's rule.

#include <memory>

#include "autotelic/learn/signals/centroid_rule.hpp"

namespace autotelic::learn {

/// "error-centroid", or "error-magnitude-centroid" when `weighting` is kMagnitude.
std::unique_ptr<Signal> make_error_centroid(const CentroidParams& params, Weighting weighting);

}  // namespace autotelic::learn
