#pragma once
// "rnd" (docs/how-to/signals.md; the scalar route): random network distillation (Burda et al. 2018). A fixed
// random target network and a trained predictor (learn/rnd_net.hpp) see the normalised image; interest_t is
// the predictor's mean squared miss, which falls on images seen often and stays high on unfamiliar ones.
// The first signal.rnd_warmup_steps steps only gather the normaliser's statistics and give r = 0;
// afterwards the predictor takes one SGD step per step, and reinforcement comparison turns the interest
// into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/rnd_net.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// rnd's constants. Defaults from docs/beyond.md.
struct RndSignalParams {
  RndParams net;            ///< 400 -> 32 sigmoid -> 16 linear, SGD rate 0.01, clip 5
  int warmup_steps = 1000;  ///< steps that only gather the normaliser's statistics (r = 0)
};

/// rnd's config keys (`signal.rnd_*`); its inputs follow from the network's state bank.
template <class V>
void visit_keys(RndSignalParams& p, core::Keys<V>& v) {
  v.key("signal.rnd_rate", p.net.rate, "rnd: the predictor's SGD rate", core::closed(0, 10));
  v.key("signal.rnd_warmup_steps", p.warmup_steps,
        "rnd: first steps that only gather the image statistics (r = 0)", core::closed(0, 100000000));
  v.key("signal.rnd_hidden", p.net.hidden, "rnd: hidden units of the target and the predictor",
        core::closed(1, 4096));
  v.key("signal.rnd_outputs", p.net.outputs, "rnd: outputs of the target and the predictor",
        core::closed(1, 4096));
  v.key("signal.rnd_clip", p.net.clip, "rnd: the normalised image is clipped to [-clip, clip]",
        core::closed(0, 1000));
}

/// The networks start from run seed `seed`'s signal stream (core::Stream::kSignal).
std::unique_ptr<Signal> make_rnd_signal(const CentroidParams& centroid, const RndSignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
