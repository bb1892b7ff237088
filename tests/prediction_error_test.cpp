// prediction-error (learn/signals/prediction_error.hpp): the squared error of the map as the interest of
// the scalar route, and learn::squared_error's fixed order against a plain sum.

#include "autotelic/learn/signals/prediction_error.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

constexpr double kOrderTol = 1e-12;  // relative: a pairwise order against a left-to-right one

int cell(int col, int row) { return row * kWidth + col; }

}  // namespace

TEST(PredictionError, InterestIsTheSquaredErrorOfTheMap) {
  Driver d("prediction-error");
  std::vector<float> s = grid({}), p = grid({});
  s[cell(3, 3)] = 1.0f;  // p 0.25: (0.75)^2 = 0.5625
  p[cell(3, 3)] = 0.25f;
  p[cell(4, 4)] = 0.5f;   // s 0: 0.25
  s[cell(39, 9)] = 0.5f;  // p 0: 0.25
  s[cell(0, 0)] = 0.5f;   // p 0.5: 0
  p[cell(0, 0)] = 0.5f;
  const Feedback fb = d.step(s, p);
  EXPECT_EQ(fb.interest, 0.5625 + 0.25 + 0.25);
  EXPECT_FLOAT_EQ(d.map[cell(3, 3)], 0.75f);
  EXPECT_FLOAT_EQ(d.map[cell(4, 4)], -0.5f);
}

TEST(PredictionError, MoreErrorThanUsualIsRewardedAndLessPunished) {
  Driver d("prediction-error");
  EXPECT_EQ(d.step(square(10, 2)).r, 0);  // the first sets the baseline: 4
  EXPECT_EQ(d.step(square(10, 2), grid({}), grid({}), 4).r, 0);
  std::vector<float> more = square(10, 2), less = grid({{10, 2}});
  for (int c = 20; c < 30; ++c) more[cell(c, 5)] = 1.0f;
  EXPECT_EQ(d.step(more).r, 1);
  EXPECT_EQ(d.step(less).r, -1);
}

TEST(PredictionError, TauIsTheBoredomRule) {
  Driver d("prediction-error");
  EXPECT_EQ(d.step(kNothing).tau, 100.0);
  EXPECT_EQ(d.step(square(10, 2)).tau, 0.0);
  EXPECT_EQ(d.step(square(10, 2), square(10, 2)).tau, 100.0);  // predicted: nothing left to learn
}

TEST(PredictionError, TheBaselineSpansALegStart) {
  Driver d("prediction-error");
  d.step(square(10, 2));
  d.signal->reset();
  EXPECT_EQ(d.step(square(10, 2), grid({{10, 2}}, 0.5f)).r, -1);  // less than the baseline 4
}

TEST(SquaredError, EqualsAPlainSumOverManyRandomVectors) {
  autotelic::core::Rng rng(21);
  for (const int n : {0, 1, 7, 8, 9, 13, 64, 399, 400}) {
    for (int k = 0; k < 50; ++k) {
      std::vector<float> s(n), p(n);
      for (int i = 0; i < n; ++i) {
        s[i] = static_cast<float>(rng.uniform());
        p[i] = static_cast<float>(rng.uniform(-0.5, 1.5));
      }
      double plain = 0.0;
      for (int i = 0; i < n; ++i)
        plain += (static_cast<double>(s[i]) - p[i]) * (static_cast<double>(s[i]) - p[i]);
      EXPECT_NEAR(squared_error(s, p), plain, kOrderTol * (1.0 + plain)) << n;
    }
  }
}
