#pragma once
// Trials and legs: who turns the developing robot, and the run of a whole experiment, one trial at a time
// so that a run can stop at a trial boundary, be checkpointed and go on.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/learn/reinforcement.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/run/config.hpp"
#include "autotelic/run/measures.hpp"
#include "autotelic/run/recording.hpp"
#include "autotelic/run/world.hpp"

namespace autotelic::run {

/// What a controller reports about one step, for the measures.
struct StepInfo {
  bool has_feedback = false;  ///< r and tau were computed (the learner)
  int r = 0;
  double tau = 0.0;
  bool has_prediction = false;  ///< a prediction P_(t-1) existed, so tss is set
  double tss = 0.0;             ///< sum over P of (S_t - P_(t-1))^2
  learn::Centroid centroid;     ///< the centroid of the step-2 map (absent when none), for recordings
};

/// Chooses the developing robot's motor level from what it sees.
class Controller {
 public:
  virtual ~Controller() = default;
  /// A leg starts: the decoy was put back due north.
  virtual void begin_leg() = 0;
  /// Given S_t (step 1 done), the motor level 0..8 to perform at step 9. Never allocates.
  virtual int decide(const core::Image& s, StepInfo& info) = 0;
  /// The controller's network, if it has one.
  virtual const learn::Srn* network() const { return nullptr; }
  /// P_(t-1) until decide() replaces it; empty for a controller that does not predict.
  virtual std::span<const float> prediction() const { return {}; }
  /// The step-2 map (E_t) of the last decide(); empty for a controller without one.
  virtual std::span<const float> error_map() const { return {}; }
  /// Takes the weights of a saved network; "" or why not (no network, other sizes).
  virtual std::string adopt_network(const learn::Srn&) { return "this controller has no network"; }
  /// Appends what the controller carries from one trial to the next (a leg start forgets the rest).
  virtual void save(core::ByteWriter& out) const = 0;
  /// Restores what save() wrote; returns "" or what is wrong with the bytes.
  virtual std::string restore(core::ByteReader& in) = 0;
};

/// The controller `config.run.controller` names, set up from the run's seed.
std::unique_ptr<Controller> make_controller(const Config& config);

/// A run in progress: everything needed to run its next trial.
struct RunState {
  Config config;
  World world;
  std::unique_ptr<Controller> controller;
  std::vector<TrialRecord> trials;  ///< the trials done so far, in order
  std::vector<core::Image> frames;  ///< the first `frames` camera images, filled as steps go
  long long steps_done = 0;         ///< steps of the trials done
  Recording recording;              ///< the steps of the trials record.trials names, sized at the start
};

/// One step as a live view sees it, right after step 9; the pointers are valid during the call only.
struct StepView {
  int trial = 0;                             ///< trial number, from 1
  int trials_total = 0;                      ///< config.run.trials
  int step_in_trial = 0;                     ///< from 1
  const core::Image* s = nullptr;            ///< S_t
  std::span<const float> map;                ///< E_t (the signal's map) if info->has_prediction; may be empty
  const StepInfo* info = nullptr;            ///< r, tau, whether P_(t-1) existed, the map's centroid
  int level = 0;                             ///< motor level performed at step 9
  const TrialMeasures* measures = nullptr;   ///< this trial so far
  std::span<const TrialRecord> trials_done;  ///< the finished trials
};

/// How to run, beyond the config.
struct RunOptions {
  int frames = 0;  ///< keep the camera images of the first this many steps
  std::function<void(int trials_done, int trials_total)> on_trial;  ///< progress, called between trials
  /// Called after every step when set (never in a normal run): returning true ends the trial there.
  std::function<bool(const RunState& state, int step_in_trial)> after_step;
  /// The live view (run/live.hpp): called after every step when set; null by default.
  std::function<void(const StepView& step)> on_step{};
};

/// A run at its start: world laid out, controller made, no trial done.
RunState start_run(const Config& config, const RunOptions& options);

/// Runs the next trial (number trials.size() + 1). Returns false when after_step ended it early.
bool run_trial(RunState& state, const RunOptions& options);

/// True when every trial of the config is done.
inline bool run_finished(const RunState& s) {
  return static_cast<int>(s.trials.size()) >= s.config.run.trials;
}

/// What a run produces.
struct RunResult {
  std::vector<TrialRecord> trials;
  std::vector<core::Image> frames;    ///< the first RunOptions::frames camera images
  std::optional<learn::Srn> network;  ///< the trained network at the end (learner runs)
  Recording recording;                ///< the recorded trials (record.trials)
};

/// Runs config.run.trials trials with the controller the config names.
RunResult run_experiment(const Config& config, const RunOptions& options);

/// The developing robot's first heading for `config` (seeded, SPEC.md Trials).
double initial_heading_rad(const Config& config);

}  // namespace autotelic::run
