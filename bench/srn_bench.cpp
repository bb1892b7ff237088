// The network's share of one step of the 10-step loop (steps 5 to 8), on the paper's shapes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/rnd_net.hpp"
#include "autotelic/learn/srn.hpp"

namespace {

using autotelic::core::Rng;
using autotelic::core::Stream;
namespace learn = autotelic::learn;

constexpr int kWidth = 40;
constexpr int kHeight = 10;

// A camera image like the blob camera's (docs/model.md, Camera): background exactly 0 and a decoy rectangle
// 4 columns x 5 rows with partly covered edge columns, 20 nonzero pixels out of 400.
std::vector<float> decoy_image(int left_col) {
  std::vector<float> s(kWidth * kHeight, 0.0f);
  for (int row = 3; row < 8; ++row) {
    for (int col = left_col; col < left_col + 4; ++col) {
      const bool edge = col == left_col || col == left_col + 3;
      s[row * kWidth + col] = edge ? 0.5f : 1.0f;
    }
  }
  return s;
}

struct Loop {
  learn::Srn net;
  std::vector<float> s_prev = decoy_image(17);
  std::vector<float> s_now = decoy_image(18);
  std::vector<float> c_prev;
  std::vector<float> c_now;
  std::vector<float> motor_target = {1, 0, 1, 1, 0, 0, 1, 0};
  float min_prev = 0.5f;
  float min_now = 0.375f;

  Loop() {
    Rng init(1, Stream::kNetworkInit);
    net = learn::make_srn(learn::SrnParams{}, init);
    Rng ctx(2);
    for (int i = 0; i < net.params.context; ++i) c_prev.push_back(static_cast<float>(ctx.uniform()));
    c_now = c_prev;
    learn::motor_forward(net, s_prev, c_prev);
    learn::predict_forward_after_motor(net, min_prev);
  }

  // Steps 5 to 8 as the run loop calls them; the images swap so that S_(t-1) and S_t differ.
  void step() {
    learn::motor_backprop(net, s_prev, c_prev, motor_target, 0.5f);
    learn::predict_backprop(net, min_prev, s_prev, c_prev, s_now, 0.1f);
    std::copy(net.pred_hidden.begin(), net.pred_hidden.end(), c_now.begin());
    learn::motor_forward(net, s_now, c_now);
    learn::predict_forward_after_motor(net, min_now);
    std::swap(s_prev, s_now);
    std::swap(c_prev, c_now);
  }
};

void BM_FullLearningStep(benchmark::State& state) {
  Loop loop;
  for (auto _ : state) {
    loop.step();
    benchmark::DoNotOptimize(loop.net.prediction.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FullLearningStep);

void BM_MotorForward(benchmark::State& state) {
  Loop loop;
  for (auto _ : state) {
    learn::motor_forward(loop.net, loop.s_now, loop.c_now);
    benchmark::DoNotOptimize(loop.net.motor_out.data());
  }
}
BENCHMARK(BM_MotorForward);

void BM_PredictForward(benchmark::State& state) {
  Loop loop;
  for (auto _ : state) {
    learn::predict_forward(loop.net, loop.min_now, loop.s_now, loop.c_now);
    benchmark::DoNotOptimize(loop.net.prediction.data());
  }
}
BENCHMARK(BM_PredictForward);

void BM_PredictForwardAfterMotor(benchmark::State& state) {
  Loop loop;
  learn::motor_forward(loop.net, loop.s_now, loop.c_now);
  for (auto _ : state) {
    learn::predict_forward_after_motor(loop.net, loop.min_now);
    benchmark::DoNotOptimize(loop.net.prediction.data());
  }
}
BENCHMARK(BM_PredictForwardAfterMotor);

// Backprop with a forward pass first (the cache is stale after every update).
void BM_PredictBackprop(benchmark::State& state) {
  Loop loop;
  for (auto _ : state) {
    learn::predict_backprop(loop.net, loop.min_prev, loop.s_prev, loop.c_prev, loop.s_now, 0.1f);
    benchmark::DoNotOptimize(loop.net.w.w_h_p.data());
  }
}
BENCHMARK(BM_PredictBackprop);

void BM_MotorBackprop(benchmark::State& state) {
  Loop loop;
  for (auto _ : state) {
    learn::motor_backprop(loop.net, loop.s_prev, loop.c_prev, loop.motor_target, 0.5f);
    benchmark::DoNotOptimize(loop.net.w.w_h_mout.data());
  }
}
BENCHMARK(BM_MotorBackprop);

// The public scalar sigmoid, one call per value (the passes use a vectorised copy of it).
void BM_ScalarSigmoid400(benchmark::State& state) {
  std::vector<float> x(400), y(400);
  for (int i = 0; i < 400; ++i) x[i] = -8.0f + 0.04f * static_cast<float>(i);
  for (auto _ : state) {
    for (int i = 0; i < 400; ++i) y[i] = learn::sigmoid(x[i]);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ScalarSigmoid400);

// The rnd signal's network for one step (docs/how-to/signals.md): statistics, normalised image, both
// networks forward, one predictor SGD step, on a decoy image that moves one column per step.
void BM_RndStep(benchmark::State& state) {
  Rng init(1);
  learn::RndNet net = learn::make_rnd(learn::RndParams{}, init);
  std::vector<std::vector<float>> images;
  for (int left = 0; left <= kWidth - 4; ++left) images.push_back(decoy_image(left));
  std::size_t t = 0;
  for (auto _ : state) {
    const std::vector<float>& s = images[t++ % images.size()];
    learn::rnd_observe(net, s);
    learn::rnd_normalise(net, s);
    benchmark::DoNotOptimize(learn::rnd_forward(net));
    learn::rnd_train(net);
    benchmark::DoNotOptimize(net.predictor.w_xh.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RndStep);

}  // namespace
