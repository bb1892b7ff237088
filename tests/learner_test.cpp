// The developing robot's ten steps (agent/learner.hpp) on a still world: what each step keeps, when it
// learns, and what a leg start forgets.

#include "autotelic/agent/learner.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <span>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/sim/motor.hpp"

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

namespace {

// A mobile robot's learner (docs/how-to/drives.md): Min of 2 units (turn / 8, drive / 8), Mout of 16 bits.
learn::SrnParams mobile_network() {
  learn::SrnParams p;
  p.motor_in = 2;
  p.motor_out = 16;
  return p;
}

Learner mobile_learner(std::uint64_t seed = 1, LearningParams learning = {}) {
  return make_learner(learning, mobile_network(), learn::CrbpParams{}, learn::SignalParams{}, seed);
}

// The ones among bits [from, from + 8).
int ones(std::span<const float> bits, int from) {
  int k = 0;
  for (int i = from; i < from + 8; ++i) k += bits[i] == 1.0f;
  return k;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST(Learner, ThePapersLearnerReportsTheRobotStill) {
  Learner l = paper_learner(8);
  begin_leg_learner(l);
  for (int k = 0; k < 20; ++k) {
    StepInfo info;
    info.drive_level = 0;
    learner_step(l, square_at(5 + k), info);
    EXPECT_EQ(info.drive_level, sim::kStopLevel);
    EXPECT_EQ(l.drive_level_prev, sim::kStopLevel);
  }
}

TEST(MobileLearner, HasTwoMotorInputsAndSixteenMotorBits) {
  const Learner l = mobile_learner();
  EXPECT_EQ(l.net.w.w_min_h.size(), 2u * 30u);
  EXPECT_EQ(l.net.motor_out.size(), 16u);
  EXPECT_EQ(l.m.size(), 16u);
  EXPECT_EQ(l.target.size(), 16u);
}

// decide() returns the turn group's level (bits 0-7), info.drive_level the drive group's (bits 8-15).
TEST(MobileLearner, TheLevelsAreTheOnesOfEachGroup) {
  constexpr float kStrongBias = 20.0f;  // sets a drive bit's activation near 0 or 1 whatever the inputs
  Learner l = mobile_learner(3);
  begin_leg_learner(l);
  std::array<int, 9> drives{};
  for (int k = 0; k < 200; ++k) {
    // The drive bits' biases ask for k % 9 ones: the levels then vary (the net alone, still, seldom does).
    for (int i = 0; i < 8; ++i) l.net.w.b_mout[8 + i] = i < k % 9 ? kStrongBias : -kStrongBias;
    ++l.net.weight_version;
    StepInfo info;
    const int turn = learner_step(l, square_at(3 + (k * 7) % 33), info);
    ASSERT_EQ(l.m_prev.size(), 16u);  // M_t, now the previous step's
    EXPECT_EQ(turn, ones(l.m_prev, 0)) << k;
    EXPECT_EQ(info.drive_level, ones(l.m_prev, 8)) << k;
    EXPECT_EQ(l.level_prev, turn);
    EXPECT_EQ(l.drive_level_prev, info.drive_level);
    ++drives[info.drive_level];
  }
  int distinct = 0;
  for (int n : drives) distinct += n > 0;
  EXPECT_GE(distinct, 3);  // the drive bits are drawn, not fixed
}

// Step 6 trains the prediction pass on Min = {turn / 8, drive / 8} of M_(t-1): the same bits as steps 4-6
// called by hand, and not those of another drive level.
TEST(MobileLearner, StepSixTakesTheDriveLevelAsTheSecondMotorInput) {
  Learner l = mobile_learner(4);
  begin_leg_learner(l);
  int checked = 0;
  for (int k = 0; k < 200 && checked < 5; ++k) {
    const learn::Srn before = l.net;
    const std::vector<float> s_prev = l.s_prev, c_prev = l.c, m_prev = l.m_prev;
    const bool had_previous = l.has_previous;
    const core::Image s = square_at(3 + (k * 5) % 33);
    StepInfo info;
    learner_step(l, s, info);
    if (!had_previous || info.r == 0) continue;
    const int turn = ones(m_prev, 0), drive = ones(m_prev, 8);
    const auto by_hand = [&](float min_drive) {
      learn::Srn net = before;
      std::vector<float> target(16);
      learn::crbp_target(m_prev, info.r, target);
      learn::motor_backprop(net, s_prev, c_prev, target, info.r > 0 ? 0.5f : 0.1f);
      const std::array<float, 2> min = {sim::motor_input(turn), min_drive};
      learn::predict_backprop(net, min, s_prev, c_prev, s.view(), 0.1f);
      return net;
    };
    const learn::Srn hand = by_hand(sim::motor_input(drive));
    EXPECT_TRUE(same_bits(l.net.w.w_min_h, hand.w.w_min_h)) << k;
    EXPECT_TRUE(same_bits(l.net.w.w_h_p, hand.w.w_h_p)) << k;
    EXPECT_TRUE(same_bits(l.c, hand.pred_hidden)) << k;  // C_t
    const float other = sim::motor_input(drive == 8 ? 0 : drive + 1);
    EXPECT_FALSE(same_bits(l.net.w.w_min_h, by_hand(other).w.w_min_h)) << k;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

// Step 8 predicts P_t from Min = {turn / 8, drive / 8} of M_t.
TEST(MobileLearner, StepEightTakesTheDriveLevelOfTheNewAction) {
  LearningParams off;
  off.enabled = false;  // the weights stay, so a pass by hand on them is step 8's
  Learner l = mobile_learner(5, off);
  begin_leg_learner(l);
  for (int k = 0; k < 20; ++k) {
    const core::Image s = square_at(3 + k);
    StepInfo info;
    const int turn = learner_step(l, s, info);
    learn::Srn net = l.net;
    const std::array<float, 2> min = {sim::motor_input(turn), sim::motor_input(info.drive_level)};
    learn::predict_forward(net, min, s.view(), l.c);
    EXPECT_TRUE(same_bits(l.p_prev, net.prediction)) << k;
  }
}

TEST(MobileLearner, StepsNeverAllocate) {
  Learner l = mobile_learner(7);
  begin_leg_learner(l);
  StepInfo info;
  learner_step(l, square_at(3), info);
  const core::Image a = square_at(4), b = square_at(20);
  const long before = testing_support::allocations();
  for (int k = 0; k < 100; ++k) learner_step(l, k % 3 ? a : b, info);
  EXPECT_EQ(testing_support::allocations(), before);
}

TEST(MobileLearner, SaveAndRestoreGoOnWithTheSameLevels) {
  Learner a = mobile_learner(6);
  begin_leg_learner(a);
  for (int k = 0; k < 40; ++k) {
    StepInfo info;
    learner_step(a, square_at(5 + k % 30), info);
  }
  core::ByteWriter out;
  save_learner(a, out);
  Learner b = mobile_learner(99);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_learner(b, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(learn::encode_network(b.net), learn::encode_network(a.net));
  EXPECT_EQ(b.net.params.motor_in, 2);
  begin_leg_learner(a);
  begin_leg_learner(b);
  for (int k = 0; k < 30; ++k) {
    StepInfo ia, ib;
    EXPECT_EQ(learner_step(a, square_at(30 - k), ia), learner_step(b, square_at(30 - k), ib)) << k;
    EXPECT_EQ(ia.drive_level, ib.drive_level) << k;
  }
  EXPECT_EQ(learn::encode_network(b.net), learn::encode_network(a.net));
}

TEST(MobileLearner, ACheckpointOfThePapersRobotIsRefusedNamingTheMotorSizes) {
  core::ByteWriter out;
  save_learner(paper_learner(1), out);
  Learner l = mobile_learner(1);
  core::ByteReader in(out.bytes());
  const std::string e = restore_learner(l, in);
  EXPECT_NE(e.find("motor sizes 1/8 (motor_in/motor_out) do not match the config's 2/16"), std::string::npos)
      << e;
}
