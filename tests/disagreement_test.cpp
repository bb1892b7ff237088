// The disagreement signal (learn/signals/disagreement.hpp): the variance across an ensemble of forward models
// of their predictions of fixed random features, through the Signal interface. The networks themselves are
// tested in mlp_test.cpp.

#include "autotelic/learn/signals/disagreement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/mlp.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

constexpr int kLevels = 9;

int random_level(Rng& rng) { return static_cast<int>(rng.uniform() * kLevels); }

struct Disagreement {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Disagreement(const SignalParams& p = params_at_0_3(), std::uint64_t seed = 1)
      : signal(make_signal("disagreement", p, seed)) {}
  Feedback step(const std::vector<float>& s_prev, int level, const std::vector<float>& s) {
    return signal->step({s, kNothing, s_prev, level}, map);
  }
};

// The signal written out by hand from its header: phi and the models from the disagreement stream, then on
// each step the ensemble's variance and a Bernoulli(1/2) draw per model for its SGD step.
struct ByHand {
  Rng rng;
  Mlp phi;
  std::vector<Mlp> models;
  float rate;
  explicit ByHand(const DisagreementSignalParams& p, std::uint64_t seed)
      : rng(seed, Stream::kDisagreement),
        phi(make_mlp(kWidth * kHeight, kDisagreementEncoderHidden, kDisagreementFeatures, 1.0, rng)),
        rate(p.rate) {
    for (int m = 0; m < p.models; ++m)
      models.push_back(make_mlp(kDisagreementFeatures + kLevels, p.hidden, kDisagreementFeatures, 1.0, rng));
  }
  double step(const std::vector<float>& s_prev, int level, const std::vector<float>& s) {
    mlp_forward(phi, s_prev);
    std::vector<float> x = phi.y;
    x.resize(kDisagreementFeatures + kLevels, 0.0f);
    x[static_cast<std::size_t>(kDisagreementFeatures + level)] = 1.0f;
    mlp_forward(phi, s);
    const std::vector<float> target = phi.y;
    std::vector<float> predictions;
    for (Mlp& model : models) {
      mlp_forward(model, x);
      predictions.insert(predictions.end(), model.y.begin(), model.y.end());
    }
    const double interest =
        ensemble_variance(predictions, static_cast<int>(models.size()), kDisagreementFeatures);
    for (Mlp& model : models) {
      if (rng.uniform() >= 0.5) continue;
      std::vector<float> dy(target.size());
      for (std::size_t j = 0; j < dy.size(); ++j) dy[j] = model.y[j] - target[j];
      MlpTensors grad = zero_tensors_like(model);
      mlp_backward(model, x, dy, grad);
      mlp_sgd_step(model, grad, rate);
    }
    return interest;
  }
};

}  // namespace

TEST(EnsembleVariance, IsTheMeanOverFeaturesOfThePopulationVarianceAcrossModels) {
  // Two models, two features: (1, 3) has variance 1, (2, 6) variance 4.
  EXPECT_EQ(ensemble_variance(std::vector<float>{1, 2, 3, 6}, 2, 2), 2.5);
  // Three models, one feature: 0, 0, 3 about their mean 1.
  EXPECT_EQ(ensemble_variance(std::vector<float>{0, 0, 3}, 3, 1), 2.0);
  EXPECT_EQ(ensemble_variance(std::vector<float>{0.5f, -1, 0.5f, -1, 0.5f, -1}, 3, 2), 0.0);
}

TEST(DisagreementSignal, FollowsItsHeaderStepByStep) {
  SignalParams p = params_at_0_3();
  p.disagreement.rate = 0.05f;
  Disagreement signal(p, 4);
  ByHand by_hand(p.disagreement, 4);
  Rng rng(5);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 40; ++t) {
    const std::vector<float> s = sparse_image(rng);
    const int level = random_level(rng);
    const double expected = by_hand.step(s_prev, level, s);
    ASSERT_EQ(signal.step(s_prev, level, s).interest, expected) << t;
    s_prev = s;
  }
}

TEST(DisagreementSignal, InterestFallsOnARepeatedTransitionAndStaysHighOnNewOnes) {
  Disagreement signal;
  Rng rng(6);
  const std::vector<float> a = sparse_image(rng), b = sparse_image(rng);
  const double first = signal.step(a, 2, b).interest;
  double repeated = 0.0, fresh = 0.0;
  for (int t = 0; t < 3000; ++t) {
    const double r = signal.step(a, 2, b).interest;
    const double f = signal.step(sparse_image(rng), random_level(rng), sparse_image(rng)).interest;
    if (t >= 2900) {
      repeated += r / 100;
      fresh += f / 100;
    }
  }
  EXPECT_LT(repeated, first / 4);
  EXPECT_GT(fresh, 4 * repeated);
}

TEST(DisagreementSignal, InterestIsFiniteAndNonNegativeOnManyRandomSteps) {
  Disagreement signal;
  Rng rng(7);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 2000; ++t) {
    const std::vector<float> s = sparse_image(rng);
    const Feedback fb = signal.step(s_prev, random_level(rng), s);
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
    ASSERT_GT(fb.interest, 0.0) << t;  // five differently drawn models never agree exactly
    s_prev = s;
  }
}

