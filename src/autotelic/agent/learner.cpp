#include "autotelic/agent/learner.hpp"

#include <algorithm>
#include <array>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/check.hpp"
#include "autotelic/learn/forward_model.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/learn/signals/prediction_error.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace autotelic::agent {
namespace {

using learn::kContextReset;

void copy(std::span<const float> from, std::vector<float>& to) {
  std::copy(from.begin(), from.end(), to.begin());
}

}  // namespace

Learner make_learner(const LearningParams& learning, const learn::SrnParams& network,
                     const learn::CrbpParams& crbp, const learn::SignalParams& signal, std::uint64_t seed) {
  // A mix scales its scalar parts' rewards as the actor-critic scales a scalar signal's (ac.reward_*).
  learn::SignalParams with_ac = signal;
  with_ac.mix.reward_norm = learning.ac.reward_norm;
  with_ac.mix.reward_rate = learning.ac.reward_rate;
  return make_learner(learning, network, crbp, learn::make_signal(learning.signal, with_ac, seed), seed);
}

Learner make_learner(const LearningParams& learning, const learn::SrnParams& network,
                     const learn::CrbpParams& crbp, std::unique_ptr<learn::Signal> signal,
                     std::uint64_t seed) {
  Learner l;
  l.params = learning;
  l.crbp = crbp;
  const LearnerEntry* entry = find_learner(learning.learner);
  AUTOTELIC_ASSERT(entry != nullptr);  // the config refuses another name
  learn::SrnParams shape = network;
  shape.value = entry->value_units;  // the critic's unit; it draws no weights, so the rest is the same
  core::Rng init(seed, core::Stream::kNetworkInit);
  AUTOTELIC_ASSERT(network.motor_in >= 1 && network.motor_in <= sim::kMotorGroupsMobile);
  AUTOTELIC_ASSERT(network.motor_out == network.motor_in * sim::kMotorBits);  // one Min unit per group
  l.net = learn::make_srn(shape, init);
  l.net.banks = learning.banks;
  l.signal = std::move(signal);
  AUTOTELIC_ASSERT(l.signal != nullptr);
  l.motor = core::Rng(seed, core::Stream::kMotor);
  const int n_s = network.state, n_c = network.context, n_m = network.motor_out;
  l.s_prev.assign(n_s, 0.0f);
  l.c_prev.assign(n_c, kContextReset);
  l.c.assign(n_c, kContextReset);
  l.m_prev.assign(n_m, 0.0f);
  l.m.assign(n_m, 0.0f);
  l.p_prev.assign(network.prediction, 0.0f);
  l.p_used.assign(network.prediction, 0.0f);
  l.target.assign(n_m, 0.0f);
  l.error_map.assign(network.prediction, 0.0f);
  if (!learning.banks.p_is_s()) {
    l.s_gathered.assign(network.prediction, 0.0f);
    l.s_prev_p.assign(network.prediction, 0.0f);
  }
  l.keeps_error = sim::reads_last_error(learning.banks);
  if (l.keeps_error) l.e_last.assign(network.prediction, 0.0f);
  l.seed = seed;
  l.state = entry->make(l);
  return l;
}

void begin_leg_learner(Learner& l) {
  std::fill(l.c.begin(), l.c.end(), kContextReset);
  l.has_previous = false;
  std::fill(l.e_last.begin(), l.e_last.end(), 0.0f);
  l.signal->reset();
  l.state->begin_leg(l);
}

