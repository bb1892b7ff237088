// PPO's step (docs/how-to/learners.md) [Schulman et al. 2017; GAE: Schulman et al. 2016; CleanRL's ppo.py
// for the details]: the paper's steps 1-2 and 6-8 on the same SRN, with steps 3-5 replaced by rollouts of
// the robot's own stream and clipped-surrogate updates. One call per line.
//
// Order at time t, S_t given:
//   steps 2-3   the signal: r, tau and the interest of S_t (compare_step)
//   step 6      prediction backprop on every step; C_t its hidden pattern (context_step)
//   reward      R_t, the reward of the transition stored at t - 1 (a map-route signal's r, a scalar one's
//               interest over the running spread of the discounted return, a mix's own)
//   update      when the rollout is full: GAE bootstrapped from V(S_t), then ppo.epochs passes over
//               ppo.minibatches shuffled minibatches, each one Adam step on the clipped surrogate, the value
//               loss and the entropy bonus, after a global gradient-norm clip
//   act         pi and V at S_t; M_t drawn (Bernoulli bits, or a category per motor group) and stored
//   step 8      P_t (predict_step)
// Legs and trials never end the task: nothing terminates, the advantages run across them. With
// ppo.action_repeat k > 1 a drawn action is held for k steps (a leg start draws anew): one transition per
// draw, its reward the sum of the held steps' rewards, and the update and act wait for the next draw.

#include "autotelic/agent/ppo.hpp"

