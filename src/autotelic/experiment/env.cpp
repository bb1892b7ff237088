#include "autotelic/experiment/env.hpp"

#include <array>
#include <cmath>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::experiment {

std::string check_reward(std::span<const RewardTerm> terms) {
  if (terms.empty()) return "reward: no part given (\"none\" gives 0)";
  for (const RewardTerm& t : terms) {
    if (t.name != "score" && t.name != "none" && learn::find_signal(t.name) == nullptr) {
      return "reward: unknown \"" + t.name +
             "\"; expected \"score\", \"none\" or a signal: " + learn::signal_names();
    }
    if (t.name == "mix") return "reward: \"mix\" is not a reward part; list the signals it would mix instead";
    if (!std::isfinite(t.weight)) return "reward: the weight of \"" + t.name + "\" is not finite";
  }
  return "";
}

std::string check_reward(std::span<const RewardTerm> terms, const Config& config) {
  if (std::string e = check_reward(terms); !e.empty()) return e;
  if (!sim::has_leg_body(config.world)) {
    // The score is the leg body's (the paper's moving decoy): without one it is 0 on every step.
    const auto reads_score = [](const std::string& name) {
      const learn::SignalEntry* entry = learn::find_signal(name);
      return name == "score" || (entry != nullptr && entry->reads_score);
    };
    for (const RewardTerm& t : terms) {
      if (!reads_score(t.name)) continue;
      const learn::SignalEntry* own = learn::find_signal(config.learning.signal);
      std::string instead = "another reward";
      if (own != nullptr && own->mixes) {
        instead += ", such as the config's [signal.mix] parts as a dict of names to weights";
      } else if (own != nullptr && !reads_score(config.learning.signal)) {
        instead += ", such as the config's learning.signal \"" + config.learning.signal + "\"";
      }
      return "reward: \"" + t.name +
             "\" reads the score of the body that carries the legs, and this world has none (no "
             "body.NAME.carries_legs): it would be 0 on every step; give " +
             instead;
    }
  }
  if (sim::camera_alone(config.senses)) return "";
  for (const RewardTerm& t : terms) {
    const learn::SignalEntry* entry = learn::find_signal(t.name);
    if (entry == nullptr || !entry->camera_only) continue;
    std::string listed;
    for (const std::string& n : config.senses.names) listed += (listed.empty() ? "\"" : ", \"") + n + "\"";
    return "reward: \"" + t.name + "\" reads the camera image alone, not senses = [" + listed +
           "] (use senses = [\"camera\"] or another signal)";
  }
  return "";
}

std::vector<RewardTerm> default_reward(const Config& config) {
  if (sim::has_leg_body(config.world)) return {{"score", 1.0}};
  const learn::SignalEntry* own = learn::find_signal(config.learning.signal);
  if (own == nullptr || !own->mixes) return {{config.learning.signal, 1.0}};
  std::vector<RewardTerm> parts;
  for (const auto& [name, weight] : config.signal.mix.parts) parts.push_back({name, weight});
  return parts;
}

namespace {

learn::Curiosity make_module(const Env& env) {
  learn::Curiosity cur =
      learn::make_curiosity(env.config.network, env.config.learning.eta_predict, env.config.signal,
                            env.curiosity_terms, env.seed, env.config.learning.banks);
  if (env.reward_scale == learn::RewardScaling::kInterestStd)
    cur.scaling = learn::RewardScaling::kInterestStd;
  cur.scale_params = env.scale_params;
  return cur;
}

// The `error` sense of the observation: the module's E_(t-1) (zeros without one or at a leg's start).
void fill_error(Env& env) {
  sim::World& world = env.run->world;
  if (world.error_bank < 0) return;
  sim::fill_error_bank(
      world, env.curiosity ? std::span<const float>(env.curiosity->error) : std::span<const float>());
}

}  // namespace

Env make_env(const Config& config, const std::vector<RewardTerm>& terms, learn::RewardScaling reward_scale) {
  AUTOTELIC_ASSERT(check_reward(terms, config).empty());
  Env env;
  env.reward_scale = reward_scale;
  env.scale_params = {.rate = config.learning.ac.reward_rate, .gamma = config.learning.ac.gamma};
  env.config = config;
  env.config.run.trials = 1;                // an episode is one trial
  env.config.run.controller = "handcoded";  // replaced by the action controller at each reset
  env.half_fov_rad = core::deg_to_rad(0.5 * config.camera.fov_deg);
  env.mobile = config.world.mobile.mobile;
  for (const RewardTerm& t : terms) {
    if (t.name == "score") {
      env.score_weight += t.weight;
    } else if (t.name != "none") {
      env.curiosity_terms.push_back({t.name, t.weight});
    }
  }
  return env;
}

