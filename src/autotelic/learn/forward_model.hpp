#pragma once
// The pieces of the paper's forward model that every owner of an SRN's prediction pass shares: the learner
// (agent/learner.cpp, steps 2, 6 and 8) and the curiosity module beside an env (learn/curiosity.hpp). With
// several senses (docs/how-to/senses.md) the network predicts P, S's predicted banks; what is compared with
// P and what step 6 trains toward is S in P's layout.

#include <span>

#include "autotelic/core/bank.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::learn {

/// S in P's layout: `s` itself when `gathered` is empty (every bank is predicted, the paper's camera), else
/// S's predicted banks copied into `gathered` (layout.p_size values) and that span. Never allocates.
std::span<const float> in_prediction_layout(const core::BankLayout& layout, std::span<const float> s,
                                            std::span<float> gathered);

/// E = S - P, cell by cell (`error` the size of `p`): what the `error` sense shows one step later.
void prediction_error_map(std::span<const float> s, std::span<const float> p, std::span<float> error);

/// Step 6: the prediction pass of M_(t-1) (its input `min`), S_(t-1) and C_(t-1) toward S_t (`target`, P's
/// layout) at rate `eta` (Mout disabled), then C_t = that pass's hidden pattern, written into `c_next` (which
/// may be `c_prev`).
void train_prediction(Srn& net, std::span<const float> min, std::span<const float> s_prev,
                      std::span<const float> c_prev, std::span<const float> target, float eta,
                      std::span<float> c_next);

}  // namespace autotelic::learn
