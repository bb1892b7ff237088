// The environments for outside agents (experiment/env.hpp, experiment/vector_env.hpp) without Python: one
// env's step, and a batch of 64 on 1 and 2 threads, with reward "score" and "prediction-error"; items are
// env steps. bench/python_bench.py measures the same through VectorArenaEnv.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "autotelic/experiment/vector_env.hpp"
#include "scenes.hpp"

using namespace autotelic;

namespace {

constexpr int kEnvs = 64;
constexpr int kObs = 400;

void env_step(benchmark::State& state, const std::string& reward) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{reward, 1.0}});
  experiment::reset_env(env, 1);
  int k = 0;
  for (auto _ : state) {
    if (experiment::step_env(env, (k++ * 7) % 9).truncated) experiment::reset_env(env, 1 + k);
  }
  state.SetItemsProcessed(state.iterations());
}

void batch_step(benchmark::State& state, const std::string& reward) {
  experiment::VectorEnv v(scenes::paper_internal(), {{reward, 1.0}}, kEnvs, static_cast<int>(state.range(0)));
  std::vector<float> obs(kEnvs * kObs);
  std::vector<double> rewards(kEnvs);
  experiment::BatchOut out;
  out.obs = obs.data();
  out.reward = rewards.data();
  std::vector<std::uint64_t> seeds(kEnvs);
  for (int i = 0; i < kEnvs; ++i) seeds[i] = 1 + i;
  experiment::reset_all(v, seeds, out);
  std::vector<int> levels(kEnvs);
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < kEnvs; ++i) levels[i] = (k * 7 + i) % 9;
    ++k;
    experiment::step_all(v, levels, seeds, out);
  }
  state.SetItemsProcessed(state.iterations() * kEnvs);
}

}  // namespace

// One thread, a batch of range(0) envs: the cost per env step as the envs' networks outgrow the core's caches
// (about 100 KB of weights each, read by the prediction and read and written by step 6).
void batch_size(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  experiment::VectorEnv v(scenes::paper_internal(), {{"prediction-error", 1.0}}, n, 1);
  std::vector<float> obs(static_cast<std::size_t>(n) * kObs);
  std::vector<double> rewards(n);
  experiment::BatchOut out;
  out.obs = obs.data();
  out.reward = rewards.data();
  std::vector<std::uint64_t> seeds(n);
  for (int i = 0; i < n; ++i) seeds[i] = 1 + i;
  experiment::reset_all(v, seeds, out);
  std::vector<int> levels(n);
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) levels[i] = (k * 7 + i) % 9;
    ++k;
    experiment::step_all(v, levels, seeds, out);
  }
  state.SetItemsProcessed(state.iterations() * n);
}

BENCHMARK_CAPTURE(env_step, score, "score");
BENCHMARK_CAPTURE(env_step, prediction_error, "prediction-error");
BENCHMARK_CAPTURE(batch_step, score, "score")->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_CAPTURE(batch_step, prediction_error, "prediction-error")->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK(batch_size)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->UseRealTime();

namespace {

// The pool alone on 64 items of about 0.3 us of arithmetic each, with `gap` of the caller's own busy work
// between batches (an agent's forward pass).
void pool_items(benchmark::State& state, std::chrono::microseconds gap) {
  experiment::WorkerPool pool(static_cast<int>(state.range(0)));
  std::vector<double> sink(kEnvs * 8);  // one item a cache line
  for (auto _ : state) {
    pool.run(kEnvs, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) {
        double x = i;
        for (int k = 0; k < 300; ++k) x = x * 0.999 + 1.0;
        sink[i * 8] = x;
      }
    });
    const auto until = std::chrono::steady_clock::now() + gap;
    while (std::chrono::steady_clock::now() < until) {
    }
  }
  benchmark::DoNotOptimize(sink.data());
  state.SetItemsProcessed(state.iterations() * kEnvs);
}

void pool_only(benchmark::State& state) { pool_items(state, std::chrono::microseconds(0)); }
void pool_with_gaps(benchmark::State& state) { pool_items(state, std::chrono::microseconds(20)); }

}  // namespace

BENCHMARK(pool_only)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK(pool_with_gaps)->Arg(1)->Arg(2)->UseRealTime();
