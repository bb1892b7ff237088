#include "autotelic/learn/signals/prediction_error.hpp"

namespace autotelic::learn {

// sum over P of (S_t - P_(t-1))^2 in a fixed order, the same on every ISA: 8 partial sums (lane l takes the
// cells i with i % 8 == l, in increasing i), then lane l += lane l + 4, l += l + 2, and lane 0 + lane 1 (as
// the SRN fixes its sums, learn/srn.hpp). Each term is exact in a double (a difference of two floats has at
// most 25 significant bits, its square at most 50); a single chain of 400 dependent additions would cost a
// tenth of the step. The order differs from a plain left-to-right sum only in the last bits of a double.
double squared_error(std::span<const float> s, std::span<const float> p) {
  constexpr std::size_t kLanes = 8;
  const std::size_t n = s.size();
  double lane[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double e = static_cast<double>(s[i + l]) - p[i + l];
      lane[l] += e * e;
    }
  }
  for (std::size_t l = 0; i < n; ++i, ++l) {
    const double e = static_cast<double>(s[i]) - p[i];
    lane[l] += e * e;
  }
  for (std::size_t l = 0; l < 4; ++l) lane[l] += lane[l + 4];
  for (std::size_t l = 0; l < 2; ++l) lane[l] += lane[l + 2];
  return lane[0] + lane[1];
}

double fused_squared_error(const SignalInput& in) {
  if (in.banks == nullptr || in.banks->predicted_count() <= 1) return squared_error(in.s, in.p_prev);
  // Several predicted banks (docs/how-to/senses.md): each bank's sum over its cell count, times its weight.
  double sum = 0.0;
  for (const core::Bank& b : in.banks->banks) {
    if (!b.predicted) continue;
    const auto at = static_cast<std::size_t>(b.p_offset), n = static_cast<std::size_t>(b.size());
    sum += b.weight * squared_error(in.s.subspan(at, n), in.p_prev.subspan(at, n)) / static_cast<double>(n);
  }
  return sum;
}

std::unique_ptr<Signal> make_prediction_error(const CentroidParams& centroid,
                                              const ComparisonParams& params) {
  // step 3: the size of E_t against the baseline
  return make_scalar_signal(
      "prediction-error", [](const SignalInput& in) { return fused_squared_error(in); },
      static_cast<float>(centroid.error_threshold), params);
}

}  // namespace autotelic::learn