#include <array>
#include <cmath>
#include <memory>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/check.hpp"
#include "autotelic/learn/actor_critic.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {
namespace {

using learn::PpoPolicy;

std::size_t n(int a) { return static_cast<std::size_t>(a); }

std::span<const float> row(const std::vector<float>& v, int k, int size) {
  return std::span<const float>(v).subspan(n(k) * n(size), n(size));
}
std::span<float> row(std::vector<float>& v, int k, int size) {
  return std::span<float>(v).subspan(n(k) * n(size), n(size));
}

// The policy's tensors with their gradients, in one fixed order (Adam's): the motor pass's and the value
// unit's (srn), or the actor's then the critic's (mlp). Made afresh for each use: the tensors may be
// replaced (adopt_network), and spans must not outlive them.
struct PolicyTensors {
  std::array<learn::TensorAndGrad, 12> list;
  int count = 0;
  std::span<const learn::TensorAndGrad> view() const { return {list.data(), n(count)}; }
  void add(std::vector<float>& value, std::vector<float>& grad) { list[n(count++)] = {value, grad}; }
};

PolicyTensors policy_tensors(Learner& l, PpoMemory& m) {
  PolicyTensors t;
  if (l.params.ppo.policy == PpoPolicy::kSrn) {
    learn::SrnTensors& w = l.net.w;
    learn::SrnTensors& g = m.grad;
    t.add(w.w_s_h, g.w_s_h);
    t.add(w.w_c_h, g.w_c_h);
    t.add(w.b_h, g.b_h);
    t.add(w.w_h_mout, g.w_h_mout);
    t.add(w.b_mout, g.b_mout);
    t.add(w.w_h_v, g.w_h_v);
    t.add(w.b_v, g.b_v);
  } else {
    for (auto [net, grad] : {std::pair{&m.actor, &m.actor_grad}, std::pair{&m.critic, &m.critic_grad}}) {
      t.add(net->w.w1, grad->w1);
      t.add(net->w.b1, grad->b1);
      t.add(net->w.w2, grad->w2);
      t.add(net->w.b2, grad->b2);
      t.add(net->w.w3, grad->w3);
      t.add(net->w.b3, grad->b3);
    }
  }
  return t;
}

std::size_t tensor_values(const PolicyTensors& t) {
  std::size_t size = 0;
  for (const learn::TensorAndGrad& x : t.view()) size += x.value.size();
  return size;
}

// The mlp's input: S_t, then Min (the levels of M_(t-1) over 8; at a leg's first step, which has no
// M_(t-1), the still level of each group, so that a leg start forgets the last leg as checkpoints do).
std::span<const float> mlp_input(const Learner& l, PpoMemory& m, std::span<const float> s) {
  std::copy(s.begin(), s.end(), m.x.begin());
  std::array<float, learn::kMaxMotorIn> min{};
  const std::span<const float> levels = l.has_previous
                                            ? motor_inputs(l, l.level_prev, l.drive_level_prev, min)
                                            : motor_inputs(l, sim::kStopLevel, sim::kStopLevel, min);
  std::copy(levels.begin(), levels.end(), m.x.begin() + static_cast<std::ptrdiff_t>(s.size()));
  return m.x;
}

// One group's category probabilities in m.probs after the actor's forward pass.
std::span<float> group_probs(PpoMemory& m, int g) { return row(m.probs, g, kPpoLevels); }

// The mlp's policy at its last forward pass: softmax per group of the actor's logits.
void mlp_policy(PpoMemory& m) {
  for (int g = 0; g < m.groups; ++g)
    learn::softmax(std::span<const float>(m.actor.y).subspan(n(g) * kPpoLevels, kPpoLevels),
                   group_probs(m, g));
}

// The bits of a motor level: the first `level` of the group on (sim::group_level counts them).
void set_level_bits(std::span<float> bits, int group, int level) {
  for (int k = 0; k < sim::kMotorBits; ++k) bits[n(group * sim::kMotorBits + k)] = k < level ? 1.0f : 0.0f;
}

// R_t, the reward of the last transition stored when it was drawn at t - 1, else added to it (held since).
// The first is stored, not added to act's 0, so that a draw every step keeps its rewards' bytes (a -0 too).
void add_reward(const Learner& l, PpoMemory& m, const learn::Feedback& fb) {
  const learn::PpoParams& p = l.params.ppo;
  const auto r =
      static_cast<float>(learn::signal_reward(m.route, fb, learn::RewardScaling::kReturnStd,
                                              {.rate = p.reward_rate, .gamma = p.gamma}, m.reward_scale));
  float& reward = m.rollout.reward[n(m.rollout.count - 1)];
  reward = m.hold == p.action_repeat - 1 ? r : reward + r;
}

// V(S_t) on the current weights, the value the rollout's last transition bootstraps from.
double value_now(Learner& l, PpoMemory& m, std::span<const float> s) {
  if (l.params.ppo.policy == PpoPolicy::kSrn) {
    learn::motor_forward(l.net, s, l.c);
    return learn::value_of(l.net);
  }
  learn::mlp_forward(m.critic, mlp_input(l, m, s));
  return m.critic.y[0];
}

// Sums over one update's samples of what PPO reports.
struct UpdateStats {
  double approx_kl = 0.0, clipped = 0.0, entropy = 0.0;
  int samples = 0;
  void add(const PpoSampleTerms& t) {
    approx_kl += t.approx_kl;
    clipped += t.clipped ? 1.0 : 0.0;
    entropy += t.entropy;
    ++samples;
  }
};

// The minibatch's advantages, normalised (mean 0, unbiased standard deviation 1, + 1e-8), into m.advantage.
void normalise_advantages(PpoMemory& m, std::span<const int> batch) {
  double mean = 0.0;
  for (int k : batch) mean += m.rollout.advantage[n(k)];
  mean /= static_cast<double>(batch.size());
  double var = 0.0;
  for (int k : batch) var += (m.rollout.advantage[n(k)] - mean) * (m.rollout.advantage[n(k)] - mean);
  const double sd = batch.size() > 1 ? std::sqrt(var / static_cast<double>(batch.size() - 1)) : 0.0;
  for (std::size_t i = 0; i < batch.size(); ++i)
    m.advantage[i] = static_cast<float>((m.rollout.advantage[n(batch[i])] - mean) / (sd + 1e-8));
}

// The update after a full rollout; its statistics go into info.
void update(Learner& l, PpoMemory& m, std::span<const float> s, StepInfo& info) {
  const learn::PpoParams& p = l.params.ppo;
  learn::Rollout& r = m.rollout;
  learn::gae(r.reward, r.value, value_now(l, m, s), p.gamma, p.lambda, r.advantage, r.ret);
  const int batch = r.capacity / p.minibatches;
  UpdateStats stats;
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    learn::shuffle_order(r, l.motor);
    for (int b = 0; b < p.minibatches; ++b) {
      const std::span<const int> ids = std::span<const int>(r.order).subspan(n(b * batch), n(batch));
      normalise_advantages(m, ids);
      const PolicyTensors tensors = policy_tensors(l, m);
      learn::zero_gradients(tensors.view());
      for (int i = 0; i < batch; ++i)
        stats.add(add_sample_gradient(l, m, ids[n(i)], m.advantage[n(i)], 1.0 / batch));
      learn::clip_gradients(tensors.view(), p.max_grad_norm);
      learn::adam_step(tensors.view(), m.adam, p.lr);
      ++l.net.weight_version;  // the srn's motor pass changed (the mlp's leaves it alone, harmlessly)
      if (epoch == 0 && b == 0 && l.params.fault_in_update != nullptr) l.params.fault_in_update(++m.updates);
    }
  }
  r.count = 0;
  info.has_update = true;
  info.approx_kl = stats.approx_kl / stats.samples;
  info.clip_fraction = stats.clipped / stats.samples;
  info.entropy = stats.entropy / stats.samples;
}

