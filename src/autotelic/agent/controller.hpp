#pragma once
// Who turns the developing robot: a controller sees the camera image S_t and chooses a motor level. There
// are four: the learner (learner.hpp: the SRN with one of the registered learners of its motor output,
// learners.hpp: `crbp`, the paper's ten steps, or `actor-critic`), the hand-coded tracker (tracker.hpp), the
// hand-coded forager of a mobile robot (forager.hpp), and the external controller (external.hpp), which
// performs the level its caller sets.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/learn/signals/signal.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {

/// The most banks S can have: one per registered sense (sim/senses/registry.hpp).
inline constexpr int kMaxBanks = 4;

/// The most parts a mixed signal can have (learn/signals/signal.hpp), each with its own interest_NAME column
/// in trials.csv.
using learn::kMaxMixParts;

/// What a controller reports about one step, for the measures and observers.
struct StepInfo {
  bool has_feedback = false;  ///< r and tau were computed (the learner)
  int r = 0;
  double tau = 0.0;
  bool has_prediction = false;  ///< a prediction P_(t-1) existed, so tss is set
  double tss = 0.0;             ///< sum over P of (S_t - P_(t-1))^2 (with several banks, of their bank_tss)
  /// The same per predicted bank, in P's order, when S has more than one bank (else unset).
  std::array<double, kMaxBanks> bank_tss{};
  learn::Centroid centroid;   ///< the centroid of the step-2 map (absent when none), for recordings
  double interest = 0.0;      ///< the signal's interest (docs/beyond.md), set with tss (0 without a signal)
  bool has_value = false;     ///< the actor-critic: value is V(S_t, C_t) of the motor pass M_t was drawn
  double value = 0.0;         ///< from, after this step's update (the next step's V(S_(t-1), C_(t-1)))
  bool has_td_error = false;  ///< the actor-critic, from a leg's second step: td_error is delta_t
  double td_error = 0.0;  ///< R_t + gamma V(S_t, C_t) - V(S_(t-1), C_(t-1)), V(S_t, C_t) before the update
  int drive_level = sim::kStopLevel;  ///< the drive group's level 0..8 (a mobile robot; kStopLevel: still)
  /// PPO: an update ended at this step (its rollout was full); its statistics over the update's minibatches
  /// follow (docs/how-to/learners.md).
  bool has_update = false;
  double approx_kl = 0.0;  ///< mean over minibatches of the approximate KL, mean of (ratio - 1) - ln ratio
  double clip_fraction = 0.0;  ///< fraction of the samples whose ratio was outside [1 - clip, 1 + clip]
  double entropy = 0.0;        ///< mean entropy of the policy over the samples (nats)
  /// The signal `mix`: how many parts it has (0 for any other signal) and each part's interest, in part
  /// order (learn/signals/mix.hpp), set with interest.
  int parts = 0;
  std::array<double, learn::kMaxMixParts> part_interest{};
};

/// What a controller is given at step t: S_t (step 1 done), every bank of it, the camera image among them,
/// for external signals only the paper's score of the leg body as S_t shows it, and the robot's well-being.
struct Percept {
  /// The camera alone: S_t is the image.
  Percept(const core::Image& image, double score = 0.0)  // NOLINT: implicit
      : image(image), s(image.view()), leg_body_score(score) {}
  /// S_t of several banks (`s`), and the camera's image for a controller that looks at it (the tracker).
  Percept(const core::Image& image, std::span<const float> s, double score, double wellbeing = 0.0)
      : image(image), s(s), leg_body_score(score), wellbeing(wellbeing) {}
  const core::Image& image;  ///< the camera's image (in S_t when the camera is one of the senses)
  std::span<const float> s;  ///< S_t, every bank in the layout's order
  double leg_body_score;     ///< 1 - min(1, |bearing| / half-fov) while the leg body is in view, else 0
  double wellbeing = 0.0;    ///< W_t (docs/how-to/drives.md): energy - pain - restlessness, weighted; 0 for a
                             ///< robot without drives (what the `drives` signal reads)
};

/// Chooses the developing robot's motor level from what it sees.
class Controller {
 public:
  virtual ~Controller() = default;
  /// A trial starts, before its first leg's begin_leg().
  virtual void begin_trial() {}
  /// A leg starts: the decoy was put back due north.
  virtual void begin_leg() = 0;
  /// Given S_t (step 1 done), the motor level 0..8 to perform at step 9 (the turn group's; a mobile
  /// robot's drive level goes in info.drive_level). Never allocates.
  virtual int decide(const Percept& in, StepInfo& info) = 0;
  /// The controller's network, if it has one.
  virtual const learn::Srn* network() const { return nullptr; }
  /// The controller's signal, if it has one (what its map shows).
  virtual const learn::Signal* signal() const { return nullptr; }
  /// P_(t-1), the prediction the last decide() compared S_t with; empty for a controller that does not
  /// predict or when there was none (a leg's first step).
  virtual std::span<const float> prediction_used() const { return {}; }
  /// The step-2 map (E_t) of the last decide(); empty for a controller without one.
  virtual std::span<const float> error_map() const { return {}; }
  /// E_t = S_t - P_(t-1) over the predicted banks at the last decide() (zeros at a leg's first step), what
  /// the `error` sense shows at t + 1; empty for a controller that does not predict or does not keep it.
  virtual std::span<const float> last_error() const { return {}; }
  /// Its own tensors beside the network (PPO's mlp policy), for network.bin; none for the others.
  virtual std::vector<learn::NamedTensor> own_tensors() const { return {}; }
  /// Takes the weights of a saved network (and its extra tensors); "" or why not (no network, other sizes).
  virtual std::string adopt_network(const learn::Srn&) { return "this controller has no network"; }
  /// The name of the first of its tensors holding a NaN or an infinity, or "" (the run's numeric guard,
  /// after every trial): a controller without weights has none.
  virtual std::string first_non_finite() const { return ""; }
  /// Appends what the controller carries from one trial to the next (a leg start forgets the rest).
  virtual void save(core::ByteWriter& out) const = 0;
  /// Restores what save() wrote; returns "" or what is wrong with the bytes.
  virtual std::string restore(core::ByteReader& in) = 0;
};

}  // namespace autotelic::agent
