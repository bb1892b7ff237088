#pragma once
// "external-score" (docs/how-to/learners.md; the scalar route): interest_t = the paper's per-step score of
// the leg body, 1 - min(1, |bearing| / 60 degrees) when it is in view, else 0, handed in by the open step as
// SignalInput::external_score. Not a motivation but a teacher: the learners' sanity check, and the ceiling of
// what a learner can do on this task. Under CRBP it goes through reinforcement comparison and the boredom tau
// like every scalar signal; the actor-critic takes its interest as the reward.

#include <memory>

#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

std::unique_ptr<Signal> make_external_score(const CentroidParams& centroid, const ComparisonParams& params);

}  // namespace autotelic::learn
