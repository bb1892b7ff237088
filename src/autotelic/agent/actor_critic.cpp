// The actor-critic's step (docs/how-to/learners.md; Sutton & Barto 2018, section 13.5): the paper's steps 1-2
// and 6-8 on the same SRN, with steps 3-5 replaced by a TD(lambda) actor-critic. One call per line.
//
// Order at time t, S_t given:
//   steps 2-3   the signal: r, tau and the interest of S_t (compare_step)
//   step 6      prediction backprop on every step (CRBP's skip at r = 0 is its own); C_t its hidden pattern
//   step 7      the motor pass on S_t, C_t: pi's Mout activations and V(S_t, C_t)
//   TD          delta_t = R_t + gamma V(S_t, C_t) - V(S_(t-1), C_(t-1)); every weight of the actor and the
//               critic steps along delta_t times its trace, the traces fall by gamma lambda, and the motor
//               pass runs again on the new weights (the policy and the value at S_t that the next step uses)
//   act         M_t drawn from pi; the traces gain d ln pi(M_t | S_t, C_t) and dV(S_t, C_t)
//   step 8      P_t (predict_step); then the entropy bonus, if any, steps the weights along dH(pi)
// The gradient of ln pi at S_t is taken on the weights M_t was drawn with; step 6 of t + 1 changes the
// shared S->H and C->H weights before delta_(t+1) arrives, as the paper's steps 5 and 6 share them.

#include "autotelic/agent/actor_critic.hpp"

#include <array>
#include <memory>

#include "autotelic/agent/learners.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {
namespace {

// R_t: a map-route signal's r; a scalar-route signal's interest, over its running spread (ac.reward_norm);
// a mix's weighted sum of its parts' rewards, each made by this same rule (learn/signals/mix.hpp).
double reward(const Learner& l, ActorCriticMemory& m, const learn::Feedback& fb) {
  const learn::Route route = m.mixed_reward    ? learn::Route::kMixed
                             : m.scalar_reward ? learn::Route::kScalar
                                               : learn::Route::kMap;
  return learn::signal_reward(route, fb, learn::scaling_of(l.params.ac.reward_norm),
                              {.rate = l.params.ac.reward_rate}, m.reward_scale);
}

// The TD error of the step, and the weights' update along it (TD(lambda) with traces).
double td_update(Learner& l, ActorCriticMemory& m, std::span<const float> s, double r) {
  const learn::ActorCriticParams& ac = l.params.ac;
  const double delta = r + ac.gamma * learn::value_of(l.net) - m.value_prev;
  if (!l.params.enabled) return delta;
  learn::apply_traces(l.net, m.traces, static_cast<float>(ac.eta_actor * delta),
                      static_cast<float>(ac.eta_critic * delta), static_cast<float>(ac.gamma * ac.lambda));
  learn::motor_forward(l.net, s, l.c);  // pi and V at S_t on the new weights
  return delta;
}

// The traces gain the gradients at S_t, C_t of ln pi(M_t) (the actor's; none when it does not learn) and of
// V.
void extend_traces(Learner& l, ActorCriticMemory& m, std::span<const float> s, double tau) {
  const learn::ActorCriticParams& ac = l.params.ac;
  if (ac.eta_actor != 0.0f) {
    learn::log_probability_gradient(ac.sampling, l.crbp, tau, l.net.motor_out, m.probs, l.m, m.unit_grad);
    learn::add_motor_gradient(l.net, s, l.c, m.unit_grad, m.traces);
  }
  learn::add_value_gradient(l.net, m.traces);
}

// The entropy bonus at S_t: a step of eta_actor * entropy along dH(pi), no trace.
void entropy_bonus(Learner& l, ActorCriticMemory& m, std::span<const float> s, double tau) {
  const learn::ActorCriticParams& ac = l.params.ac;
  learn::entropy_gradient(ac.sampling, l.crbp, tau, l.net.motor_out, m.probs, m.unit_grad);
  learn::ascend_motor_gradient(l.net, s, l.c, m.unit_grad, static_cast<float>(ac.eta_actor * ac.entropy));
}

int actor_critic_step(Learner& l, ActorCriticMemory& m, const Percept& in, StepInfo& info) {
  const std::span<const float> s = in.s;
  const learn::ActorCriticParams& ac = l.params.ac;
  const learn::Feedback fb = compare_step(l, in, info);  // steps 2 and 3: the signal
  context_step(l);                                       // step 6 and C_t
  learn::motor_forward(l.net, s, l.c);                   // step 7: pi and V at S_t, C_t
  if (l.has_previous) {
    info.td_error = td_update(l, m, s, reward(l, m, fb));  // delta_t and the actor's and critic's update
    info.has_td_error = true;
  }
  m.value_prev = learn::value_of(l.net);
  info.has_value = true;
  info.value = m.value_prev;
  learn::bit_probabilities(ac.sampling, l.crbp, fb.tau, l.net.motor_out, m.probs);
  learn::sample_bits(m.probs, l.motor, l.m);  // M_t drawn from pi(. | S_t, C_t)
  if (l.params.enabled) extend_traces(l, m, s, fb.tau);
  const int level = predict_step(l, s, info);  // step 8
  if (l.params.enabled && ac.entropy > 0.0 && ac.eta_actor != 0.0f) entropy_bonus(l, m, s, fb.tau);
  return level;
}

// The actor-critic's state: its memory, cleared of its traces at each leg start, and its checkpoint part
// (the traces and the reward scale, after the signal's).
class ActorCriticState final : public LearnerState {
 public:
  explicit ActorCriticState(const Learner& l) {
    memory.scalar_reward = l.signal->route() == learn::Route::kScalar;
    memory.mixed_reward = l.signal->route() == learn::Route::kMixed;
    memory.traces = learn::make_traces(l.net.params);
    memory.probs.assign(static_cast<std::size_t>(l.net.params.motor_out), 0.0f);
    memory.unit_grad.assign(static_cast<std::size_t>(l.net.params.motor_out), 0.0f);
  }
  int step(Learner& l, const Percept& in, StepInfo& info) override {
    return actor_critic_step(l, memory, in, info);
  }
  void begin_leg(Learner&) override { learn::clear_traces(memory.traces); }  // per leg
  void save(core::ByteWriter& out) const override {
    learn::save_actor_critic(memory.traces, memory.reward_scale, out);
  }
  std::string restore(core::ByteReader& in) override {
    return learn::restore_actor_critic(memory.traces, memory.reward_scale, in);
  }