void reset_env(Env& env, std::uint64_t seed, ModuleReset module) {
  const bool goes_on = env.continuing && module == ModuleReset::kKeep && env.run && !env.run->trials.empty();
  if (goes_on) {
    // The world's next trial: its row is the next, the world stream and the state are the last trial's.
    env.run->trials_before += static_cast<int>(env.run->trials.size());
    env.run->trials.clear();
  } else {
    env.seed = seed;
    env.config.run.seed = seed;
    env.run = std::make_unique<RunState>(start_run(env.config));
    auto action = std::make_unique<agent::ActionController>();
    env.action = action.get();
    env.run->controller = std::move(action);
  }
  // Who is there in the trial, as the first step() will say; S_0 from a copy of the world stream, since the
  // first step() starts the trial (and renders again) before it observes.
  sim::World& world = env.run->world;
  sim::start_trial(env.config.world, world.state, current_trial(*env.run));
  core::Rng copy = env.run->world_rng;
  sim::observe(world, copy);
  if (module == ModuleReset::kRestart) {
    // Everything the reward depends on begins again from the seed: the module (its weights, its signals'
    // state, the interest-std spreads) and the return-std spread.
    if (!env.curiosity_terms.empty()) env.curiosity = make_module(env);
    env.return_scale = {};
  }
  if (!env.curiosity_terms.empty() && !env.curiosity) env.curiosity = make_module(env);
  if (env.curiosity) {  // the episode is a trial
    learn::begin_trial_curiosity(*env.curiosity);
    learn::begin_leg_curiosity(*env.curiosity);
  }
  fill_error(env);
  if (!goes_on) learn::begin_episode(env.return_scale);  // a world that goes on has one discounted return
  env.episode_return = 0.0;
  env.interest_sum = env.tss_sum = 0.0;
  env.compared_steps = 0;
  env.last = {};
}

EnvStep step_env(Env& env, int level, int drive_level) {
  AUTOTELIC_ASSERT(env.run && env.run->trials.empty());
  RunState& run = *env.run;
  sim::World& world = run.world;
  if (!env.mobile) drive_level = sim::kStopLevel;
  if (env.curiosity) {
    // Min: the turn level's input, and a mobile robot's drive level's (the learner's motor_inputs)
    const std::array<float, learn::kMaxMotorIn> min{sim::motor_input(level), sim::motor_input(drive_level)};
    const std::size_t units = static_cast<std::size_t>(env.curiosity->net.params.motor_in);
    learn::predict(*env.curiosity, std::span<const float>(min.data(), units), level, sim::sensed(world));
  }
  env.action->set_level(level);
  env.action->set_drive_level(drive_level);
  const Boundary b = step(run);  // steps 1 to 10, the action at step 9
  if (b == Boundary::kTrialEnd) {
    core::Rng copy = run.world_rng;  // the trial's last frame; no step follows it
    sim::observe(world, copy);
  } else {
    observe_ahead(run);  // S_(t+1), the next step's step 1
  }
  // the world jumped to the next leg's start: nothing to compare, and no error to show
  if (env.curiosity && b == Boundary::kLegEnd) learn::begin_leg_curiosity(*env.curiosity);
  fill_error(env);  // E_t into S_(t+1), before the module compares S_(t+1) with P_t
  EnvStep out;
  out.truncated = b == Boundary::kTrialEnd;
  const double score =  // the new frame's: the "score" part, and external-score's interest
      step_score(sim::seen_decoy_bearing_rad(world), sim::decoy_in_view(world), env.half_fov_rad);
  out.reward = env.score_weight * score;
  if (env.curiosity) {
    learn::Curiosity& cur = *env.curiosity;
    if (b != Boundary::kLegEnd) {
      // W_(t+1) for the drives signal: the well-being the action led to
      const learn::CuriosityStep c =
          learn::observe(cur, sim::sensed(world), score, world.state.drives.wellbeing);
      out.reward += c.reward;
      out.interest = c.interest;
      out.tss = c.tss;
      if (c.compared) {
        env.interest_sum += c.interest;
        env.tss_sum += c.tss;
        ++env.compared_steps;
      }
    }
  }
  if (out.truncated && env.compared_steps > 0) {
    // The trial's row was written inside step(), before this last comparison: the module's means go in now.
    TrialRecord& row = run.trials.back();
    row.interest_mean = env.interest_sum / env.compared_steps;
    row.tss = env.tss_sum / env.compared_steps;
  }
  if (env.reward_scale == learn::RewardScaling::kReturnStd)
    out.reward = learn::scale_reward(env.reward_scale, env.scale_params, env.return_scale, out.reward);
  env.episode_return += out.reward;
  env.last = out;
  return out;
}

void reset_curiosity(Env& env) {
  if (!env.curiosity) return;
  env.curiosity = make_module(env);
  learn::begin_trial_curiosity(*env.curiosity);
  learn::begin_leg_curiosity(*env.curiosity);
}

}  // namespace autotelic::experiment