// pi and V at S_t, C_t; M_t drawn into l.m; the transition stored (while learning). Returns V(S_t).
double act(Learner& l, PpoMemory& m, std::span<const float> s) {
  learn::motor_forward(l.net, s, l.c);  // the srn's policy, and the hidden net step 8 reuses
  std::span<const float> x = s;
  double logp = 0.0, value = 0.0;
  learn::Rollout& r = m.rollout;
  const bool store = l.params.enabled;
  if (l.params.ppo.policy == PpoPolicy::kSrn) {
    value = learn::value_of(l.net);
    learn::sample_bits(l.net.motor_out, l.motor, l.m);
    logp = learn::log_probability(l.net.motor_out, l.m);
    if (store) {
      std::copy(l.m.begin(), l.m.end(), row(r.action, r.count, r.action_size).begin());
      std::copy(l.c.begin(), l.c.end(), row(r.c, r.count, r.c_size).begin());
    }
  } else {
    x = mlp_input(l, m, s);
    learn::mlp_forward(m.actor, x);
    mlp_policy(m);
    for (int g = 0; g < m.groups; ++g) {
      const int level = learn::sample_category(group_probs(m, g), l.motor);
      set_level_bits(l.m, g, level);
      logp += learn::log_category(group_probs(m, g), level);
      if (store) r.action[n(r.count * r.action_size + g)] = static_cast<float>(level);
    }
    learn::mlp_forward(m.critic, x);
    value = m.critic.y[0];
  }
  if (store) {
    std::copy(x.begin(), x.end(), row(r.x, r.count, r.x_size).begin());
    r.logp[n(r.count)] = static_cast<float>(logp);
    r.value[n(r.count)] = static_cast<float>(value);
    r.reward[n(r.count)] = 0.0f;  // the rewards of its steps add up here
    ++r.count;
    r.reward_pending = true;
  }
  return value;
}

int ppo_step(Learner& l, PpoMemory& m, const Percept& in, StepInfo& info) {
  const learn::Feedback fb = compare_step(l, in, info);  // steps 2 and 3: the signal
  context_step(l);                                       // step 6 and C_t
  if (m.rollout.reward_pending) add_reward(l, m, fb);    // R_t of M_(t-1)
  if (m.hold > 0) {                                      // M_t is M_(t-1), held
    --m.hold;
    learn::motor_forward(l.net, in.s, l.c);  // the hidden net step 8 reuses
    std::copy(l.m_prev.begin(), l.m_prev.end(), l.m.begin());
    return predict_step(l, in.s, info);
  }
  if (m.rollout.count == m.rollout.capacity) update(l, m, in.s, info);  // GAE and the epochs
  info.value = act(l, m, in.s);                                         // M_t drawn from pi(. | S_t, C_t)
  info.has_value = true;
  m.hold = l.params.ppo.action_repeat - 1;
  return predict_step(l, in.s, info);  // step 8
}

// Calls f(name, tensor) for the mlp's tensors, the actor's then the critic's (none for the srn policy).
template <class Memory, class F>
void for_each_own(Memory& m, F&& f) {
  if (m.actor.in == 0) return;
  const char* names[2][6] = {
      {"ppo.actor.w1", "ppo.actor.b1", "ppo.actor.w2", "ppo.actor.b2", "ppo.actor.w3", "ppo.actor.b3"},
      {"ppo.critic.w1", "ppo.critic.b1", "ppo.critic.w2", "ppo.critic.b2", "ppo.critic.w3", "ppo.critic.b3"}};
  int net = 0;
  for (auto* mlp : {&m.actor.w, &m.critic.w}) {
    int k = 0;
    mlp->for_each([&](auto& t) { f(names[net][k++], t); });
    ++net;
  }
}

