#pragma once
// "ride" (docs/how-to/signals.md; the scalar route): rewarding impact-driven exploration (Raileanu &
// Rocktaschel 2020). The ICM encoder's features (learn/icm_net.hpp, trained as icm's) of S_(t-1) and S_t;
// interest_t = ||phi_t - phi_(t-1)|| / sqrt(n), n this trial's visits of phi_t's SimHash code (this one
// included; `signal.ride_bits` bits from a fixed Gaussian projection of the features, learn/features.hpp).
// A step that changes what the robot's action controls draws it, once per trial and place. The counts
// are emptied at every trial start (the episode is the trial, as the env's).

#include <cstdint>
#include <memory>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/icm_net.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// ride's constants. Defaults from docs/how-to/signals.md.
struct RideSignalParams {
  int bits = 16;  ///< the SimHash code's bits
};

/// ride's config keys (`signal.ride_*`); its ICM networks take the `signal.icm_*` keys.
template <class V>
void visit_keys(RideSignalParams& p, core::Keys<V>& v) {
  v.key("signal.ride_bits", p.bits, "ride: bits of the SimHash code of phi_t that the trial's visits count",
        core::closed(1, 24));
}

/// The networks, then the projection, start from run seed `seed`'s ride stream (core::Stream::kRide).
std::unique_ptr<Signal> make_ride_signal(const CentroidParams& centroid, const IcmParams& icm,
                                         const RideSignalParams& params, const ComparisonParams& comparison,
                                         std::uint64_t seed);

}  // namespace autotelic::learn
