#pragma once
// "drives" (docs/how-to/drives.md; the scalar route, after Gadanho & Hallam 1998): the robot's well-being
// W_t = energy - pain - restlessness (weighted), handed in by the open step as SignalInput::wellbeing.
// interest_t = W_t - W_(t-1) (`drives.reward = "change"`, the default: the change Gadanho & Hallam
// reinforce) or W_t (`"level"`). Under CRBP it goes through reinforcement comparison and the boredom tau
// like every scalar signal; its map is E_t.
//
// A signal is asked from a leg's second step on, and W_(t-1) is what it saw at the step before. So after
// reset() (a leg start) the first step it is asked has no W_(t-1): with "change" its interest is 0 and it
// gives no reinforcement (r = 0; the baseline and spread are left alone, tau still follows its rule). From
// then on the interest is the change since the previous step it saw. "level" needs no previous step.

#include <memory>
#include <span>

#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// What the drives signal's interest is (`drives.reward`).
enum class DrivesReward {
  kChange,  ///< "change": W_t - W_(t-1)
  kLevel,   ///< "level": W_t
};
inline constexpr core::Named<DrivesReward> kDrivesRewardNames[] = {{DrivesReward::kChange, "change"},
                                                                   {DrivesReward::kLevel, "level"}};
constexpr std::span<const core::Named<DrivesReward>> choices(DrivesReward) { return kDrivesRewardNames; }

/// The drives signal's constants.
struct DrivesSignalParams {
  DrivesReward reward = DrivesReward::kChange;  ///< `drives.reward`
};

/// The drives signal's config key (`drives.reward`).
template <class V>
void visit_keys(DrivesSignalParams& p, core::Keys<V>& v) {
  v.key("drives.reward", p.reward,
        "the drives signal's interest: " + core::names_of(choices(p.reward)) +
            " (change: W_t - W_(t-1), what Gadanho & Hallam reinforce; level: W_t)");
}

std::unique_ptr<Signal> make_drives_signal(const CentroidParams& centroid, const DrivesSignalParams& params,
                                           const ComparisonParams& comparison);

}  // namespace autotelic::learn
