#pragma once
// "disagreement" (docs/how-to/signals.md; the scalar route): self-supervised exploration via disagreement
// (Pathak et al. 2019). Fixed random features phi (learn/mlp.hpp's Mlp, never trained: the camera image ->
// 32 values) and an ensemble of signal.disagreement_models forward models, each an Mlp from phi(S_(t-1)) and
// the one-hot motor level of M_(t-1) (9 values) through two tanh layers of signal.disagreement_hidden units
// to a prediction of phi(S_t). interest_t is the mean over features of the variance across the models of
// their predictions, taken before they learn: high where the models disagree (transitions seen rarely), low
// where they have all learnt the same answer, and not raised by what no model can predict (a noisy TV) once
// each has learnt its mean.
//
// Each model learns on its own bootstrap of the steps: on each step, each model takes, with probability 1/2
// (one uniform draw from the signal's stream per model per step, in model order), one SGD step (rate
// signal.disagreement_rate) on the half squared error of its prediction. Reinforcement comparison turns the
// interest into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>
#include <span>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// disagreement's constants. Ensemble of 5 as Pathak et al. 2019.
struct DisagreementSignalParams {
  int inputs = 400;  ///< the image's cells (not a key: the config sets it from camera.width x camera.height)
  int models = 5;    ///< forward models in the ensemble
  int hidden = 32;   ///< each model's hidden units per layer
  float rate = 0.01f;  ///< each model's SGD step
};

/// The fixed features phi: make_mlp(inputs, kDisagreementEncoderHidden, kDisagreementFeatures, 1.0) on the
/// disagreement stream; each model then make_mlp(kDisagreementFeatures + 9, hidden, kDisagreementFeatures,
/// 1.0), in model order.
inline constexpr int kDisagreementFeatures = 32;
inline constexpr int kDisagreementEncoderHidden = 32;

/// disagreement's config keys (`signal.disagreement_*`).
template <class V>
void visit_keys(DisagreementSignalParams& p, core::Keys<V>& v) {
  v.key("signal.disagreement_models", p.models, "disagreement: forward models in the ensemble",
        core::closed(2, 64));
  v.key("signal.disagreement_hidden", p.hidden, "disagreement: hidden units per layer of each forward model",
        core::closed(1, 4096));
  v.key("signal.disagreement_rate", p.rate, "disagreement: each forward model's SGD rate",
        core::closed(0, 10));
}

/// disagreement's interest: the mean over the `features` values of the population variance across the
/// `models` predictions in `predictions` (models x features, row-major), sums in double in increasing order.
double ensemble_variance(std::span<const float> predictions, int models, int features);

/// The features, the models and the bootstrap draws come from run seed `seed`'s disagreement stream
/// (core::Stream::kDisagreement), in that order.
std::unique_ptr<Signal> make_disagreement_signal(const CentroidParams& centroid,
                                                 const DisagreementSignalParams& params,
                                                 const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
