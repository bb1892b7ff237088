// The developing robot's ten steps (agent/learner.hpp) on a still world: what each step keeps, when it
// learns, and what a leg start forgets.

#include "autotelic/agent/learner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/learn/network_codec.hpp"

using namespace autotelic;
using namespace autotelic::agent;

namespace {

Learner paper_learner(std::uint64_t seed = 1, LearningParams learning = {}) {
  learn::SignalParams signal;
  return make_learner(learning, learn::SrnParams{}, learn::CrbpParams{}, signal, seed);
}

// A 40 x 10 image with a 4 x 4 white square at column `col`.
core::Image square_at(int col) {
  core::Image img(40, 10);
  for (int row = 3; row < 7; ++row)
    for (int c = col; c < col + 4; ++c) img.at(c, row) = 1.0f;
  return img;
}

}  // namespace

TEST(Learner, ALegsFirstStepOnlyActs) {
  Learner l = paper_learner();
  begin_leg_learner(l);
  StepInfo info;
  const std::string before = learn::encode_network(l.net);
  const int level = learner_step(l, square_at(10), info);
  EXPECT_GE(level, 0);
  EXPECT_LE(level, 8);
  EXPECT_TRUE(info.has_feedback);
  EXPECT_FALSE(info.has_prediction);
  EXPECT_EQ(info.r, 0);
  EXPECT_EQ(info.tau, 0.0);
  EXPECT_EQ(learn::encode_network(l.net), before);  // no learning without a previous step
  for (float c : l.c) EXPECT_EQ(c, 0.5f);           // C keeps the leg's reset
}

TEST(Learner, TheSecondStepComparesWithThePredictionOfTheFirst) {
  Learner l = paper_learner(2);
  begin_leg_learner(l);
  StepInfo first, second;
  learner_step(l, square_at(10), first);
  const std::vector<float> p_first = l.p_prev;  // P_1, made at step 8 of t = 1
  const core::Image s2 = square_at(11);
  learner_step(l, s2, second);
  ASSERT_TRUE(second.has_prediction);
  EXPECT_TRUE(l.compared);
  EXPECT_EQ(l.p_used, p_first);  // prediction_used: what S_2 was compared with
  for (std::size_t i = 0; i < p_first.size(); ++i) EXPECT_EQ(l.error_map[i], s2.data[i] - p_first[i]);
  double plain = 0.0;
  for (std::size_t i = 0; i < p_first.size(); ++i) {
    const double e = static_cast<double>(s2.data[i]) - p_first[i];
    plain += e * e;
  }
  EXPECT_NEAR(second.tss, plain, 1e-12 * plain);  // the same sum in a fixed order of its own
}

TEST(Learner, WithLearningOffTheWeightsNeverChange) {
  // learning.enabled = false (`autotelic eval`): steps 4-6 are skipped whatever r is.
  LearningParams off;
  off.enabled = false;
  Learner l = paper_learner(3, off);
  begin_leg_learner(l);
  const std::string before = learn::encode_network(l.net);
  for (int k = 0; k < 50; ++k) {
    StepInfo info;
    learner_step(l, square_at(5 + k % 20), info);
  }
  EXPECT_EQ(learn::encode_network(l.net), before);
}

TEST(Learner, LearningChangesOnlyWhenRIsNotZero) {
  Learner l = paper_learner(4);
  begin_leg_learner(l);
  int learned = 0, skipped = 0;
  for (int k = 0; k < 60; ++k) {
    const std::string before = learn::encode_network(l.net);
    StepInfo info;
    learner_step(l, square_at(5 + (k * 7) % 30), info);
    const bool changed = learn::encode_network(l.net) != before;
    EXPECT_EQ(changed, info.r != 0 && info.has_prediction) << "step " << k;
    (changed ? learned : skipped) += 1;
  }
  EXPECT_GT(learned, 0);
}

TEST(Learner, ALegStartResetsTheContextAndForgetsThePreviousStep) {
  Learner l = paper_learner(5);
  begin_leg_learner(l);
  for (int k = 0; k < 5; ++k) {
    StepInfo info;
    learner_step(l, square_at(8 + k), info);
  }
  begin_leg_learner(l);
  for (float c : l.c) EXPECT_EQ(c, 0.5f);
  StepInfo info;
  learner_step(l, square_at(20), info);
  EXPECT_FALSE(info.has_prediction);
  EXPECT_EQ(info.r, 0);
}

TEST(Learner, SaveAndRestoreCarryNetworkMotorStreamAndSignal) {
  Learner a = paper_learner(6);
  begin_leg_learner(a);
  for (int k = 0; k < 20; ++k) {
    StepInfo info;
    learner_step(a, square_at(5 + k), info);
  }
  core::ByteWriter out;
  save_learner(a, out);
  Learner b = paper_learner(99);  // other weights and another motor stream
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_learner(b, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(b.motor, a.motor);
  EXPECT_EQ(learn::encode_network(b.net), learn::encode_network(a.net));
  begin_leg_learner(a);
  begin_leg_learner(b);
  for (int k = 0; k < 30; ++k) {
    StepInfo ia, ib;
    EXPECT_EQ(learner_step(a, square_at(30 - k), ia), learner_step(b, square_at(30 - k), ib)) << k;
  }
}

TEST(Learner, AdoptingANetworkOfOtherSizesIsRefusedNamingThem) {
  Learner l = paper_learner();
  learn::SrnParams small;
  small.hidden = small.context = 5;
  core::Rng init(1);
  const std::string e = adopt_network(l, learn::make_srn(small, init));
  EXPECT_NE(e.find("do not match"), std::string::npos) << e;
}

TEST(Learner, StepsNeverAllocate) {
  Learner l = paper_learner(7);
  begin_leg_learner(l);
  StepInfo info;
  learner_step(l, square_at(3), info);
  const core::Image next = square_at(4);
  const long before = testing_support::allocations();
  for (int k = 0; k < 100; ++k) learner_step(l, next, info);
  EXPECT_EQ(testing_support::allocations(), before);
}

TEST(Learner, AGivenSignalIsTheOneItSteps) {
  learn::SignalParams params;
  auto given = learn::make_signal("visual-centroid", params);
  const learn::Signal* address = given.get();
  Learner l = make_learner(LearningParams{}, learn::SrnParams{}, learn::CrbpParams{}, std::move(given), 1);
  EXPECT_EQ(l.signal.get(), address);
  EXPECT_EQ(l.signal->name(), "visual-centroid");
}

TEST(Learner, AGivenSignalOfTheConfigsNameStepsLikeTheNamedOne) {
  LearningParams learning;
  Learner named = paper_learner(5, learning);
  Learner given = make_learner(learning, learn::SrnParams{}, learn::CrbpParams{},
                               learn::make_signal(learning.signal, learn::SignalParams{}), 5);
  begin_leg_learner(named);
  begin_leg_learner(given);
  for (int k = 0; k < 20; ++k) {
    StepInfo a, b;
    EXPECT_EQ(learner_step(named, square_at(k % 30), a), learner_step(given, square_at(k % 30), b));
    EXPECT_EQ(a.r, b.r);
  }
  EXPECT_EQ(learn::encode_network(named.net), learn::encode_network(given.net));
}
