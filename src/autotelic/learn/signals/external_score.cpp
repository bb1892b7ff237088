#include "autotelic/learn/signals/external_score.hpp"

namespace autotelic::learn {

std::unique_ptr<Signal> make_external_score(const CentroidParams& centroid, const ComparisonParams& params) {
  // step 3: the leg body's score of S_t against the baseline (E_t stays the map, for the boredom tau)
  return make_scalar_signal(
      "external-score", [](const SignalInput& in) { return in.external_score; },
      static_cast<float>(centroid.error_threshold), params);
}

}  // namespace autotelic::learn
