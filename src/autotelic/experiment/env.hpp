#pragma once
// An environment for an agent written elsewhere (python/'s ArenaEnv and VectorArenaEnv): a run
// whose controller performs the caller's action, stepped by experiment::step, and a reward made of weighted
// parts: the paper's score, or any signal of the registry read from a curiosity module beside the world
// (learn/curiosity.hpp). An episode is one trial; it is truncated at the trial's end, never terminated.
//
// After each step the observation is what the action led to: observe_ahead does the next step's step 1
// (at a trial's end, where no next step follows, the frame is rendered from a copy of the world stream).
// The observation is S_t, every bank of the config's senses (docs/how-to/senses.md; the camera image alone in
// the paper): sim::sensed(run->world). The curiosity module reads all of S and predicts its predicted
// banks; the `error` sense shows the module's E_(t-1) (zeros without a module, and at a leg's start).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "autotelic/agent/external.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/curiosity.hpp"

namespace autotelic::experiment {

/// One weighted part of a reward: "score" (the paper's score of the new frame: 1 - min(1, |bearing| /
/// half-fov) while the leg body is in view, else 0), "none" (0), or a signal of the registry.
struct RewardTerm {
  std::string name;
  double weight = 1.0;
};

/// "" when every term names "score", "none" or a registered signal and every weight is finite, else a
/// message naming the first that does not ("reward: ...").
std::string check_reward(std::span<const RewardTerm> terms);

/// The same, and a reward `config`'s world can give: no signal that reads the camera image alone (rnd,
/// learning-progress) when its senses are more than the camera ("reward: ... senses = [...]"), and no part
/// that reads the score ("score", external-score) in a world without a leg body, where it is 0 on every step.
std::string check_reward(std::span<const RewardTerm> terms, const Config& config);

/// The reward of an env of `config` given none: "score" where a body carries the legs (the paper's moving
/// decoy); in a world without one, where the score is 0 on every step, what the config's learner is rewarded
/// by: its learning.signal (a mix: the parts of its [signal.mix], with their weights).
std::vector<RewardTerm> default_reward(const Config& config);

/// What one step gave, beside the observation (sim::sensed(world)).
struct EnvStep {
  double reward = 0.0;     ///< sum over the parts of weight * part, scaled as the env's reward_scale says
  double interest = 0.0;   ///< the signals' weighted interest (0 without a signal or a comparison)
  double tss = 0.0;        ///< sum over P of (S_(t+1) - P_t)^2 of the module (0 without one or a comparison)
  bool truncated = false;  ///< the trial ended at this step
};

/// One environment: its config (one trial per episode), the reward's parts, the run of the current episode
/// and the curiosity module, which outlives the episodes unless a reset restarts it (ModuleReset).
struct Env {
  Config config;
  double score_weight = 0.0;                          ///< the sum of the "score" parts' weights
  std::vector<learn::CuriosityTerm> curiosity_terms;  ///< the signal parts
  std::unique_ptr<RunState> run;                      ///< the current episode (null before the first reset)
  agent::ActionController* action = nullptr;          ///< run's controller
  std::optional<learn::Curiosity> curiosity;          ///< made by the first reset and each kRestart
  std::uint64_t seed = 0;                             ///< the seed of the last reset
  double half_fov_rad = 0.0;
  bool mobile = false;  ///< robot.mobile: an action is a turn level and a drive level (docs/how-to/drives.md)
  /// The world goes on (docs/python.md): a kKeep reset after an episode's end starts the world's next trial
  /// where the last one left it (the robot, its drives, the food, the world stream), as a run's next trial
  /// starts; a kRestart reset, or one before any episode ended, starts a new world.
  bool continuing = false;
  double episode_return = 0.0;  ///< the sum of the rewards since the last reset
  /// The module's sums over the episode's compared steps (CuriosityStep::compared): at the trial's end its
  /// row's interest_mean and tss are their means, as a learner's run has them (TrialMeasures).
  double interest_sum = 0.0, tss_sum = 0.0;
  int compared_steps = 0;
  EnvStep last;  ///< the last step's (zero after a reset)
  /// How the reward is scaled (learn/reward.hpp): "none" (the raw sum, the default); "interest-std" (each
  /// scalar-route signal part's interest over its own running spread, as the actor-critic and the mix take
  /// it; the score and map-route parts as they are); "return-std" (the raw sum over the running spread of
  /// its discounted return, discount learning.ac.gamma). Rates: learning.ac.reward_rate.
  learn::RewardScaling reward_scale = learn::RewardScaling::kNone;
  learn::RewardScaleParams scale_params;
  learn::RewardScale return_scale;  ///< "return-std": the return's running spread (new at a kRestart reset)
};

/// An environment of `config`'s world (run.controller and run.trials are set aside) with the reward
/// `terms` (check_reward(terms, config) must have passed), scaled by `reward_scale`. It has no episode until
/// reset_env.
Env make_env(const Config& config, const std::vector<RewardTerm>& terms,
             learn::RewardScaling reward_scale = learn::RewardScaling::kNone);

/// What a reset does to the curiosity module and to the reward's scaling.
enum class ModuleReset {
  kKeep,     ///< they keep learning (the module made from the seed if there is none yet): an unseeded reset
             ///< and an autoreset
  kRestart,  ///< made new from the seed: the weights a learner of that run seed starts from, the signals'
             ///< state and the reward's running spreads; the same seed and actions then give the same episode
};

/// A new episode: run seed `seed`'s world at the start of its first trial, observed: S_0 (an env that goes
/// on, reset with kKeep after an episode's end: the same world at its next trial, `seed` unused). The
/// curiosity module is kept or made new as `module` says (made from `seed` if there is none) and begins a leg.
/// Allocates.
void reset_env(Env& env, std::uint64_t seed, ModuleReset module = ModuleReset::kKeep);

/// One time step performing motor level `level` (0..8; checked by the caller) on an env that was reset and
/// whose episode has not ended; a mobile robot also drives at `drive_level` (0..8: backward .. 4 still ..
/// forward; a fixed robot ignores it). At the trial's end its row (run->trials.back()) holds the measures of
/// a run of the world, with the module's interest_mean and tss (NaN without a module or a comparison).
/// Never allocates.
EnvStep step_env(Env& env, int level, int drive_level = sim::kStopLevel);

/// Forgets what the curiosity module learnt: it is made again from the seed of the last reset (the reward's
/// "return-std" spread is kept; a kRestart reset makes both new).
void reset_curiosity(Env& env);

}  // namespace autotelic::experiment
