#pragma once
// The per-trial measures of docs/model.md (Measures): score, bearing_score, visible, tss, and the mix of r
// and tau.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "autotelic/agent/controller.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/sim/camera.hpp"

namespace autotelic::experiment {

/// The paper's score of one step (docs/model.md, Measures): 1 - min(1, |bearing| / half-fov) while the leg
/// body is in view, else 0. The trial's score is its mean over the in-view steps; external-score's interest.
inline double step_score(double bearing_rad, bool in_view, double half_fov_rad) {
  return in_view ? 1.0 - std::min(1.0, std::abs(bearing_rad) / half_fov_rad) : 0.0;
}

/// Where the robot looked at one body over a trial (docs/how-to/run-folder.md), fractions of the trial's
/// steps.
struct BodyMeasures {
  double in_view = 0.0;    ///< any part of it in view
  double centred = 0.0;    ///< |bearing of its centre| < 15 degrees (the central quarter of the view)
  double attention = 0.0;  ///< the in-view body nearest the view's centre, and |bearing| < 30 degrees
};

/// One row of trials.csv.
struct TrialRecord {
  int trial = 0;       ///< from 1
  int steps = 0;       ///< steps in both legs
  double score = 0.0;  ///< mean over in-view steps of 1 - min(1, |bearing| / half-fov); 0 if never in view
  double bearing_score = 0.0;  ///< mean over all steps of 1 - |bearing| / 180 degrees
  double visible = 0.0;        ///< fraction of steps with the moving decoy in view
  /// mean over predicted steps of sum (S_t - P_(t-1))^2
  double tss = std::numeric_limits<double>::quiet_NaN();
  int reward_pos = 0;          ///< steps with r = +1
  int reward_neg = 0;          ///< steps with r = -1
  int reward_zero = 0;         ///< steps with r = 0 (no learning)
  double tau_mean = 0.0;       ///< mean temperature used at step 7
  double interest_mean = 0.0;  ///< mean over the signal's steps of its interest (0 for none; docs/beyond.md)
  bool has_value = false;      ///< an actor-critic's trial: value_mean and td_error_mean are set
  double value_mean = 0.0;     ///< mean over the trial's steps of V(S_t, C_t)
  double td_error_mean = 0.0;  ///< mean over the steps with a TD error of delta_t
  int banks = 0;  ///< predicted banks with a tss of their own (0 with the camera alone: tss is the camera's)
  std::array<double, agent::kMaxBanks> bank_tss{};   ///< per predicted bank, in P's order: tss over its cells
  int bodies = 0;                                    ///< the world's bodies, in camera order
  std::array<BodyMeasures, sim::kMaxBodies> body{};  ///< body[0 .. bodies)
  bool has_drives = false;     ///< a robot with drives (docs/drives.md): energy_mean .. restless_mean are set
  double energy_mean = 0.0;    ///< mean over the trial's steps of the energy, in [0, 1]
  double energy_min = 0.0;     ///< the least energy of the trial's steps
  double starving = 0.0;       ///< fraction of the trial's steps at energy 0
  int bumps = 0;               ///< steps spent pushing against a wall or a body
  int meals = 0;               ///< food eaten
  double distance_m = 0.0;     ///< m driven over the trial
  double restless_mean = 0.0;  ///< mean over the trial's steps of the restlessness, in [0, 1]
  int parts = 0;               ///< parts of a mixed signal with an interest of their own (0: no mix)
  /// per part, in the mix's order: its interest_mean
  std::array<double, agent::kMaxMixParts> part_interest{};
  /// a PPO run's trial (its learner's entry has ppo_columns): ppo_value_mean .. ppo_entropy are set
  bool has_ppo = false;
  double ppo_value_mean = 0.0;  ///< mean over the trial's steps of V (StepInfo::value)
  /// the means over the PPO updates that ended in the trial, each update weighted alike (NaN for a trial in
  /// which none ended): approximate KL, fraction of samples clipped, policy entropy (nats)
  double ppo_approx_kl = std::numeric_limits<double>::quiet_NaN();
  double ppo_clip_fraction = std::numeric_limits<double>::quiet_NaN();
  double ppo_entropy = std::numeric_limits<double>::quiet_NaN();
};

/// The paper's measures as an observer: sums over the steps of one trial (no allocation), written into the
/// trial's row at its end and cleared for the next.
class TrialMeasures final : public Observer {
 public:
  /// `banks`: how many predicted banks have a tss of their own (0: the camera alone); `ppo`: the rows have
  /// the PPO measures (experiment::has_ppo_measures).
  explicit TrialMeasures(double half_fov_rad, int banks = 0, bool ppo = false)
      : half_fov_rad_(half_fov_rad), banks_(banks), ppo_(ppo) {}

