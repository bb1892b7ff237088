#pragma once
// The PPO learner (ppo.cpp; docs/how-to/learners.md): its own memory, beside the shared parts of Learner,
// and its registry entry (learners.hpp).

#include <vector>

#include "autotelic/agent/learner.hpp"
#include "autotelic/learn/mlp.hpp"
#include "autotelic/learn/ppo.hpp"
#include "autotelic/learn/reward.hpp"

namespace autotelic::agent {

/// What PPO keeps, sized when the learner is made.
struct PpoMemory {
  learn::Route route = learn::Route::kMap;  ///< how the signal's feedback becomes the reward
  learn::RewardScale reward_scale;          ///< the discounted return's running spread (scalar route)
  learn::Rollout rollout;                   ///< the transitions since the last update
  learn::Adam adam;                         ///< over the policy's tensors, in policy_tensors order
  int groups = 1;                           ///< motor groups: 1, or 2 on a mobile robot
  long long updates = 0;                    ///< updates in this process (for the tests' fault point)
  int hold = 0;                             ///< steps the last drawn action is still held (0 at a leg start)

  // ppo.policy = "srn": the gradient of the motor pass's tensors and the value unit's.
  learn::SrnTensors grad;
  // ppo.policy = "mlp": the actor (9 logits per group) and the critic (one value), with their gradients.
  learn::Mlp actor, critic;
  learn::MlpTensors actor_grad, critic_grad;

  std::vector<float> x;             ///< the policy's input at acting (mlp: S_t then Min)
  std::vector<float> probs;         ///< bit probabilities (srn) or each group's category probabilities (mlp)
  std::vector<float> unit_grad;     ///< the loss's gradient at Mout's net inputs (srn) or at the logits (mlp)
  std::vector<float> entropy_grad;  ///< the srn's dH/dnet at Mout
  std::vector<float> advantage;     ///< a minibatch's normalised advantages
};

/// The levels a group of categories is drawn over: 0..8.
inline constexpr int kPpoLevels = sim::kMotorBits + 1;

/// PPO's memory of `learner`, or nullptr when another learner trains it.
const PpoMemory* ppo_memory(const Learner& learner);
PpoMemory* ppo_memory(Learner& learner);

/// One sample's part of PPO's loss, and what the update reports of it.
struct PpoSampleTerms {
  double loss = 0.0;  ///< weight (clipped surrogate - ent_coef H + vf_coef 0.5 (V - G)^2)
  double approx_kl = 0.0;
  double entropy = 0.0;
  bool clipped = false;
};

/// The loss of rollout sample `k` (its stored input, action and log-probability; rollout.ret[k] its return
/// G) with advantage `advantage`, under the policy's current weights, times `weight`; its gradient is
/// added to the policy's gradients (PpoMemory's grad, or actor_grad and critic_grad). What an update sums
/// over a minibatch with weight 1 / its size.
PpoSampleTerms add_sample_gradient(Learner& learner, PpoMemory& memory, int k, double advantage,
                                   double weight);

}  // namespace autotelic::agent
