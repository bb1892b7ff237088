// The mlp policy's networks (learn/mlp.cpp): orthogonal initial weights, the backward pass against finite
// differences, and no allocation in either pass.

#include "autotelic/learn/mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "alloc_counter.hpp"

using namespace autotelic;
using namespace autotelic::learn;

namespace {

// L = sum_j c_j y_j for fixed c: its gradient at the outputs is c.
double loss(Mlp& net, const std::vector<float>& x, const std::vector<float>& c) {
  mlp_forward(net, x);
  double l = 0.0;
  for (std::size_t j = 0; j < c.size(); ++j) l += c[j] * static_cast<double>(net.y[j]);
  return l;
}

}  // namespace

TEST(Mlp, OrthogonalWeightsHaveOrthonormalColumnsTimesTheGain) {
  core::Rng init(5);
  const Mlp net = make_mlp(20, 8, 3, 0.5, init);
  for (int a = 0; a < 8; ++a) {  // w1 is 20 x 8: its 8 columns are orthogonal with norm sqrt(2)
    for (int b = 0; b < 8; ++b) {
      double dot = 0.0;
      for (int i = 0; i < 20; ++i) dot += net.w.w1[i * 8 + a] * static_cast<double>(net.w.w1[i * 8 + b]);
      EXPECT_NEAR(dot, a == b ? 2.0 : 0.0, 1e-5);
    }
  }
  for (int a = 0; a < 3; ++a) {  // w3 is 8 x 3: its 3 columns have norm 0.5
    double dot = 0.0;
    for (int i = 0; i < 8; ++i) dot += net.w.w3[i * 3 + a] * static_cast<double>(net.w.w3[i * 3 + a]);
    EXPECT_NEAR(dot, 0.25, 1e-6);
  }
  for (float b : net.w.b1) EXPECT_EQ(b, 0.0f);
}

TEST(Mlp, SameStreamSameWeights) {
  core::Rng a(9), b(9);
  EXPECT_EQ(make_mlp(12, 6, 4, 1.0, a).w.w2, make_mlp(12, 6, 4, 1.0, b).w.w2);
}

TEST(Mlp, BackwardMatchesFiniteDifferences) {
  core::Rng init(11);
  Mlp net = make_mlp(10, 6, 3, 1.0, init);
  for (float& b : net.w.b1) b = static_cast<float>(init.uniform(-0.5, 0.5));  // biases off 0 as well
  std::vector<float> x = {0.5f, 0.0f, -1.0f, 0.25f, 0.0f, 1.0f, 0.75f, -0.5f, 0.0f, 0.3f};
  const std::vector<float> c = {0.7f, -1.3f, 0.4f};
  MlpTensors grad = zero_tensors_like(net);
  mlp_forward(net, x);
  mlp_backward(net, x, c, grad);
  constexpr float kEps = 1e-2f;
  constexpr double kTol = 2e-3;
  auto check = [&](std::vector<float>& w, const std::vector<float>& g, const char* name) {
    for (std::size_t i = 0; i < w.size(); i += 3) {
      const float keep = w[i];
      w[i] = keep + kEps;
      const double up = loss(net, x, c);
      w[i] = keep - kEps;
      const double down = loss(net, x, c);
      w[i] = keep;
      EXPECT_NEAR(g[i], (up - down) / (2.0 * kEps), kTol * (1.0 + std::abs(g[i]))) << name << "[" << i << "]";
    }
  };
  check(net.w.w1, grad.w1, "w1");
  check(net.w.b1, grad.b1, "b1");
  check(net.w.w2, grad.w2, "w2");
  check(net.w.w3, grad.w3, "w3");
  check(net.w.b3, grad.b3, "b3");
}

TEST(Mlp, PassesDoNotAllocate) {
  core::Rng init(2);
  Mlp net = make_mlp(401, 64, 9, 0.01, init);
  MlpTensors grad = zero_tensors_like(net);
  std::vector<float> x(401, 0.25f), dy(9, 0.1f);
  const long before = testing_support::allocations();
  mlp_forward(net, x);
  mlp_backward(net, x, dy, grad);
  EXPECT_EQ(testing_support::allocations(), before);
}