  void on_step(const RunState&, const StepView& v) override {
    add_view(v.decoy_bearing_rad, v.decoy_in_view);
    if (v.info->has_feedback) add_feedback(v.info->r, v.info->tau);
    if (v.info->has_prediction) {
      add_tss(v.info->tss, v.info->interest);
      for (int k = 0; k < banks_; ++k)
        bank_tss_sum_[static_cast<std::size_t>(k)] += v.info->bank_tss[static_cast<std::size_t>(k)];
      parts_ = v.info->parts;
      for (int k = 0; k < parts_; ++k)
        part_sum_[static_cast<std::size_t>(k)] += v.info->part_interest[static_cast<std::size_t>(k)];
    }
    if (v.info->has_value) add_value(v.info->value);
    if (v.info->has_td_error) add_td_error(v.info->td_error);
    if (v.info->has_update) add_update(v.info->approx_kl, v.info->clip_fraction, v.info->entropy);
  }
  void on_trial_end(const RunState&, TrialRecord& row) override {
    finish(row);
    *this = TrialMeasures(half_fov_rad_, banks_, ppo_);
  }

  /// Adds one observed step: the decoy's bearing from the heading and whether any of it is in view.
  void add_view(double bearing_rad, bool in_view) {
    ++steps_;
    const double b = std::abs(bearing_rad);
    bearing_sum_ += 1.0 - b / core::kPi;
    if (in_view) {
      ++visible_;
      score_sum_ += step_score(b, true, half_fov_rad_);
    }
  }
  /// Adds the learner's feedback of one step: r, and tau used at step 7.
  void add_feedback(int r, double tau) {
    (r > 0 ? reward_pos_ : r < 0 ? reward_neg_ : reward_zero_) += 1;
    tau_sum_ += tau;
  }
  /// Adds the squared prediction error of a step that had a prediction, and the signal's interest then.
  void add_tss(double tss, double interest = 0.0) {
    tss_sum_ += tss;
    interest_sum_ += interest;
    ++tss_steps_;
  }

  /// Adds the actor-critic's V(S_t, C_t) of one step.
  void add_value(double value) {
    value_sum_ += value;
    ++value_steps_;
  }
  /// Adds the actor-critic's TD error of one step.
  void add_td_error(double delta) {
    td_sum_ += delta;
    ++td_steps_;
  }

  /// Adds the statistics of a PPO update that ended at this step.
  void add_update(double approx_kl, double clip_fraction, double entropy) {
    kl_sum_ += approx_kl;
    clip_sum_ += clip_fraction;
    entropy_sum_ += entropy;
    ++updates_;
  }

  /// Writes the measures of the steps so far into `r` (its trial and steps are left alone).
  void finish(TrialRecord& r) const {
    r.score = visible_ > 0 ? score_sum_ / visible_ : 0.0;
    r.bearing_score = steps_ > 0 ? bearing_sum_ / steps_ : 0.0;
    r.visible = steps_ > 0 ? static_cast<double>(visible_) / steps_ : 0.0;
    if (tss_steps_ > 0) r.tss = tss_sum_ / tss_steps_;
    r.interest_mean = tss_steps_ > 0 ? interest_sum_ / tss_steps_ : 0.0;
    r.reward_pos = reward_pos_;
    r.reward_neg = reward_neg_;
    r.reward_zero = reward_zero_;
    const int fed = reward_pos_ + reward_neg_ + reward_zero_;
    r.tau_mean = fed > 0 ? tau_sum_ / fed : 0.0;
    r.has_value = value_steps_ > 0;
    r.value_mean = value_steps_ > 0 ? value_sum_ / value_steps_ : 0.0;
    r.td_error_mean = td_steps_ > 0 ? td_sum_ / td_steps_ : 0.0;
    r.has_ppo = ppo_;
    r.ppo_value_mean = r.value_mean;
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    r.ppo_approx_kl = updates_ > 0 ? kl_sum_ / updates_ : kNone;
    r.ppo_clip_fraction = updates_ > 0 ? clip_sum_ / updates_ : kNone;
    r.ppo_entropy = updates_ > 0 ? entropy_sum_ / updates_ : kNone;
    r.banks = banks_;
    for (int k = 0; k < banks_; ++k) {
      r.bank_tss[static_cast<std::size_t>(k)] = tss_steps_ > 0
                                                    ? bank_tss_sum_[static_cast<std::size_t>(k)] / tss_steps_
                                                    : std::numeric_limits<double>::quiet_NaN();
    }
    r.parts = parts_;
    for (int k = 0; k < parts_; ++k) {
      r.part_interest[static_cast<std::size_t>(k)] =
          tss_steps_ > 0 ? part_sum_[static_cast<std::size_t>(k)] / tss_steps_ : 0.0;
    }
  }
  /// The steps added so far.
  int steps() const { return steps_; }