TEST(DisagreementSignal, SameSeedSameInterestsAndDifferentSeedDifferent) {
  auto interests = [](std::uint64_t seed) {
    Disagreement signal(params_at_0_3(), seed);
    Rng rng(8);  // the same steps for every seed
    std::vector<double> out;
    for (int t = 0; t < 30; ++t)
      out.push_back(signal.step(sparse_image(rng), t % kLevels, sparse_image(rng)).interest);
    return out;
  };
  EXPECT_EQ(interests(11), interests(11));
  const std::vector<double> a = interests(11), b = interests(12);
  for (std::size_t t = 0; t < a.size(); ++t) EXPECT_NE(a[t], b[t]) << t;
}

TEST(DisagreementSignal, StepDoesNotAllocate) {
  Disagreement signal;
  Rng rng(9);
  std::vector<std::vector<float>> images;
  for (int t = 0; t < 60; ++t) images.push_back(sparse_image(rng));
  const long before = autotelic::testing_support::allocations();
  for (std::size_t t = 1; t < images.size(); ++t)
    signal.step(images[t - 1], static_cast<int>(t % kLevels), images[t]);
  signal.signal->reset();
  signal.step(images[0], 8, images[1]);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(DisagreementSignal, ARestoredSignalGoesOnAsTheSavedOne) {
  Disagreement a(params_at_0_3(), 3);
  Rng rng(10);
  for (int t = 0; t < 200; ++t) a.step(sparse_image(rng), random_level(rng), sparse_image(rng));
  const std::string bytes = saved(*a.signal);
  Disagreement b(params_at_0_3(), 3);
  ByteReader in(bytes);
  ASSERT_EQ(b.signal->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(*b.signal), bytes);
  for (int t = 0; t < 100; ++t) {
    const std::vector<float> s_prev = sparse_image(rng), s = sparse_image(rng);
    const int level = random_level(rng);
    const Feedback fa = a.step(s_prev, level, s), fb = b.step(s_prev, level, s);
    ASSERT_EQ(fa.interest, fb.interest) << t;
    ASSERT_EQ(fa.r, fb.r) << t;
    ASSERT_EQ(fa.tau, fb.tau) << t;
  }
  EXPECT_EQ(saved(*a.signal), saved(*b.signal));
}

TEST(DisagreementSignal, TheModelsLearnAndTheSavedStateChanges) {
  Disagreement a;
  const std::string fresh = saved(*a.signal);
  Rng rng(12);
  for (int t = 0; t < 10; ++t) a.step(sparse_image(rng), random_level(rng), sparse_image(rng));
  const std::string after = saved(*a.signal);
  ASSERT_EQ(after.size(), fresh.size());
  EXPECT_NE(after, fresh);
}

TEST(DisagreementSignal, RestoreRefusesTruncatedBytesAndLeavesTheSignalAlone) {
  SignalParams p = params_at_0_3();
  p.disagreement.models = 2;
  p.disagreement.hidden = 4;  // a small state, cut everywhere
  Disagreement a(p);
  Rng rng(11);
  for (int t = 0; t < 5; ++t) a.step(sparse_image(rng), random_level(rng), sparse_image(rng));
  const std::string bytes = saved(*a.signal);
  Disagreement b(p, 2);
  const std::string before = saved(*b.signal);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ByteReader in(std::string_view(bytes).substr(0, n));
    ASSERT_NE(b.signal->restore(in), "") << n << " of " << bytes.size();
    ASSERT_EQ(saved(*b.signal), before) << n;
  }
}

TEST(DisagreementSignal, RestoreRefusesAnotherEnsemble) {
  Disagreement a;
  SignalParams p = params_at_0_3();
  p.disagreement.hidden = 16;
  Disagreement b(p);
  const std::string bytes = saved(*a.signal);
  ByteReader in(bytes);
  EXPECT_NE(b.signal->restore(in), "");
}

TEST(DisagreementSignal, WritesTheErrorMapOnTheScalarRoute) {
  Disagreement signal;
  signal.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, signal.map);
  EXPECT_FLOAT_EQ(signal.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(signal.signal->map_info().kind, MapKind::kError);
  EXPECT_EQ(signal.signal->route(), Route::kScalar);
  EXPECT_TRUE(find_signal("disagreement")->camera_only);
}

TEST(DisagreementSignal, ReadsAnImageOfTheCamerasSize) {
  SignalParams p = params_at_0_3();
  p.disagreement.inputs = 100;  // a 20 x 5 camera
  const std::unique_ptr<Signal> signal = make_signal("disagreement", p, 1);
  Rng rng(14);
  std::vector<float> s(100), s_prev(100), p_prev(100, 0.0f), map(100);
  for (int t = 0; t < 20; ++t) {
    s_prev = s;
    for (float& v : s) v = static_cast<float>(rng.uniform());
    const Feedback fb = signal->step({s, p_prev, s_prev, t % 9}, map);
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
  }
  EXPECT_EQ(map, s);
}
