#pragma once
// "icm" (docs/how-to/signals.md; the scalar route): the intrinsic curiosity module (Pathak et al. 2017).
// An encoder phi, an inverse model and a forward model (learn/icm_net.hpp) see each transition
// S_(t-1) --M_(t-1)'s level--> S_t; interest_t is the forward model's squared miss of phi(S_t) in feature
// space, measured before the networks take their SGD step on it. Because the encoder learns from the inverse
// model alone, what the robot's action cannot change (a noisy TV) tends to fall out of the features, and with
// it out of the interest. Reinforcement comparison turns the interest into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/icm_net.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// The ICM networks' constants (`signal.icm_*`), shared by every signal built on them (icm, e3b and the
/// others that read the trained features): each of those signals makes its own networks from them.
struct IcmSignalParams {
  IcmParams net;  ///< 400 -> 32 features, 32 hidden units per layer, SGD rate 0.01, beta 0.2
};

/// The ICM networks' config keys (`signal.icm_*`); their inputs follow from the camera image (the config sets
/// IcmParams::inputs), their classes are the turn group's 9 motor levels.
template <class V>
void visit_keys(IcmSignalParams& p, core::Keys<V>& v) {
  v.key("signal.icm_features", p.net.features,
        "icm networks (icm, e3b, ride, episodic): the encoder's feature units phi", core::closed(1, 4096));
  v.key("signal.icm_hidden", p.net.hidden, "icm networks: hidden units per layer of each of the three",
        core::closed(1, 4096));
  v.key("signal.icm_rate", p.net.rate, "icm networks: the SGD rate of all three", core::closed(0, 10));
  v.key("signal.icm_beta", p.net.beta,
        "icm networks: the loss (1 - beta) inverse + beta forward (the encoder learns the inverse part)",
        core::closed(0, 1));
}

/// The networks start from run seed `seed`'s icm stream (core::Stream::kIcm).
std::unique_ptr<Signal> make_icm_signal(const CentroidParams& centroid, const IcmSignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
