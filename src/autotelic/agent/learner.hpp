#pragma once
// The developing robot: the SRN, a reinforcement signal and a learner of its motor output, one of the
// registry's (learners.hpp; docs/how-to/learners.md). `crbp` is the paper's ten steps; `actor-critic` keeps
// steps 1-2 and 6-8 and replaces steps 3-5 by a Bernoulli actor and a linear critic with eligibility traces
// (actor_critic.cpp). All share the network, the signal, the memory of the previous step and the steps
// written once here; what is a learner's own (its step, its memory, its part of a checkpoint) is its
// LearnerState.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/agent/controller.hpp"
#include "autotelic/core/bank.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/actor_critic.hpp"
#include "autotelic/learn/crbp.hpp"
#include "autotelic/learn/ppo.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {

/// C_t on a step whose r = 0 skips CRBP's learning (`learning.context_on_skip`).
enum class ContextOnSkip {
  kKeep,    ///< "keep": C_(t-1)
  kHidden,  ///< "hidden": the hidden pattern of the step-8 pass of t-1 (what step 6 would give)
};
inline constexpr core::Named<ContextOnSkip> kContextOnSkipNames[] = {{ContextOnSkip::kKeep, "keep"},
                                                                     {ContextOnSkip::kHidden, "hidden"}};
constexpr std::span<const core::Named<ContextOnSkip>> choices(ContextOnSkip) { return kContextOnSkipNames; }

/// How the steps use the network and the signal.
struct LearningParams {
  std::string learner = "crbp";  ///< who trains the motor output: a registered learner (learners.hpp)
  learn::ActorCriticParams ac;   ///< the actor-critic's constants (`ac.*`)
  learn::PpoParams ppo;          ///< PPO's constants (`ppo.*`)
  std::string signal = "error-centroid";  ///< reinforcement source (learn/signals/registry.hpp)
  float eta_reward = 0.5f;                ///< step 5 learning rate when r = +1
  float eta_punish = 0.1f;                ///< step 5 learning rate when r = -1
  float eta_predict = 0.1f;               ///< step 6 learning rate
  ContextOnSkip context_on_skip = ContextOnSkip::kKeep;  ///< C_t when r = 0 skips learning
  bool enabled = true;  ///< false: never learn (steps 4-6 skipped; `autotelic eval`)
  /// S's and P's banks (derived from `senses`, not a key); empty: S is P, the camera alone.
  core::BankLayout banks;
  /// A fault point for the kill/resume tests (never a key): called with the update's number (from 1, in
  /// this process) after the first minibatch of every PPO update, the middle of the update.
  void (*fault_in_update)(long long update) = nullptr;
};

struct Learner;

/// What is a learner's own: its step (steps 2 to 8, or what replaces them), the memory only it keeps and its
/// part of a checkpoint. Made by its registry entry (learners.hpp) once the shared parts are sized.
class LearnerState {
 public:
  virtual ~LearnerState() = default;
  /// Steps 2 to 8 at time t, given S_t (step 1); returns the motor level of M_t for step 9. Never allocates.
  virtual int step(Learner& learner, const Percept& in, StepInfo& info) = 0;
  /// A leg starts (after the shared parts forgot the previous step).
  virtual void begin_leg(Learner&) {}
  /// Appends what it carries across a leg start (after the network, the motor stream and the signal).
  virtual void save(core::ByteWriter&) const {}
  /// Restores what save() wrote; "" or what is wrong with the bytes.
  virtual std::string restore(core::ByteReader&) { return ""; }
  /// The name of the first of its own tensors (beyond the SRN's) holding a NaN or an infinity, or "".
  virtual std::string first_non_finite() const { return ""; }
  /// Its own networks' tensors beside the SRN, named, for network.bin (PPO's mlp); none for the others.
  virtual std::vector<learn::NamedTensor> own_tensors() const { return {}; }
  /// Takes own tensors read from a network file; none given keeps its own. "" or why not.
  virtual std::string adopt_own_tensors(std::span<const learn::NamedTensor>) { return ""; }
};

/// The learner's constant settings, network, signal and the memory of the previous step.
struct Learner {
  LearningParams params;
  learn::CrbpParams crbp;
  learn::Srn net;
  std::unique_ptr<learn::Signal> signal;
  core::Rng motor{0};      ///< CRBP sampling stream
  std::uint64_t seed = 0;  ///< the run seed it was made from (a learner's own networks draw from its streams)

  bool has_previous = false;     ///< P_(t-1), S_(t-1), C_(t-1), M_(t-1) exist (false at a leg's first step)
  bool compared = false;         ///< the last step compared S_t with P_(t-1) (p_used holds it)
  std::vector<float> s_prev;     ///< S_(t-1)
  std::vector<float> c_prev;     ///< C_(t-1)
  std::vector<float> c;          ///< C_t
  std::vector<float> m_prev;     ///< M_(t-1), bits
  std::vector<float> m;          ///< M_t, bits
  std::vector<float> p_prev;     ///< P_(t-1) before a step, P_t after it
  std::vector<float> p_used;     ///< after a step: the P_(t-1) it compared S_t with
  std::vector<float> target;     ///< Mtarget of step 4
  std::vector<float> error_map;  ///< E_t (or the signal's map)
  int level_prev = 0;            ///< motor level of M_(t-1) (its turn group's)
  int drive_level_prev = sim::kStopLevel;  ///< drive level of M_(t-1) (a mobile robot; else kStopLevel)

