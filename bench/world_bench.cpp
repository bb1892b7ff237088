// One world step plus one camera render: the cost of the simulated arena per time step.

#include <benchmark/benchmark.h>

#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/motor.hpp"

using namespace autotelic;

namespace {

void run_world(benchmark::State& state, bool stationary) {
  sim::ArenaParams arena;
  arena.stationary.enabled = stationary;
  const sim::CameraParams camera;
  sim::ArenaState s = sim::make_arena(arena, 1.0);
  sim::CameraFrame frame = sim::make_camera_frame(camera);
  sim::Body bodies[2];
  int level = 3;
  for (auto _ : state) {
    const int n = sim::visible_bodies(arena, s, bodies);
    sim::render(camera, {0.0, 0.0}, s.heading_rad, std::span(bodies, n), frame);
    benchmark::DoNotOptimize(frame.image.data.data());
    sim::step(arena, s, sim::motor_turn_rate_rad_s(level, arena.max_turn_deg_s));
    if (s.leg_done)
      sim::start_leg(arena, s, s.leg == sim::Leg::kLeftward ? sim::Leg::kRightward : sim::Leg::kLeftward);
    level = (level + 1) % 9;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WorldStepAndRender(benchmark::State& state) { run_world(state, false); }
void BM_WorldStepAndRenderTwoDecoys(benchmark::State& state) { run_world(state, true); }

}  // namespace

BENCHMARK(BM_WorldStepAndRender);
BENCHMARK(BM_WorldStepAndRenderTwoDecoys);
