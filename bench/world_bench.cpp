// One world step plus one camera render: the cost of the simulated arena per time step. The decoy keeps
// following the wall after its leg is over (the world does not stop it; experiment::step would start the
// next leg), so the world is stepped on and on without a copy of the trial's leg logic.

#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/sim/senses/sonar.hpp"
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

// A richer world: two Pioneers (the decoy and one orbiting), a random walker and a flicker panel.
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

// configs/homeostasis.toml's world (docs/how-to/drives.md): the decoy without the legs and three foods, the
// drives on. One observe and one act a step, the turn and drive levels cycling (the robot drives about,
// bumps, eats); mobile or fixed at the centre.
sim::ArenaParams homeostasis_world(bool mobile) {
  sim::ArenaParams arena;
  sim::BodyParams decoy = sim::paper_decoy();
  decoy.carries_legs = false;
  arena.bodies = {decoy};
  const double food_xy[3][2] = {{1.0, 0.0}, {-0.5, 0.866}, {-0.5, -0.866}};
  for (int i = 0; i < 3; ++i) {
    sim::BodyParams food;
    food.name = "food" + std::to_string(i + 1);
    food.shape = sim::Shape::kFood;
    food.gray = 0.8f;
    food.x_m = food_xy[i][0];
    food.y_m = food_xy[i][1];
    arena.bodies.push_back(food);
  }
  arena.mobile.mobile = mobile;
  arena.drives.enabled = true;
  return arena;
}

void run_homeostasis_world(benchmark::State& state, bool mobile) {
  const sim::ArenaParams arena = homeostasis_world(mobile);
  sim::World world = sim::make_world(arena, sim::CameraParams{}, 1.0);
  sim::start_trial(arena, world.state, 1);
  core::Rng rng(1, core::Stream::kWorld);
  int turn = 3, drive = 6;
  for (auto _ : state) {
    sim::observe(world, rng);
    benchmark::DoNotOptimize(world.frame.image.data.data());
    sim::act(world, turn, drive, rng);
    turn = (turn + 1) % 9;
    drive = (drive + 2) % 9;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["meals"] = static_cast<double>(world.state.totals.meals);
  state.counters["bumps"] = static_cast<double>(world.state.totals.bumps);
}

void BM_WorldStepAndRenderMobileThreeFoods(benchmark::State& state) { run_homeostasis_world(state, true); }
void BM_WorldStepAndRenderFixedThreeFoods(benchmark::State& state) { run_homeostasis_world(state, false); }

// The same worlds' act alone (the robot's motion, bumps, meals, the drives and the bodies; no render): the
// split of the two benchmarks above.
void run_homeostasis_act(benchmark::State& state, bool mobile) {
  const sim::ArenaParams arena = homeostasis_world(mobile);
  sim::World world = sim::make_world(arena, sim::CameraParams{}, 1.0);
  sim::start_trial(arena, world.state, 1);
  core::Rng rng(1, core::Stream::kWorld);
  int turn = 3, drive = 6;
  for (auto _ : state) {
    sim::act(world, turn, drive, rng);
    benchmark::DoNotOptimize(world.state.bodies.data());
    turn = (turn + 1) % 9;
    drive = (drive + 2) % 9;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WorldStepOnlyMobileThreeFoods(benchmark::State& state) { run_homeostasis_act(state, true); }
void BM_WorldStepOnlyFixedThreeFoods(benchmark::State& state) { run_homeostasis_act(state, false); }

// The sonar ring alone: the world's scenes over 1024 steps (the robot turning, the bodies moving) are
// recorded first, then sensed in turn from the centre, so that only the sense is timed.
void run_sonar(benchmark::State& state, const sim::ArenaParams& arena, const sim::SonarParams& sonar) {
  constexpr int kScenes = 1024;
  sim::World world = sim::make_world(arena, sim::CameraParams{}, 1.0);
  core::Rng rng(1, core::Stream::kWorld);
  std::vector<double> heading_rad(kScenes);
  std::vector<std::vector<sim::Body>> bodies(kScenes);
  int level = 3;
  for (int i = 0; i < kScenes; ++i) {
    heading_rad[i] = world.state.heading_rad;
    bodies[i] = world.state.bodies;
    sim::act(world, level, rng);
    level = (level + 1) % 9;
  }
  std::array<float, sim::kSonarCells> cells{};
  int i = 0;
  for (auto _ : state) {
    sim::sense_sonar(sonar, arena.wall_radius_m, {0.0, 0.0}, heading_rad[i], bodies[i], rng, cells);
    benchmark::DoNotOptimize(cells.data());
    i = (i + 1) % kScenes;
  }
  state.SetItemsProcessed(state.iterations());
}

// The target: at most 0.15 us a step in the paper's world.
void BM_SonarPaperWorld(benchmark::State& state) { run_sonar(state, sim::ArenaParams{}, sim::SonarParams{}); }

void BM_SonarTwoDecoys(benchmark::State& state) {
  sim::ArenaParams arena;
  arena.bodies[1].enabled = true;
  run_sonar(state, arena, sim::SonarParams{});
}

void BM_SonarFourBodies(benchmark::State& state) { run_sonar(state, four_bodies(), sim::SonarParams{}); }

// With noise: eight Box-Muller pairs a step on top.
void BM_SonarPaperWorldNoisy(benchmark::State& state) {
  sim::SonarParams sonar;
  sonar.noise_sigma = 0.02;
  run_sonar(state, sim::ArenaParams{}, sonar);
}

}  // namespace

BENCHMARK(BM_WorldStepAndRender);
BENCHMARK(BM_WorldStepAndRenderTwoDecoys);
BENCHMARK(BM_WorldStepAndRenderFourBodies);
BENCHMARK(BM_WorldStepOnlyFourBodies);
BENCHMARK(BM_WorldStepAndRenderMobileThreeFoods);
BENCHMARK(BM_WorldStepAndRenderFixedThreeFoods);
BENCHMARK(BM_WorldStepOnlyMobileThreeFoods);
BENCHMARK(BM_WorldStepOnlyFixedThreeFoods);
BENCHMARK(BM_SonarPaperWorld);
BENCHMARK(BM_SonarTwoDecoys);
BENCHMARK(BM_SonarFourBodies);
BENCHMARK(BM_SonarPaperWorldNoisy);
