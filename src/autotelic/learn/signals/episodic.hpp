#pragma once
// "episodic" (docs/how-to/signals.md; the scalar route): NGU's episodic novelty (Badia et al. 2020). The ICM
// encoder's features phi_t (learn/icm_net.hpp, trained as icm's) are compared with this trial's earlier
// ones: over the k nearest (squared distances d^2), the inverse kernel K = eps / (d^2 / d_m^2 + eps), d_m^2
// the running mean of every squared neighbour distance so far (over the whole run); interest_t =
// 1 / sqrt(sum of K + c). A view met often in the trial has near neighbours and a small interest; the memory
// is emptied at every trial start (the episode is the trial, as the env's: both legs of the moving decoy).
// Memory of `signal.episodic_memory` features, the oldest replaced when full.

#include <cstdint>
#include <memory>
#include <span>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/icm_net.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// episodic's constants. Defaults from docs/how-to/signals.md (NGU's k, eps and c).
struct EpisodicSignalParams {
  int k = 10;          ///< nearest neighbours
  double eps = 0.001;  ///< the kernel's eps
  double c = 0.001;    ///< the pseudo-count's constant
  int memory = 2000;   ///< features held per trial (one of the paper's world: about 360 steps, at most 2000)
};

/// episodic's config keys (`signal.episodic_*`); its ICM networks take the `signal.icm_*` keys.
template <class V>
void visit_keys(EpisodicSignalParams& p, core::Keys<V>& v) {
  v.key("signal.episodic_k", p.k, "episodic: nearest neighbours of phi_t in the trial's memory",
        core::closed(1, 1000));
  v.key("signal.episodic_eps", p.eps, "episodic: the inverse kernel's eps", core::open_low(0, 1));
  v.key("signal.episodic_c", p.c, "episodic: the constant under the square root", core::open_low(0, 1));
  v.key("signal.episodic_memory", p.memory, "episodic: features remembered per trial (the oldest replaced)",
        core::closed(1, 100000));
}

/// The interest from the `found` smallest squared distances `d2` and their running mean `mean_d2`:
/// 1 / sqrt(sum of eps / (d^2 / mean_d2 + eps) + c), d^2 / mean_d2 taken as 0 when mean_d2 is 0.
double episodic_interest(std::span<const float> d2, int found, double mean_d2, const EpisodicSignalParams& p);

/// The networks start from run seed `seed`'s episodic stream (core::Stream::kEpisodic).
std::unique_ptr<Signal> make_episodic_signal(const CentroidParams& centroid, const IcmParams& icm,
                                             const EpisodicSignalParams& params,
                                             const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
