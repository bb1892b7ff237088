// One world step plus one camera render: the cost of the simulated arena per time step. The decoy keeps
// following the wall after its leg is over (the world does not stop it; experiment::step would start the
// next leg), so the world is stepped on and on without a copy of the trial's leg logic.

#include <benchmark/benchmark.h>

#include "autotelic/core/rng.hpp"
#include "autotelic/sim/world.hpp"

using namespace autotelic;

namespace {

void run_world(benchmark::State& state, bool stationary) {
  sim::ArenaParams arena;
  for (sim::BodyParams& b : arena.bodies) b.enabled = b.enabled || stationary;
  sim::World world = sim::make_world(arena, sim::CameraParams{}, 1.0);
  core::Rng rng(1, core::Stream::kWorld);
  int level = 3;
  for (auto _ : state) {
    sim::observe(world, rng);
    benchmark::DoNotOptimize(world.frame.image.data.data());
    sim::act(world, level, rng);
    level = (level + 1) % 9;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WorldStepAndRender(benchmark::State& state) { run_world(state, false); }
void BM_WorldStepAndRenderTwoDecoys(benchmark::State& state) { run_world(state, true); }

}  // namespace

BENCHMARK(BM_WorldStepAndRender);
BENCHMARK(BM_WorldStepAndRenderTwoDecoys);
