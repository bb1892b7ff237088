#pragma once
// The actor-critic learner (actor_critic.cpp; docs/how-to/learners.md): its own memory, beside the shared
// parts of Learner, and its registry entry (learners.hpp).

#include <vector>

#include "autotelic/agent/learner.hpp"
#include "autotelic/learn/actor_critic.hpp"

namespace autotelic::agent {

/// What the actor-critic keeps that CRBP does not, sized when the learner is made.
struct ActorCriticMemory {
  bool scalar_reward = false;       ///< the signal is on the scalar route: R_t is its (scaled) interest
  bool mixed_reward = false;        ///< the signal is a mix: R_t is its Feedback::reward
  learn::Traces traces;             ///< eligibility traces of the actor and the critic
  learn::RewardScale reward_scale;  ///< running spread of the interest (ac.reward_norm = "std")
  float value_prev = 0.0f;          ///< V(S_(t-1), C_(t-1)), after the update of step t-1
  std::vector<float> probs;         ///< the policy's bit probabilities at step 7
  std::vector<float> unit_grad;     ///< a gradient at Mout's net inputs (d ln pi, or d H)
};

/// The actor-critic's memory of `learner`, or nullptr when another learner trains it.
const ActorCriticMemory* actor_critic_memory(const Learner& learner);

}  // namespace autotelic::agent
