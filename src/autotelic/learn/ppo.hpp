#pragma once
// PPO's pieces (docs/how-to/learners.md) [Schulman et al. 2017, clipped surrogate; GAE: Schulman et al.
// 2016; CleanRL's ppo.py for the details]: the rollout of the robot's own stream, generalised advantage
// estimation without terminations (the world goes on), the clipped surrogate of one sample, categorical
// heads, gradient-norm clipping and Adam. agent/ppo.cpp puts them together on the SRN or on two MLPs.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// Which network the policy and the value are.
enum class PpoPolicy {
  kSrn,  ///< "srn": the paper's network with the actor-critic's heads (Bernoulli Mout units, the value unit)
  kMlp,  ///< "mlp": separate actor and critic MLPs beside the SRN, a categorical head per motor group
};
inline constexpr core::Named<PpoPolicy> kPpoPolicyNames[] = {{PpoPolicy::kSrn, "srn"},
                                                             {PpoPolicy::kMlp, "mlp"}};
constexpr std::span<const core::Named<PpoPolicy>> choices(PpoPolicy) { return kPpoPolicyNames; }

/// PPO's constants (the config's `ppo.*` keys). Defaults: CleanRL's values but for actions held 4 steps and
/// rollouts of 256 draws, the one point of the search on the two sanity gates (docs/beyond.md) that passed
/// both; held fixed.
struct PpoParams {
  /// "mlp": the srn policy fails both gates (docs/beyond.md)
  PpoPolicy policy = PpoPolicy::kMlp;
  int rollout_steps = 256;     ///< transitions (draws) per rollout; an update after each
  int epochs = 4;              ///< passes over the rollout per update
  int minibatches = 4;         ///< shuffled minibatches per pass (they divide rollout_steps)
  double lr = 2.5e-4;          ///< Adam's rate (0: the motor-learning-off control)
  double clip = 0.2;           ///< the ratio's clip
  double gamma = 0.99;         ///< discount of the return
  double lambda = 0.95;        ///< GAE's lambda
  double vf_coef = 0.5;        ///< weight of the value loss
  double ent_coef = 0.01;      ///< weight of the entropy bonus
  double max_grad_norm = 0.5;  ///< the global gradient norm is clipped to this
  int hidden = 64;             ///< the mlp policy's units per layer
  int action_repeat = 4;       ///< steps each drawn action is held (1: a draw every step)
  double reward_rate = 0.001;  ///< rate of the running spread of the discounted return (reward scaling)
};

/// Adam's constants [Kingma & Ba 2015]; eps as CleanRL's (1e-5).
struct AdamParams {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-5;
};

/// Adam's moments over a list of tensors taken in one fixed order, and its step count.
struct Adam {
  std::vector<float> m, v;
  std::int64_t steps = 0;
};

/// A tensor and its gradient, as the optimiser sees them.
struct TensorAndGrad {
  std::span<float> value;
  std::span<float> grad;
};

/// Zero moments for tensors of `size` values in all.
Adam make_adam(std::size_t size);

/// Sets every gradient to 0.
void zero_gradients(std::span<const TensorAndGrad> tensors);

/// The global gradient norm sqrt(sum of g^2), summed in double in order.
double gradient_norm(std::span<const TensorAndGrad> tensors);

/// Scales the gradients so that their global norm is at most max_norm: by max_norm / (norm + 1e-6) when
/// norm > max_norm (torch's clip_grad_norm_). Returns the norm before clipping.
double clip_gradients(std::span<const TensorAndGrad> tensors, double max_norm);

/// One Adam step on every tensor (in list order, the moments in the same order): m = b1 m + (1 - b1) g,
/// v = b2 v + (1 - b2) g^2, w -= lr (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps), as torch's Adam.
void adam_step(std::span<const TensorAndGrad> tensors, Adam& adam, double lr, const AdamParams& params = {});

/// Generalised advantage estimates of one rollout without terminations: delta_k = r_k + gamma V_(k+1) - V_k
/// with V_n = next_value (the value of the state after the last transition), A_k = delta_k + gamma lambda
/// A_(k+1), in double from the end; returns_k = A_k + V_k.
void gae(std::span<const float> rewards, std::span<const float> values, double next_value, double gamma,
         double lambda, std::span<float> advantages, std::span<float> returns);

/// One sample's clipped surrogate: its loss -min(A r, A clip(r, 1 - c, 1 + c)) with r = exp(new - old),
/// the loss's derivative with respect to the new log-probability, and what PPO reports of it.
struct Surrogate {
  double loss = 0.0;
  double d_logp = 0.0;  ///< -A r where the unclipped term is the smaller (the min), else 0
  double ratio = 1.0;
  double approx_kl = 0.0;  ///< (r - 1) - ln r [Schulman's k3 estimator, CleanRL's approx_kl]
  bool clipped = false;    ///< |r - 1| > c
};
Surrogate clipped_surrogate(double new_logp, double old_logp, double advantage, double clip);

/// Softmax of `logits` into `probs` (in double, then float), max subtracted first.
void softmax(std::span<const float> logits, std::span<float> probs);

/// A category drawn from `probs`: the first k whose cumulative probability exceeds one uniform from `rng`
/// (the last with a nonzero probability if rounding leaves the sum below it).
int sample_category(std::span<const float> probs, core::Rng& rng);

/// ln probs[k], and the entropy -sum p ln p, with p floored at 1e-12 in the logs.
double log_category(std::span<const float> probs, int k);
double category_entropy(std::span<const float> probs);

/// The gradient at the logits of d_logp * ln p_k + d_entropy * H (softmax heads): d_logp ([i = k] - p_i)
/// - d_entropy p_i (ln p_i + H).
void category_gradient(std::span<const float> probs, int k, double d_logp, double d_entropy,
                       std::span<float> grad);

/// The rollout of the robot's stream: per transition its policy input x (S, and for the mlp Min), its
/// context C (the srn only), the action (Mout bits or category levels), its log-probability and value at
/// acting, and its reward once the next step has it; with the update's scratch, all sized once.
struct Rollout {
  int capacity = 0;
  int x_size = 0, c_size = 0, action_size = 0;
  int count = 0;                ///< transitions stored
  bool reward_pending = false;  ///< the last one still gathers its reward (the rewards of the steps it acts)
  std::vector<float> x, c, action, logp, value, reward;
  std::vector<float> advantage, ret;  ///< the update's GAE
  std::vector<int> order;             ///< the update's shuffled sample order
};

/// An empty rollout of `capacity` transitions of these sizes.
Rollout make_rollout(int capacity, int x_size, int c_size, int action_size);

/// Shuffles rollout.order into a permutation of 0..capacity-1 (Fisher-Yates, one uniform per swap from `rng`,
/// from the last position down), starting from the identity.
void shuffle_order(Rollout& rollout, core::Rng& rng);

/// Appends the rollout's stored transitions (count, pending flag, then each field's first count values).
void save_rollout(const Rollout& rollout, core::ByteWriter& out);

/// Restores what save_rollout wrote into a rollout of the same sizes; "" or what is wrong.
std::string restore_rollout(Rollout& rollout, core::ByteReader& in);

/// Appends Adam's moments and step count; restore_adam reads them back into moments of the same size.
void save_adam(const Adam& adam, core::ByteWriter& out);
std::string restore_adam(Adam& adam, core::ByteReader& in);

}  // namespace autotelic::learn