// PPO's state: its memory and its checkpoint part (the reward scale, the rollout so far, Adam, the mlp).
class PpoState final : public LearnerState {
 public:
  explicit PpoState(const Learner& l) {
    const learn::PpoParams& p = l.params.ppo;
    memory.route = l.signal->route();
    memory.groups = l.net.params.motor_in;
    const int n_s = l.net.params.state, n_m = l.net.params.motor_out;
    if (p.policy == PpoPolicy::kSrn) {
      memory.rollout = learn::make_rollout(p.rollout_steps, n_s, l.net.params.context, n_m);
      learn::SrnTensors& g = memory.grad;
      const learn::SrnTensors& w = l.net.w;
      for (auto [to, from] : {std::pair{&g.w_s_h, &w.w_s_h},
                              {&g.w_c_h, &w.w_c_h},
                              {&g.b_h, &w.b_h},
                              {&g.w_h_mout, &w.w_h_mout},
                              {&g.b_mout, &w.b_mout},
                              {&g.w_h_v, &w.w_h_v},
                              {&g.b_v, &w.b_v}})
        to->assign(from->size(), 0.0f);
      memory.unit_grad.assign(n(n_m), 0.0f);
      memory.entropy_grad.assign(n(n_m), 0.0f);
    } else {
      const int n_x = n_s + l.net.params.motor_in;
      memory.rollout = learn::make_rollout(p.rollout_steps, n_x, 0, memory.groups);
      core::Rng init(l.seed, core::Stream::kPolicyInit);
      memory.actor = learn::make_mlp(n_x, p.hidden, memory.groups * kPpoLevels, 0.01, init);
      memory.critic = learn::make_mlp(n_x, p.hidden, 1, 1.0, init);
      memory.actor_grad = learn::zero_tensors_like(memory.actor);
      memory.critic_grad = learn::zero_tensors_like(memory.critic);
      memory.x.assign(n(n_x), 0.0f);
      memory.probs.assign(n(memory.groups * kPpoLevels), 0.0f);
      memory.unit_grad.assign(n(memory.groups * kPpoLevels), 0.0f);
    }
    memory.advantage.assign(n(p.rollout_steps / p.minibatches), 0.0f);
    Learner& mutable_l = const_cast<Learner&>(l);  // policy_tensors hands out views; nothing changes here
    memory.adam = learn::make_adam(tensor_values(policy_tensors(mutable_l, memory)));
  }
  int step(Learner& l, const Percept& in, StepInfo& info) override { return ppo_step(l, memory, in, info); }
  void begin_leg(Learner&) override { memory.hold = 0; }  // checkpoints come at leg starts: hold is not saved
  void save(core::ByteWriter& out) const override {
    out.put(memory.reward_scale.count);
    out.put(memory.reward_scale.mean);
    out.put(memory.reward_scale.variance);
    out.put(memory.reward_scale.discounted_return);
    learn::save_rollout(memory.rollout, out);
    learn::save_adam(memory.adam, out);
    if (memory.actor.in > 0) {
      memory.actor.w.for_each([&](const std::vector<float>& t) { out.put_floats(t); });
      memory.critic.w.for_each([&](const std::vector<float>& t) { out.put_floats(t); });
    }
  }
  std::string restore(core::ByteReader& in) override {
    learn::RewardScale s;
    if (!in.get(s.count) || !in.get(s.mean) || !in.get(s.variance) || !in.get(s.discounted_return))
      return "truncated PPO reward scale";
    if (s.count < 0 || !std::isfinite(s.mean) || !(s.variance >= 0.0) || !std::isfinite(s.variance) ||
        !std::isfinite(s.discounted_return))
      return "bad PPO reward scale";
    if (std::string e = learn::restore_rollout(memory.rollout, in); !e.empty()) return e;
    if (std::string e = learn::restore_adam(memory.adam, in); !e.empty()) return e;
    if (memory.actor.in > 0) {
      bool ok = true;
      memory.actor.w.for_each([&](std::vector<float>& t) { ok = ok && in.get_floats(t); });
      memory.critic.w.for_each([&](std::vector<float>& t) { ok = ok && in.get_floats(t); });
      if (!ok) return "truncated PPO mlp policy";
      if (*learn::first_non_finite(memory.actor.w) || *learn::first_non_finite(memory.critic.w))
        return "non-finite PPO mlp policy";
    }
    memory.reward_scale = s;
    return "";
  }
  std::vector<learn::NamedTensor> own_tensors() const override {
    std::vector<learn::NamedTensor> out;
    for_each_own(memory, [&](const char* name, const std::vector<float>& t) { out.push_back({name, t}); });
    return out;
  }
  std::string adopt_own_tensors(std::span<const learn::NamedTensor> extra) override {
    if (extra.empty()) return "";  // a network without them (another learner's): the mlp keeps its own
    if (memory.actor.in == 0)
      return "the network file holds a policy beside the SRN, where ppo.policy is \"srn\"";
    std::string error;
    std::size_t k = 0;
    for_each_own(memory, [&](const char* name, std::vector<float>& t) {
      if (!error.empty()) return;
      if (k >= extra.size() || extra[k].name != name || extra[k].values.size() != t.size()) {
        error = std::string("the network file's ppo policy does not match the config's (tensor ") + name +
                ", ppo.hidden " + std::to_string(memory.actor.hidden) + ")";
        return;
      }
      t = extra[k++].values;
    });
    if (error.empty() && k != extra.size()) error = "the network file holds more tensors than the ppo policy";
    return error;
  }
  std::string first_non_finite() const override {
    if (memory.actor.in == 0) return "";
    if (const char* t = learn::first_non_finite(memory.actor.w); *t) return std::string("ppo actor ") + t;
    if (const char* t = learn::first_non_finite(memory.critic.w); *t) return std::string("ppo critic ") + t;
    return "";
  }

