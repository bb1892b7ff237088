#pragma once
// "count" (docs/how-to/signals.md; the scalar route): count-based exploration through static hashing (Tang et
// al. 2017, #Exploration). A fixed random Gaussian projection turns the camera image S_t into a SimHash code
// of signal.count_bits bits (learn/features.hpp); interest_t = 1 / sqrt(n(code)), n the code's visits over
// the whole run (every leg), this visit included. A code seen for the first time gives 1, one seen four
// times 1/2. Reinforcement comparison turns the interest into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// count's constants.
struct CountSignalParams {
  int inputs = 400;  ///< the image's cells (not a key: the config sets it from camera.width x camera.height)
  int bits = 16;     ///< the SimHash code's length k: a table of 2^k counters
};

/// count's config keys (`signal.count_*`).
template <class V>
void visit_keys(CountSignalParams& p, core::Keys<V>& v) {
  v.key("signal.count_bits", p.bits,
        "count: bits of the image's SimHash code (a table of 2^bits visit counts: 4 bytes each, and 4 more "
        "reserved for the list of codes seen)",
        core::closed(1, 24));
}

/// count's interest for a code visited `n` (>= 1) times, this visit included: 1 / sqrt(n).
double count_interest(std::uint32_t n);

/// The projection is drawn from run seed `seed`'s count stream (core::Stream::kCount).
std::unique_ptr<Signal> make_count_signal(const CentroidParams& centroid, const CountSignalParams& params,
                                          const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
