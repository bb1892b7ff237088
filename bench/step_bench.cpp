// The full step of the developing robot as a run steps it: experiment::step (world, camera, the signal, both
// backprop passes and both forward passes, the paper's steps 1 to 10, and the per-trial measures), on the
// paper's scenes.

#include <benchmark/benchmark.h>

#include "autotelic/agent/learners.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "scenes.hpp"

using namespace autotelic;

namespace {

// A run of the scene that never ends within the benchmark, recording nothing.
experiment::RunState endless_run(const experiment::Config& scene) {
  experiment::Config c = scene;
  c.run.trials = 100000000;
  c.record.trials = {""};
  return experiment::start_run(c);
}

void full_step(benchmark::State& state, const experiment::Config& scene) {
  experiment::RunState run = endless_run(scene);
  long long trials = 0;
  for (auto _ : state) {
    trials += experiment::step(run) == experiment::Boundary::kTrialEnd;
  }
  long long learned = 0, steps = 0;
  for (const experiment::TrialRecord& t : run.trials) {
    learned += t.reward_pos + t.reward_neg;
    steps += t.steps;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["learning_fraction"] = steps > 0 ? static_cast<double>(learned) / steps : 0.0;
  state.counters["trials"] = static_cast<double>(trials);
}

void BM_FullStepInternal(benchmark::State& state) { full_step(state, scenes::paper_internal()); }
void BM_FullStepExternal(benchmark::State& state) { full_step(state, scenes::paper_external()); }
void BM_FullStepHandcoded(benchmark::State& state) { full_step(state, scenes::handcoded()); }

// The full step of paper-internal with another signal in place of the paper's error-centroid (docs/beyond.md).
void full_step_signal(benchmark::State& state, const char* signal) {
  experiment::Config c = scenes::paper_internal();
  c.learning.signal = signal;
  full_step(state, c);
}

// The full step of paper-internal (error-centroid) with each learner (targets: the actor-critic at most
// 1.3x crbp's; PPO's srn policy at most 3x, its update amortised over the rollout; the mlp's for the figure).
void full_step_learner(benchmark::State& state, const char* learner, learn::PpoPolicy policy) {
  experiment::Config c = scenes::paper_internal();
  c.learning.learner = learner;
  c.learning.ppo.policy = policy;
  c.network.value = agent::learner_value_units(learner);
  full_step(state, c);
}

// The full step of configs/sonar.toml (camera + sonar, fused by bearing) against the camera alone in the same
// world (the target: at most 1.15x). Both trained by the paper's error-centroid on crbp.
void BM_FullStepSonar(benchmark::State& state) {
  full_step(state, scenes::load_scene(std::string(AUTOTELIC_CONFIGS) + "/sonar.toml"));
}

// configs/sonar.toml with every other sense too (compass and the error bank as inputs), for the figure.
void BM_FullStepAllSenses(benchmark::State& state) {
  const experiment::ConfigResult r = experiment::load_config(std::string(AUTOTELIC_CONFIGS) + "/sonar.toml",
                                                             {"senses=camera,sonar,heading,error"});
  if (!r.ok()) {
    state.SkipWithError(r.errors.front().c_str());
    return;
  }
  full_step(state, r.config);
}

// The full step of configs/homeostasis.toml (docs/how-to/drives.md): the mobile robot (Mout 16 bits, Min 2), its
// motion, three foods and the drives, trained by the drives signal; against the same world and config with
// the robot fixed at the centre (robot.mobile = false: Mout 8 bits, the foods out of its reach). Target: the
// mobile step at most 1.2x the fixed one.
void full_step_homeostasis(benchmark::State& state, bool mobile) {
  const experiment::ConfigResult r =
      experiment::load_config(std::string(AUTOTELIC_CONFIGS) + "/homeostasis.toml",
                              {mobile ? "robot.mobile=true" : "robot.mobile=false"});
  if (!r.ok()) {
    state.SkipWithError(r.errors.front().c_str());
    return;
  }
  full_step(state, r.config);
}
void BM_FullStepHomeostasis(benchmark::State& state) { full_step_homeostasis(state, true); }
void BM_FullStepHomeostasisFixed(benchmark::State& state) { full_step_homeostasis(state, false); }

// One whole trial (about 360 steps) of the paper's experiment 2, for the per-run figure.
void BM_Trial(benchmark::State& state) {
  experiment::RunState run = endless_run(scenes::paper_internal());
  for (auto _ : state) experiment::run_trial(run);
}

// The numeric guard: one scan of every weight tensor, run after each trial (about 360 steps).
void BM_NumericGuardPerTrial(benchmark::State& state) {
  const experiment::RunState run = endless_run(scenes::paper_internal());
  for (auto _ : state) benchmark::DoNotOptimize(learn::first_non_finite_tensor(*run.controller->network()));
}

}  // namespace

BENCHMARK(BM_FullStepInternal);
BENCHMARK(BM_FullStepExternal);
BENCHMARK(BM_FullStepHandcoded);
BENCHMARK(BM_FullStepSonar);
BENCHMARK(BM_FullStepAllSenses);
BENCHMARK(BM_FullStepHomeostasis);
BENCHMARK(BM_FullStepHomeostasisFixed);
BENCHMARK_CAPTURE(full_step_signal, error_centroid, "error-centroid");
BENCHMARK_CAPTURE(full_step_signal, error_magnitude_centroid, "error-magnitude-centroid");
BENCHMARK_CAPTURE(full_step_signal, progress_centroid, "progress-centroid");
BENCHMARK_CAPTURE(full_step_signal, prediction_error, "prediction-error");
BENCHMARK_CAPTURE(full_step_signal, learning_progress, "learning-progress");
BENCHMARK_CAPTURE(full_step_signal, rnd, "rnd");
BENCHMARK_CAPTURE(full_step_signal, icm, "icm");
BENCHMARK_CAPTURE(full_step_signal, disagreement, "disagreement");
BENCHMARK_CAPTURE(full_step_signal, re3, "re3");
BENCHMARK_CAPTURE(full_step_signal, e3b, "e3b");
BENCHMARK_CAPTURE(full_step_signal, ride, "ride");
BENCHMARK_CAPTURE(full_step_signal, episodic, "episodic");
BENCHMARK_CAPTURE(full_step_signal, count, "count");
BENCHMARK_CAPTURE(full_step_learner, crbp, "crbp", learn::PpoPolicy::kSrn)->Name("full_step_learner/crbp");
BENCHMARK_CAPTURE(full_step_learner, actor_critic, "actor-critic", learn::PpoPolicy::kSrn)
    ->Name("full_step_learner/actor-critic");
BENCHMARK_CAPTURE(full_step_learner, ppo, "ppo", learn::PpoPolicy::kSrn)->Name("full_step_learner/ppo");
BENCHMARK_CAPTURE(full_step_learner, ppo_mlp, "ppo", learn::PpoPolicy::kMlp)
    ->Name("full_step_learner/ppo-mlp");
BENCHMARK(BM_Trial)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NumericGuardPerTrial);