  ActorCriticMemory memory;
};

// The `ac.*` keys.
void visit_actor_critic_keys(LearningParams& learning, core::KeyVisitor& v) {
  using core::closed_range;
  learn::ActorCriticParams& ac = learning.ac;
  v.key("ac.gamma", ac.gamma, "actor-critic: discount of the return (below 1: legs never end the task)",
        core::open_high_range(0, 1));
  v.key("ac.lambda", ac.lambda, "actor-critic: trace decay (the traces fall by gamma x lambda per step)",
        closed_range(0, 1));
  v.key("ac.eta_actor", ac.eta_actor, "actor-critic: the actor's rate (0: the motor-learning-off control)",
        closed_range(0, 10));
  v.key("ac.eta_critic", ac.eta_critic, "actor-critic: the critic's rate", closed_range(0, 10));
  v.key("ac.entropy", ac.entropy, "actor-critic: weight of the policy's entropy bonus (0: none)",
        closed_range(0, 100));
  v.choice("ac.reward_norm", ac.reward_norm,
           std::string("actor-critic, scalar-route signals: the reward is the interest over its running ") +
               "standard deviation (\"std\") or the interest (\"none\")");
  v.key("ac.reward_rate", ac.reward_rate, "actor-critic: rate of the interest's running mean and variance",
        core::open_low_range(0, 1));
  v.choice(
      "ac.sampling", ac.sampling,
      std::string("actor-critic: a bit is 1 with probability o (\"unit\") or CRBP's at the signal's tau ") +
          "(\"tau\"; tau 0 is the steepest sigmoid)");
}

}  // namespace

LearnerEntry actor_critic_learner() {
  LearnerEntry e;
  e.name = "actor-critic";
  e.summary = "TD(lambda) with traces, the ac.* keys";
  e.make = [](const Learner& l) -> std::unique_ptr<LearnerState> {
    return std::make_unique<ActorCriticState>(l);
  };
  e.keys = visit_actor_critic_keys;
  e.value_units = 1;  // the critic's V
  e.value_columns = true;
  return e;
}

const ActorCriticMemory* actor_critic_memory(const Learner& l) {
  const auto* state = dynamic_cast<const ActorCriticState*>(l.state.get());
  return state != nullptr ? &state->memory : nullptr;
}

}  // namespace autotelic::agent