  PpoMemory memory;
};

// The `ppo.*` keys.
void visit_ppo_keys(LearningParams& learning, core::KeyVisitor& v) {
  using core::closed_range;
  learn::PpoParams& p = learning.ppo;
  v.choice("ppo.policy", p.policy,
           std::string("PPO: the policy and value network, the paper's SRN with Bernoulli Mout units and ") +
               "its value unit (\"srn\") or two tanh MLPs beside it with a categorical head per motor group "
               "(\"mlp\")");
  v.key("ppo.rollout_steps", p.rollout_steps, "PPO: transitions per rollout (an update after each)",
        closed_range(2, 1 << 20));
  v.key("ppo.epochs", p.epochs, "PPO: passes over the rollout per update", closed_range(1, 1000));
  v.key("ppo.minibatches", p.minibatches,
        "PPO: shuffled minibatches per pass (they must divide ppo.rollout_steps)", closed_range(1, 1 << 20));
  v.key("ppo.lr", p.lr, "PPO: Adam's learning rate (0: the motor-learning-off control)", closed_range(0, 1));
  v.key("ppo.clip", p.clip, "PPO: the probability ratio's clip", core::open_low_range(0, 10));
  v.key("ppo.gamma", p.gamma, "PPO: discount of the return (below 1: nothing ends the task)",
        core::open_high_range(0, 1));
  v.key("ppo.lambda", p.lambda, "PPO: GAE's lambda", closed_range(0, 1));
  v.key("ppo.vf_coef", p.vf_coef, "PPO: weight of the value loss", closed_range(0, 1000));
  v.key("ppo.ent_coef", p.ent_coef, "PPO: weight of the entropy bonus", closed_range(0, 1000));
  v.key("ppo.max_grad_norm", p.max_grad_norm, "PPO: the global gradient norm is clipped to this",
        core::open_low_range(0, 1e9));
  v.key("ppo.action_repeat", p.action_repeat,
        "PPO: steps each drawn action is held (one transition per draw, the held steps' rewards summed; a "
        "leg start draws anew)",
        closed_range(1, 1000));
  v.key("ppo.hidden", p.hidden, "PPO, mlp policy: units in each of its two tanh layers",
        closed_range(1, 4096));
  v.key("ppo.reward_rate", p.reward_rate,
        "PPO, scalar-route signals: rate of the running spread of the discounted return that scales the "
        "interest",
        core::open_low_range(0, 1));
}

