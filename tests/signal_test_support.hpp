#pragma once
// Hand-made maps and a driver shared by the signal tests (learn/signals/).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/signals/registry.hpp"

namespace autotelic::signal_testing {

using namespace autotelic::learn;

inline constexpr int kWidth = 40;
inline constexpr int kHeight = 10;
inline constexpr double kTol = 1e-12;

// A 40 x 10 grid of zeros with the given cells set to `value`.
inline std::vector<float> grid(std::initializer_list<std::pair<int, int>> cells, float value = 1.0f) {
  std::vector<float> g(kWidth * kHeight, 0.0f);
  for (auto [col, row] : cells) g[row * kWidth + col] = value;
  return g;
}

inline const std::vector<float> kNothing = grid({});

// The threshold these hand-made maps are drawn for (the model's (docs/model.md) 0.3, not the shipped
// default), and a mix of a map-route and a scalar-route signal for `mix` (which a config must give parts).
inline SignalParams params_at_0_3() {
  SignalParams p;
  p.centroid.error_threshold = 0.3;
  p.mix.parts = {{"error-centroid", 1.0}, {"prediction-error", 0.5}};
  return p;
}

// Drives one signal with S_t and P_(t-1) and keeps its map.
struct Driver {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight, -1.0f);

  explicit Driver(const char* name) : signal(make_signal(name, params_at_0_3())) {}
  Feedback step(const std::vector<float>& s, const std::vector<float>& p_prev = kNothing,
                const std::vector<float>& s_prev = kNothing, int level_prev = 4) {
    return signal->step({s, p_prev, s_prev, level_prev}, map);
  }
};

// A camera-like image: every pixel uniform in [0, 1].
inline std::vector<float> random_image(core::Rng& rng) {
  std::vector<float> s(kWidth * kHeight);
  for (float& v : s) v = static_cast<float>(rng.uniform());
  return s;
}

// A mostly dark image, as the camera's are: each pixel lit (uniform in [0, 1]) with probability 0.2, else 0.
inline std::vector<float> sparse_image(core::Rng& rng) {
  std::vector<float> s(kWidth * kHeight);
  for (float& v : s) v = rng.uniform() < 0.2 ? static_cast<float>(rng.uniform()) : 0.0f;
  return s;
}

// A signal's whole saved state.
inline std::string saved(const Signal& s) {
  core::ByteWriter out;
  s.save(out);
  return out.bytes();
}

// A square of 2 x 2 error cells whose centroid is (col + 0.5, row + 0.5).
inline std::vector<float> square(int col, int row) {
  return grid({{col, row}, {col + 1, row}, {col, row + 1}, {col + 1, row + 1}});
}

}  // namespace autotelic::signal_testing
