#pragma once
// Trials and legs: who turns the developing robot, and the run of a whole experiment.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "autotelic/core/image.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/run/config.hpp"
#include "autotelic/run/measures.hpp"

namespace autotelic::run {

/// What a controller reports about one step, for the measures.
struct StepInfo {
  bool has_feedback = false;  ///< r and tau were computed (the learner)
  int r = 0;
  double tau = 0.0;
  bool has_prediction = false;  ///< a prediction P_(t-1) existed, so tss is set
  double tss = 0.0;             ///< sum over P of (S_t - P_(t-1))^2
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
};

/// The controller `config.run.controller` names, set up from the run's seed.
std::unique_ptr<Controller> make_controller(const Config& config);

/// How to run, beyond the config.
struct RunOptions {
  int frames = 0;  ///< keep the camera images of the first this many steps
  std::function<void(int trials_done, int trials_total)> on_trial;  ///< progress, called between trials
};

/// What a run produces.
struct RunResult {
  std::vector<TrialRecord> trials;
  std::vector<core::Image> frames;  ///< the first RunOptions::frames camera images
  std::optional<learn::Srn> network;  ///< the trained network at the end (learner runs)
};

/// Runs config.run.trials trials with the controller the config names.
RunResult run_experiment(const Config& config, const RunOptions& options);

/// The developing robot's first heading for `config` (seeded, SPEC.md Trials).
double initial_heading_rad(const Config& config);

}  // namespace autotelic::run
