// The full step of the developing robot: world, camera, feedback, both backprop passes and both forward
// passes (the paper's steps 1 to 9), as run_experiment runs it.

#include <benchmark/benchmark.h>

#include "autotelic/experiment/step.hpp"
#include "autotelic/agent/learner.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/sim/world.hpp"
#include "autotelic/sim/arena.hpp"

using namespace autotelic;

namespace {

void full_step(benchmark::State& state, const char* signal) {
  run::Config config;
  config.learning.signal = signal;
  run::World world = run::make_world(config, 1.0);
  run::Learner learner = run::make_learner(config);
  run::begin_leg_learner(learner);
  long long learned = 0;
  for (auto _ : state) {
    run::observe(world);
    run::StepInfo info;
    const int level = run::learner_step(learner, world.frame.image, info);
    learned += info.r != 0;
    run::act(world, level);
    if (world.state.leg_done) {
      sim::start_leg(world.arena, world.state,
                     world.state.leg == sim::Leg::kLeftward ? sim::Leg::kRightward : sim::Leg::kLeftward);
      run::begin_leg_learner(learner);
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["learning_fraction"] =
      static_cast<double>(learned) / static_cast<double>(state.iterations());
}

void BM_FullStepInternal(benchmark::State& state) { full_step(state, "error-centroid"); }
void BM_FullStepExternal(benchmark::State& state) { full_step(state, "visual-centroid"); }

// One whole trial (about 360 steps) through run_experiment, for the per-run figure.
void BM_Trial(benchmark::State& state) {
  run::Config config;
  config.run.trials = 1;
  for (auto _ : state) {
    const run::RunResult r = run::run_experiment(config, {});
    benchmark::DoNotOptimize(r.trials.data());
  }
}

}  // namespace

BENCHMARK(BM_FullStepInternal);
BENCHMARK(BM_FullStepExternal);
BENCHMARK(BM_Trial)->Unit(benchmark::kMillisecond);

namespace {

// The numeric guard: one scan of every weight tensor, run after each trial (about 360 steps).
void BM_NumericGuardPerTrial(benchmark::State& state) {
  run::Config config;
  run::Learner learner = run::make_learner(config);
  for (auto _ : state) benchmark::DoNotOptimize(run::first_non_finite_tensor(learner.net));
}

}  // namespace

BENCHMARK(BM_NumericGuardPerTrial);
