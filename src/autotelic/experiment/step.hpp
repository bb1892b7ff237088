#pragma once
// The open step: a run's whole state in one RunState, and experiment::step(RunState&) that advances it by one
// time step (the paper's steps 1 to 10). A trial, a run, the session, the benchmarks, the tests and the
// Python bindings all drive this same function; the caller drives, the library steps.
//
// Everything that watches a run (the measures, the recording, the frames, the live view, a checkpoint at a
// trial boundary) is an Observer in RunState::observers, called at named points:
//   on_leg_start  a leg starts (the leg body is back due north, the controller has forgotten the last leg)
//   on_step       after steps 1 to 8, before step 9 acts: S_t, P_(t-1), E_t, r, tau and the level are known
//                 and the world is as S_t saw it
//   on_trial_end  the trial's last step is done: each observer fills its columns of the trial's row
//   on_trial_done the row is in RunState::trials: a trial boundary (checkpoints go here)

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "autotelic/agent/controller.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/sim/world.hpp"

namespace autotelic::experiment {

/// A run in progress: everything needed to go on from here.
struct RunState {
  Config config;
  sim::World world;
  core::Rng world_rng{0};                         ///< the run's world stream (sim::step's behaviours)
  std::unique_ptr<agent::Controller> controller;  ///< who turns the robot
  std::unique_ptr<TrialMeasures> measures;        ///< the paper's per-trial measures, the first observer
  std::unique_ptr<BodyAttention> attention;       ///< the measures per body, the second
  std::unique_ptr<DriveMeasures> drives;  ///< the drives' measures, the third (a mobile robot or drives on)
  std::vector<TrialRecord> trials;        ///< the trials done so far, in order
  int trials_before =
      0;  ///< trials of the world before trials' first (an env that goes on: experiment/env.hpp)
  long long steps_done = 0;  ///< steps of the run so far
  bool in_trial = false;     ///< a trial has started and not ended
  int step_in_trial = 0;     ///< steps of the current trial so far
  bool observed = false;     ///< step 1 of the next step is done (observe_ahead): world.frame shows S_t
  std::vector<Observer*> observers;  ///< called in order; measures first; not owned
};

/// What a step reached.
enum class Boundary {
  kNone,      ///< the leg goes on
  kLegEnd,    ///< the first leg ended; the next step starts the second
  kTrialEnd,  ///< the trial ended and its row is in RunState::trials
};

/// The controller `config.run.controller` names, set up from the run's seed.
std::unique_ptr<agent::Controller> make_controller(const Config& config);

/// Whether a run's trials carry the PPO measures (ppo_value_mean .. ppo_entropy): its controller learns
/// and its learner's entry has ppo_columns (agent/learners.hpp).
bool has_ppo_measures(const Config& config);

/// A run at its start: world laid out, controller made, no trial done; `observers` holds the measures.
RunState start_run(const Config& config);

/// One time step: starts a trial (and its first leg) when none is running, then steps 1 to 9, then step 10
/// (the leg or the trial ends when the leg body reached due south). Never allocates.
Boundary step(RunState& state);

/// Step 1 of the next step, done now: world.frame shows S_(t+1), drawn from the world stream as the next
/// step() would draw it, and that step() uses it rather than observing again (the same bits either way).
/// For a caller that reads what an action led to (the environments of python/): one render, not two.
/// Only inside a trial (the next step continues it); nothing may change the world before that step().
void observe_ahead(RunState& state);

/// Steps until the current (or next) trial ends.
void run_trial(RunState& state);

/// Runs trials until every trial of the config is done (run_trial again and again).
void run_to_end(RunState& state);

/// True when every trial of the config is done.
/// The number of the trial going on or next, from 1.
inline int current_trial(const RunState& s) {
  return s.trials_before + static_cast<int>(s.trials.size()) + 1;
}

inline bool run_finished(const RunState& s) {
  return static_cast<int>(s.trials.size()) >= s.config.run.trials;
}

/// The developing robot's first heading for `config` and the world stream after drawing it (docs/model.md
/// Trials).
double initial_heading_rad(const Config& config, core::Rng& world);

}  // namespace autotelic::experiment