// What no single key's range can say.
void check_ppo(const LearningParams& learning, std::vector<std::pair<std::string, std::string>>& problems) {
  const learn::PpoParams& p = learning.ppo;
  if (p.minibatches < 1 || p.rollout_steps % p.minibatches != 0 || p.minibatches > p.rollout_steps)
    problems.emplace_back("ppo.minibatches", "must divide ppo.rollout_steps (" +
                                                 std::to_string(p.rollout_steps) + ") (got " +
                                                 std::to_string(p.minibatches) + ")");
}

}  // namespace

PpoSampleTerms add_sample_gradient(Learner& l, PpoMemory& m, int k, double advantage, double weight) {
  const learn::PpoParams& p = l.params.ppo;
  const learn::Rollout& r = m.rollout;
  const std::span<const float> x = row(r.x, k, r.x_size), a = row(r.action, k, r.action_size);
  double logp = 0.0, entropy = 0.0, value = 0.0;
  if (p.policy == PpoPolicy::kSrn) {
    const std::span<const float> c = row(r.c, k, r.c_size);
    learn::motor_forward(l.net, x, c);
    logp = learn::log_probability(l.net.motor_out, a);
    entropy = learn::entropy(l.net.motor_out);
    value = learn::value_of(l.net);
  } else {
    learn::mlp_forward(m.actor, x);
    mlp_policy(m);
    for (int g = 0; g < m.groups; ++g) {
      logp += learn::log_category(group_probs(m, g), static_cast<int>(a[n(g)]));
      entropy += learn::category_entropy(group_probs(m, g));
    }
    learn::mlp_forward(m.critic, x);
    value = m.critic.y[0];
  }
  const learn::Surrogate sur = learn::clipped_surrogate(logp, r.logp[n(k)], advantage, p.clip);
  const double d_logp = weight * sur.d_logp, d_entropy = -weight * p.ent_coef;
  const auto d_value = static_cast<float>(weight * p.vf_coef * (value - r.ret[n(k)]));  // 0.5 (V - G)^2
  if (p.policy == PpoPolicy::kSrn) {
    const std::span<const float> c = row(r.c, k, r.c_size);
    learn::entropy_gradient(learn::AcSampling::kUnit, l.crbp, 0.0, l.net.motor_out, l.net.motor_out,
                            m.entropy_grad);
    for (std::size_t i = 0; i < m.unit_grad.size(); ++i)  // d ln pi / d net = bit - o (Bernoulli units)
      m.unit_grad[i] =
          static_cast<float>(d_logp * (a[i] - l.net.motor_out[i]) + d_entropy * m.entropy_grad[i]);
    learn::add_policy_gradient(l.net, x, c, m.unit_grad, d_value, m.grad);
  } else {
    for (int g = 0; g < m.groups; ++g)
      learn::category_gradient(group_probs(m, g), static_cast<int>(a[n(g)]), d_logp, d_entropy,
                               row(m.unit_grad, g, kPpoLevels));
    learn::mlp_backward(m.actor, x, m.unit_grad, m.actor_grad);
    const std::array<float, 1> dv = {d_value};
    learn::mlp_backward(m.critic, x, dv, m.critic_grad);
  }
  return {.loss = weight * (sur.loss - p.ent_coef * entropy +
                            p.vf_coef * 0.5 * (value - r.ret[n(k)]) * (value - r.ret[n(k)])),
          .approx_kl = sur.approx_kl,
          .entropy = entropy,
          .clipped = sur.clipped};
}

LearnerEntry ppo_learner() {
  LearnerEntry e;
  e.name = "ppo";
  e.summary = "rollouts, GAE and clipped-surrogate epochs with Adam, the ppo.* keys";
  e.make = [](const Learner& l) -> std::unique_ptr<LearnerState> { return std::make_unique<PpoState>(l); };
  e.keys = visit_ppo_keys;
  e.check = check_ppo;
  e.value_units = 1;  // the srn policy's V (the mlp's critic is its own; the unit stays at 0, unused)
  e.ppo_columns = true;
  return e;
}

PpoMemory* ppo_memory(Learner& l) {
  auto* state = dynamic_cast<PpoState*>(l.state.get());
  return state != nullptr ? &state->memory : nullptr;
}

const PpoMemory* ppo_memory(const Learner& l) { return ppo_memory(const_cast<Learner&>(l)); }

}  // namespace autotelic::agent