 private:
  double half_fov_rad_;
  int banks_ = 0;
  std::array<double, agent::kMaxBanks> bank_tss_sum_{};
  int parts_ = 0;  ///< a mixed signal's parts (0: none)
  std::array<double, agent::kMaxMixParts> part_sum_{};
  int steps_ = 0, visible_ = 0, tss_steps_ = 0;
  int reward_pos_ = 0, reward_neg_ = 0, reward_zero_ = 0;
  double score_sum_ = 0.0, bearing_sum_ = 0.0, tss_sum_ = 0.0, tau_sum_ = 0.0, interest_sum_ = 0.0;
  int value_steps_ = 0, td_steps_ = 0;
  double value_sum_ = 0.0, td_sum_ = 0.0;
  bool ppo_ = false;
  int updates_ = 0;  ///< PPO updates that ended in the trial
  double kl_sum_ = 0.0, clip_sum_ = 0.0, entropy_sum_ = 0.0;
};

/// The measures per body as an observer: counts over the steps of one trial (no allocation), written into
/// the trial's row at its end. A body away for the trial (appear_trial, vanish_trial) counts nowhere.
class BodyAttention final : public Observer {
 public:
  static constexpr double kCentredRad = core::deg_to_rad(15.0);
  static constexpr double kAttendedRad = core::deg_to_rad(30.0);

  void on_step(const RunState&, const StepView& v) override {
    const sim::World& w = *v.world;
    const int n = static_cast<int>(w.state.bodies.size());
    bodies_ = n;
    ++steps_;
    int nearest = -1;
    double nearest_abs = 0.0;
    for (int b = 0; b < n; ++b) {
      if (!w.state.bodies[b].present) continue;
      const double bearing = std::abs(w.frame.bearing_rad[b]);
      if (bearing < kCentredRad) ++centred_[b];
      if (!w.frame.in_view[b]) continue;
      ++in_view_[b];
      if (nearest < 0 || bearing < nearest_abs) {
        nearest = b;
        nearest_abs = bearing;
      }
    }
    if (nearest >= 0 && nearest_abs < kAttendedRad) ++attention_[nearest];
  }
  void on_trial_end(const RunState&, TrialRecord& row) override {
    row.bodies = bodies_;
    for (int b = 0; b < bodies_; ++b) {
      const double n = steps_ > 0 ? static_cast<double>(steps_) : 1.0;
      row.body[b] = {in_view_[b] / n, centred_[b] / n, attention_[b] / n};
    }
    *this = BodyAttention();
  }

 private:
  int bodies_ = 0, steps_ = 0;
  std::array<int, sim::kMaxBodies> in_view_{}, centred_{}, attention_{};
};

/// The drives' measures per trial as an observer (docs/how-to/drives.md): the drives as each step saw them
/// (energy's mean and least, the share of steps starving at energy 0, restlessness's mean), and what the
/// robot did in the trial's steps (bumps, meals, distance: the arena's totals at the trial's end less those
/// at its first step). No allocation.
class DriveMeasures final : public Observer {
 public:
  void on_step(const RunState&, const StepView& v) override {
    const sim::ArenaState& a = v.world->state;
    if (steps_ == 0) start_ = a.totals;
    ++steps_;
    energy_sum_ += a.drives.energy;
    energy_min_ = std::min(energy_min_, a.drives.energy);
    starving_ += a.drives.energy <= 0.0 ? 1 : 0;
    restless_sum_ += a.drives.restless;
  }
  void on_trial_end(const RunState& s, TrialRecord& row) override;

 private:
  int steps_ = 0, starving_ = 0;
  double energy_sum_ = 0.0, restless_sum_ = 0.0;
  double energy_min_ = std::numeric_limits<double>::infinity();
  sim::RobotTotals start_;
};

}  // namespace autotelic::experiment