  // Several banks (docs/how-to/senses.md): P holds only the predicted ones, so S_t is gathered into P's
  // layout.
  std::span<const float> s_target;  ///< this step's S_t in P's layout (S_t itself, or s_gathered): set by
                                    ///< compare_step, what step 6 learns toward and the signals compare
  std::vector<float> s_gathered;    ///< S_t's predicted banks (empty when P is S)
  std::vector<float> s_prev_p;      ///< S_(t-1)'s predicted banks (empty when P is S)
  bool keeps_error = false;         ///< the `error` sense reads e_last
  std::vector<float> e_last;        ///< E_t = S_t - P_(t-1) over P at the last step (zeros at a leg's first)

  std::unique_ptr<LearnerState> state;  ///< the learner `params.learner` names: its step and own memory
};

/// A learner whose weights come from the network-init stream of run seed `seed` and whose CRBP sampling
/// uses its motor stream. `learning.learner` must name a registered learner, `learning.signal` a registered
/// signal. The network is the paper's robot's (motor_in 1, motor_out 8: one turn group) or a mobile one's
/// (motor_in 2, motor_out 16: turn, then drive; docs/how-to/drives.md), with the value units its learner's
/// entry derives.
Learner make_learner(const LearningParams& learning, const learn::SrnParams& network,
                     const learn::CrbpParams& crbp, const learn::SignalParams& signal, std::uint64_t seed);

/// The same with `signal` in place of the one `learning.signal` names (a signal written elsewhere, such as
/// a Python callable); `signal` must not be null.
Learner make_learner(const LearningParams& learning, const learn::SrnParams& network,
                     const learn::CrbpParams& crbp, std::unique_ptr<learn::Signal> signal,
                     std::uint64_t seed);

/// A leg starts: C is reset to 0.5 [paper] and the previous step is forgotten (docs/model.md, first steps).
void begin_leg_learner(Learner& learner);

/// Steps 2 to 8 at time t, given S_t (step 1), by the learner `learning.learner` names; returns the motor
/// level of M_t for step 9.
inline int learner_step(Learner& learner, const Percept& in, StepInfo& info) {
  return learner.state->step(learner, in, info);
}

/// The paper's steps 2 to 8 (CRBP).
int crbp_step(Learner& learner, const Percept& in, StepInfo& info);

/// Steps 2 and 3, both learners': E_t and the signal's r, tau and interest (r = 0, tau = 0 at a leg's first
/// step, which only acts). Fills info's feedback, tss and interest.
learn::Feedback compare_step(Learner& learner, const Percept& in, StepInfo& info);

/// Step 6 on every step that has a previous one (the learners that learn the prediction on every step, not
/// only when r != 0 as CRBP), then C_t: the prediction pass's hidden pattern (the leg's 0.5 reset at its
/// first step).
void context_step(Learner& learner);

/// Step 8 after M_t is in learner.m, both learners': P_t from M_t, S_t, C_t, then S_t, P_t, M_t become the
/// previous step's. Returns M_t's motor level (its turn group's) and sets info.drive_level (a mobile robot's
/// drive group's, else kStopLevel).
int predict_step(Learner& learner, std::span<const float> s, StepInfo& info);

/// The prediction pass's Min for a motor pattern of turn level `turn` and drive level `drive`, written into
/// `out`: turn / 8, then drive / 8 on a mobile robot. Returns the view of its first motor_in values.
std::span<const float> motor_inputs(const Learner& learner, int turn, int drive,
                                    std::array<float, learn::kMaxMotorIn>& out);

/// Appends what the learner carries across a leg start: its network, the motor stream, the signal, then its
/// LearnerState's part.
void save_learner(const Learner& learner, core::ByteWriter& out);

/// Restores what save_learner wrote into a learner made from the same config; "" or an error.
std::string restore_learner(Learner& learner, core::ByteReader& in);

/// Replaces the learner's weights (and momentum terms) by those of `loaded`, whose sizes must match;
/// "" or an error naming the sizes. The value unit may differ: an actor-critic given a network without one
/// starts with V = 0, a crbp learner given one leaves it out.
std::string adopt_network(Learner& learner, const learn::Srn& loaded);

/// The learner as a controller.
class LearnerController final : public Controller {
 public:
  explicit LearnerController(Learner learner) : learner_(std::move(learner)) {}
  void begin_trial() override { learner_.signal->begin_trial(); }
  void begin_leg() override { begin_leg_learner(learner_); }
  int decide(const Percept& in, StepInfo& info) override { return learner_step(learner_, in, info); }
  const learn::Srn* network() const override { return &learner_.net; }
  const learn::Signal* signal() const override { return learner_.signal.get(); }
  std::span<const float> prediction_used() const override {
    return learner_.compared ? std::span<const float>(learner_.p_used) : std::span<const float>();
  }
  std::span<const float> error_map() const override { return learner_.error_map; }
  std::span<const float> last_error() const override {
    return learner_.keeps_error ? std::span<const float>(learner_.e_last) : std::span<const float>();
  }
  std::string adopt_network(const learn::Srn& loaded) override {
    if (std::string e = agent::adopt_network(learner_, loaded); !e.empty()) return e;
    return learner_.state->adopt_own_tensors(loaded.extra);
  }
  std::vector<learn::NamedTensor> own_tensors() const override { return learner_.state->own_tensors(); }
  std::string first_non_finite() const override;
  void save(core::ByteWriter& out) const override { save_learner(learner_, out); }
  std::string restore(core::ByteReader& in) override { return restore_learner(learner_, in); }
  const Learner& learner() const { return learner_; }

 private:
  Learner learner_;
};

}  // namespace autotelic::agent