learn::Feedback compare_step(Learner& l, const Percept& in, StepInfo& info) {
  // S_t in P's layout: itself when every bank is predicted (the paper), else its predicted banks gathered.
  AUTOTELIC_ASSERT(l.params.banks.banks.empty() ||
                   in.s.size() == static_cast<std::size_t>(l.params.banks.s_size));
  l.s_target = learn::in_prediction_layout(l.params.banks, in.s, l.s_gathered);
  const std::span<const float> s = l.s_target;
  const std::span<const float> s_prev = l.s_prev_p.empty() ? std::span<const float>(l.s_prev) : l.s_prev_p;
  learn::Feedback fb;  // a leg's first step only acts: r = 0, tau = 0 (docs/model.md, first steps of a leg)
  if (l.has_previous) {
    // step 2: compare S_t to P_(t-1); step 3: reinforcement r and temperature tau
    learn::SignalInput signal_in{s, l.p_prev, s_prev, l.level_prev, in.leg_body_score};
    signal_in.banks = &l.params.banks;
    signal_in.wellbeing = in.wellbeing;
    fb = l.signal->step(signal_in, l.error_map);
    info.has_prediction = true;
    if (l.params.banks.banks.empty()) {  // the camera alone: tss over the image, the paper's
      info.tss = learn::squared_error(s, l.p_prev);
    } else {  // per predicted bank (the measures' tss_BANK), and tss their sum in P's order
      int k = 0;
      info.tss = 0.0;
      for (const core::Bank& b : l.params.banks.banks) {
        if (!b.predicted) continue;
        const auto at = static_cast<std::size_t>(b.p_offset), n = static_cast<std::size_t>(b.size());
        const double bank =
            learn::squared_error(s.subspan(at, n), std::span<const float>(l.p_prev).subspan(at, n));
        info.bank_tss[static_cast<std::size_t>(k++)] = bank;
        info.tss += bank;
      }
    }
  }
  if (l.keeps_error) {  // what the `error` sense shows at t + 1
    if (l.has_previous) {
      learn::prediction_error_map(s, l.p_prev, l.e_last);
    } else {
      std::fill(l.e_last.begin(), l.e_last.end(), 0.0f);
    }
  }
  l.compared = l.has_previous;
  info.has_feedback = true;
  info.r = fb.r;
  info.tau = fb.tau;
  info.centroid = fb.centroid;
  info.interest = fb.interest;
  info.parts = fb.parts;
  info.part_interest = fb.part_interest;
  return fb;
}

// With learning off, step 8 of t - 1 saw exactly what step 6 would have. At a leg's first step C_t keeps
// the leg's 0.5 reset.
void context_step(Learner& l) {
  std::swap(l.c_prev, l.c);
  if (!l.has_previous) {
    std::copy(l.c_prev.begin(), l.c_prev.end(), l.c.begin());
    return;
  }
  if (l.params.enabled) {
    std::array<float, learn::kMaxMotorIn> min{};
    learn::predict_backprop(l.net, motor_inputs(l, l.level_prev, l.drive_level_prev, min), l.s_prev, l.c_prev,
                            l.s_target, l.params.eta_predict);
  }
  std::copy(l.net.pred_hidden.begin(), l.net.pred_hidden.end(), l.c.begin());
}

std::span<const float> motor_inputs(const Learner& l, int turn, int drive,
                                    std::array<float, learn::kMaxMotorIn>& out) {
  out[0] = sim::motor_input(turn);
  if (l.net.params.motor_in > 1) out[1] = sim::motor_input(drive);
  return std::span<const float>(out.data(), static_cast<std::size_t>(l.net.params.motor_in));
}

int predict_step(Learner& l, std::span<const float> s, StepInfo& info) {
  const int level = sim::group_level(l.m, sim::kTurnGroup);
  const int drive = l.net.params.motor_in > 1 ? sim::group_level(l.m, sim::kDriveGroup) : sim::kStopLevel;
  // step 8: P_t from M_t, S_t, C_t (Mout disabled)
  std::array<float, learn::kMaxMotorIn> min{};
  learn::predict_forward_after_motor(l.net, motor_inputs(l, level, drive, min));
  std::swap(l.p_prev, l.p_used);  // P_(t-1) stays readable (prediction_used) without a copy
  copy(l.net.prediction, l.p_prev);
  copy(s, l.s_prev);
  if (!l.s_prev_p.empty()) copy(l.s_target, l.s_prev_p);
  std::swap(l.m_prev, l.m);
  l.level_prev = level;
  l.drive_level_prev = drive;
  l.has_previous = true;
  info.drive_level = drive;
  return level;
}

int crbp_step(Learner& l, const Percept& in, StepInfo& info) {
  const std::span<const float> s = in.s;
  const learn::Feedback fb = compare_step(l, in, info);  // steps 2 and 3

  // C_(t-1) is this step's C until step 6 replaces it.
  std::swap(l.c_prev, l.c);
  if (l.has_previous && fb.r != 0 && l.params.enabled) {
    // step 4: the motor target is M_(t-1) on reward, its complement on punishment
    learn::crbp_target(l.m_prev, fb.r, l.target);
    const float eta = fb.r > 0 ? l.params.eta_reward : l.params.eta_punish;
    // step 5: motor backprop on S_(t-1), C_(t-1) toward Mtarget (Min and P disabled)
    learn::motor_backprop(l.net, l.s_prev, l.c_prev, l.target, eta);
    // step 6: prediction backprop on M_(t-1), S_(t-1), C_(t-1) toward S_t (Mout disabled); C_t = its hidden
    std::array<float, learn::kMaxMotorIn> min{};
    learn::train_prediction(l.net, motor_inputs(l, l.level_prev, l.drive_level_prev, min), l.s_prev, l.c_prev,
                            l.s_target, l.params.eta_predict, l.c);
  } else if (l.has_previous && (l.params.context_on_skip == ContextOnSkip::kHidden || !l.params.enabled)) {
    // The step-8 pass of t-1 saw what step 6 would have; without learning it is exactly step 6's pattern.
    copy(l.net.pred_hidden, l.c);
  } else {
    copy(l.c_prev, l.c);  // C_t keeps C_(t-1) (or the leg's 0.5 reset)
  }

  // step 7: Mout from S_t, C_t (Min and P disabled), binarised with noise set by tau
  learn::motor_forward(l.net, s, l.c);
  learn::crbp_binarise(l.crbp, l.net.motor_out, fb.tau, l.motor, l.m);
  return predict_step(l, s, info);  // step 8
}

