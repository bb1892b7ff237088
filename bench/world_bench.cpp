// One world step plus one camera render: the cost of the simulated arena per time step. The decoy keeps
// following the wall after its leg is over (the world does not stop it; experiment::step would start the
// next leg), so the world is stepped on and on without a copy of the trial's leg logic.

#include <benchmark/benchmark.h>

#include "autotelic/core/rng.hpp"
#include "autotelic/sim/world.hpp"

using namespace autotelic;

namespace {

void run_world(benchmark::State& state, const sim::ArenaParams& arena) {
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

void BM_WorldStepAndRender(benchmark::State& state) { run_world(state, sim::ArenaParams{}); }

void BM_WorldStepAndRenderTwoDecoys(benchmark::State& state) {
  sim::ArenaParams arena;
  arena.bodies[1].enabled = true;
  run_world(state, arena);
}

// The richer world: two Pioneers (the decoy and one orbiting), a random walker and a flicker panel.
sim::ArenaParams four_bodies() {
  sim::ArenaParams arena;
  sim::BodyParams orbiter;
  orbiter.name = "orbiter";
  orbiter.behaviour = sim::Behaviour::kOrbit;
  orbiter.x_m = -1.2;
  orbiter.gray = 0.6f;
  sim::BodyParams walker;
  walker.name = "walker";
  walker.behaviour = sim::Behaviour::kRandomWalk;
  walker.x_m = 0.2;
  walker.y_m = -0.9;
  walker.gray = 0.7f;
  sim::BodyParams tv;
  tv.name = "tv";
  tv.shape = sim::Shape::kPanel;
  tv.behaviour = sim::Behaviour::kFlicker;
  tv.x_m = 1.8;
  arena.bodies = {sim::paper_decoy(), orbiter, walker, tv};
  return arena;
}

void BM_WorldStepAndRenderFourBodies(benchmark::State& state) { run_world(state, four_bodies()); }

// The world step of the four-body world without the camera: the bodies' behaviours alone (the rest of
// BM_WorldStepAndRenderFourBodies is the render).
void BM_WorldStepOnlyFourBodies(benchmark::State& state) {
  sim::World world = sim::make_world(four_bodies(), sim::CameraParams{}, 1.0);
  core::Rng rng(1, core::Stream::kWorld);
  int level = 3;
  for (auto _ : state) {
    sim::act(world, level, rng);
    benchmark::DoNotOptimize(world.state.bodies.data());
    level = (level + 1) % 9;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_WorldStepAndRender);
BENCHMARK(BM_WorldStepAndRenderTwoDecoys);
BENCHMARK(BM_WorldStepAndRenderFourBodies);
BENCHMARK(BM_WorldStepOnlyFourBodies);
