// The forward model's shared pieces (learn/forward_model.hpp): S in P's layout, the error map, and step 6
// with its new context.

#include "autotelic/learn/forward_model.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "autotelic/core/rng.hpp"

using namespace autotelic;

TEST(ForwardModel, SInPredictionLayoutIsSItselfWithoutAScratch) {
  const std::vector<float> s{0.1f, 0.2f, 0.3f};
  const std::span<const float> out = learn::in_prediction_layout({}, s, {});
  EXPECT_EQ(out.data(), s.data());
  EXPECT_EQ(out.size(), s.size());
}

TEST(ForwardModel, SInPredictionLayoutGathersThePredictedBanks) {
  core::BankLayout layout;
  layout.banks.push_back({"a", 2, 1, true, 1.0, 0, 0, {}});
  layout.banks.push_back({"b", 1, 1, false, 1.0, 2, -1, {}});
  layout.banks.push_back({"c", 2, 1, true, 1.0, 3, 2, {}});
  layout.s_size = 5;
  layout.p_size = 4;
  const std::vector<float> s{1, 2, 3, 4, 5};
  std::vector<float> gathered(4, -1.0f);
  const std::span<const float> out = learn::in_prediction_layout(layout, s, gathered);
  EXPECT_EQ(out.data(), gathered.data());
  EXPECT_EQ(gathered, (std::vector<float>{1, 2, 4, 5}));
}

TEST(ForwardModel, ErrorMapIsSMinusP) {
  const std::vector<float> s{1.0f, 0.0f, 0.5f}, p{0.25f, 0.5f, 0.5f};
  std::vector<float> e(3, 9.0f);
  learn::prediction_error_map(s, p, e);
  EXPECT_EQ(e, (std::vector<float>{0.75f, -0.5f, 0.0f}));
}

TEST(ForwardModel, TrainPredictionIsStepSixAndItsHiddenPatternBecomesTheContext) {
  core::Rng init(3, core::Stream::kNetworkInit);
  learn::Srn a = learn::make_srn({}, init);
  learn::Srn b = a;
  core::Rng draw(4, core::Stream::kWorld);
  std::vector<float> s(a.params.state), target(a.params.prediction),
      c(a.params.context, learn::kContextReset);
  for (float& v : s) v = draw.uniform(0.0, 1.0) < 0.3 ? 0.8f : 0.0f;
  for (float& v : target) v = draw.uniform(0.0, 1.0) < 0.3 ? 0.8f : 0.0f;
  const float min = 0.5f;
  learn::predict_backprop(a, min, s, c, target, 0.1f);
  std::vector<float> c_next = c;
  learn::train_prediction(b, std::span<const float>(&min, 1), s, c_next, target, 0.1f, c_next);  // in place
  EXPECT_EQ(b.w.w_h_p, a.w.w_h_p);
  EXPECT_EQ(b.w.w_s_h, a.w.w_s_h);
  EXPECT_EQ(c_next, a.pred_hidden);
  EXPECT_NE(c_next, c);
}