namespace {

// CRBP keeps nothing of its own: the shared memory of the previous step is all its steps need.
class CrbpState final : public LearnerState {
 public:
  int step(Learner& l, const Percept& in, StepInfo& info) override { return crbp_step(l, in, info); }
};

}  // namespace

LearnerEntry crbp_learner() {
  LearnerEntry e;
  e.name = "crbp";
  e.summary = "the paper's steps 3-5";
  e.make = [](const Learner&) -> std::unique_ptr<LearnerState> { return std::make_unique<CrbpState>(); };
  return e;
}

void save_learner(const Learner& l, core::ByteWriter& out) {
  const std::size_t block = out.begin_block();
  learn::append_network(l.net, out);
  out.end_block(block);
  for (std::uint64_t w : l.motor.state()) out.put(w);
  l.signal->save(out);
  l.state->save(out);
}

std::string restore_learner(Learner& l, core::ByteReader& in) {
  std::string_view bytes;
  if (!in.get_bytes(bytes, std::size_t{1} << 31)) return "truncated learner state";
  learn::Srn loaded;
  std::string error;
  if (!learn::decode_network(std::string(bytes), loaded, error)) return "network: " + error;
  if (loaded.params.value != l.net.params.value) {  // a checkpoint is its own learner's, value unit and all
    return "network: " + std::string(loaded.params.value ? "a" : "no") +
           " value unit, where the learner has " + (l.net.params.value ? "one" : "none");
  }
  if (std::string e = adopt_network(l, loaded); !e.empty()) return e;
  std::array<std::uint64_t, 4> rng{};
  for (auto& w : rng) {
    if (!in.get(w)) return "truncated motor stream state";
  }
  l.motor.set_state(rng);
  if (std::string e = l.signal->restore(in); !e.empty())
    return "signal " + std::string(l.signal->name()) + ": " + e;
  return l.state->restore(in);
}

std::string adopt_network(Learner& l, const learn::Srn& loaded) {
  const learn::SrnParams& a = l.net.params;
  const learn::SrnParams& b = loaded.params;
  if (!core::same_banks(l.net.banks, loaded.banks)) {
    return "network banks " + loaded.banks.describe() + " do not match the config's senses, " +
           l.net.banks.describe();
  }
  if (a.motor_in != b.motor_in || a.motor_out != b.motor_out) {  // a mobile robot's network, or not
    return "network motor sizes " + std::to_string(b.motor_in) + "/" + std::to_string(b.motor_out) +
           " (motor_in/motor_out) do not match the config's " + std::to_string(a.motor_in) + "/" +
           std::to_string(a.motor_out);
  }
  if (a.state != b.state || a.context != b.context || a.hidden != b.hidden || a.prediction != b.prediction) {
    return "network sizes " + std::to_string(b.state) + "/" + std::to_string(b.hidden) + "/" +
           std::to_string(b.prediction) + " (state/hidden/prediction) do not match the config's " +
           std::to_string(a.state) + "/" + std::to_string(a.hidden) + "/" + std::to_string(a.prediction);
  }
  const int value = l.net.params.value;
  l.net.w = loaded.w;
  l.net.dw = loaded.dw;
  if (b.value != value) {  // a value unit the file lacks starts at 0; one the learner lacks is left out
    for (learn::SrnTensors* t : {&l.net.w, &l.net.dw}) {
      t->w_h_v.assign(static_cast<std::size_t>(a.hidden) * value, 0.0f);
      t->b_v.assign(static_cast<std::size_t>(value), 0.0f);
    }
  }
  // Cached passes were made on the old weights.
  l.net.motor_version = l.net.pred_version = ~std::uint64_t{0};
  ++l.net.weight_version;
  return "";
}

std::string LearnerController::first_non_finite() const {
  std::string name = learn::first_non_finite_tensor(learner_.net);
  return name.empty() ? learner_.state->first_non_finite() : name;
}

}  // namespace autotelic::agent
