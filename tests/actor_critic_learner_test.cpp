// The actor-critic learner (agent/actor_critic.cpp) on still images: a task whose reward comes two steps
// after the action that earns it, which a learner with returns learns and CRBP (the step's own r for the
// step's own action) does not; and what its step keeps and reports.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/agent/actor_critic.hpp"
#include "autotelic/agent/learner.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/sim/motor.hpp"
#include "delayed_reward.hpp"

using namespace autotelic;
using namespace autotelic::agent;
using testing_support::DelayedReward;
using testing_support::kRight;
using testing_support::square_at;

namespace {

// The actor-critic's own memory of a learner it trains.
const ActorCriticMemory& memory(const Learner& l) {
  const ActorCriticMemory* m = actor_critic_memory(l);
  EXPECT_NE(m, nullptr);
  return *m;
}

LearningParams task_params(const char* kind, double gamma) {
  LearningParams p;
  p.learner = kind;
  p.ac.gamma = gamma;
  p.ac.lambda = 0.9;
  p.ac.eta_actor = 0.01f;
  p.ac.eta_critic = 0.05f;
  p.ac.reward_norm = learn::RewardNorm::kNone;
  return p;
}

// The share of right turns at image A over the last 500 of 3000 episodes.
double right_share(const char* kind, double now, double later, double left_now, std::uint64_t seed,
                   double gamma = 0.9) {
  Learner l = make_learner(task_params(kind, gamma), learn::SrnParams{}, learn::CrbpParams{},
                           std::make_unique<DelayedReward>(now, later, left_now), seed);
  return testing_support::right_share(l);
}

}  // namespace

// Turning right costs 1 at once and earns 2 two steps later: a return of -1 + 0.9 * 2 = 0.8 against left's 0.
TEST(DelayedReward, TheActorCriticLearnsARewardTwoStepsLate) {
  for (std::uint64_t seed : {1, 2, 3, 4}) EXPECT_GT(right_share("actor-critic", -1, 2, 0, seed), 0.9);
}

// CRBP credits the right turn with the cost only, and the later reward with the action after it.
TEST(DelayedReward, CrbpDoesNotLearnARewardTwoStepsLate) {
  for (std::uint64_t seed : {1, 2, 3, 4}) EXPECT_LT(right_share("crbp", -1, 2, 0, seed), 0.1);
}

// With gamma 0 the return is the step's own reward: the actor-critic then shuns the cost as CRBP does (it is
// the return, not the learner's machinery, that wins above).
TEST(DelayedReward, WithoutDiscountTheActorCriticShunsTheCostToo) {
  for (std::uint64_t seed : {1, 2, 3}) EXPECT_LT(right_share("actor-critic", -1, 2, 0, seed, 0.0), 0.1);
}

// The harness is not what stops CRBP: a reward at once (right +1, left -1) it learns (here in 6 of seeds
// 1-8).
TEST(DelayedReward, CrbpLearnsTheRewardWhenItComesAtOnce) {
  for (std::uint64_t seed : {1, 2, 3}) EXPECT_GT(right_share("crbp", 1, 0, -1, seed), 0.9);
}

namespace {

Learner paper_actor_critic(std::uint64_t seed = 1, const std::string& signal = "error-centroid") {
  LearningParams p;
  p.learner = "actor-critic";
  p.signal = signal;
  return make_learner(p, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, seed);
}

// Steps `n` moving squares through `l`, a leg every 50 steps; returns the levels.
std::vector<int> drive(Learner& l, int n, int from = 0) {
  std::vector<int> levels;
  for (int k = from; k < from + n; ++k) {
    if (k % 50 == 0) begin_leg_learner(l);
    StepInfo info;
    levels.push_back(learner_step(l, Percept(square_at(3 + (k * 7) % 33), 0.1 * (k % 9)), info));
  }
  return levels;
}

}  // namespace

TEST(ActorCriticLearner, HasAValueUnitStartingAtZero) {
  const Learner l = paper_actor_critic();
  EXPECT_EQ(l.net.params.value, 1);
  EXPECT_EQ(l.net.w.w_h_v, std::vector<float>(30, 0.0f));
  EXPECT_EQ(l.net.w.b_v, std::vector<float>(1, 0.0f));
}

TEST(ActorCriticLearner, SharesCrbpsInitialWeights) {
  LearningParams crbp;
  const Learner a = paper_actor_critic(4);
  const Learner b = make_learner(crbp, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, 4);
  EXPECT_EQ(a.net.w.w_s_h, b.net.w.w_s_h);
  EXPECT_EQ(a.net.w.w_h_mout, b.net.w.w_h_mout);
  EXPECT_EQ(a.net.w.b_p, b.net.w.b_p);
}

TEST(ActorCriticLearner, ReportsValueAndTdError) {
  Learner l = paper_actor_critic();
  begin_leg_learner(l);
  StepInfo first, second;
  learner_step(l, square_at(10), first);
  EXPECT_TRUE(first.has_value);
  EXPECT_FALSE(first.has_td_error);  // a leg's first step has no previous V
  learner_step(l, square_at(11), second);
  EXPECT_TRUE(second.has_td_error);
  EXPECT_TRUE(std::isfinite(second.td_error));
}

TEST(ActorCriticLearner, LearnsOnEveryStepAndNotWhenDisabled) {
  Learner on = paper_actor_critic();
  drive(on, 200);
  EXPECT_NE(on.net.w.w_h_v, std::vector<float>(30, 0.0f));
  Learner off = paper_actor_critic();
  off.params.enabled = false;
  const std::string before = learn::encode_network(off.net);
  drive(off, 200);
  EXPECT_EQ(learn::encode_network(off.net), before);
}

TEST(ActorCriticLearner, MotorOffControlLeavesTheActorsOutputWeightsAlone) {
  Learner l = paper_actor_critic();
  l.params.ac.eta_actor = 0.0f;
  const std::vector<float> before = l.net.w.w_h_mout;
  drive(l, 300);
  EXPECT_EQ(l.net.w.w_h_mout, before);                     // H->Mout is the actor's alone
  EXPECT_NE(l.net.w.w_h_v, std::vector<float>(30, 0.0f));  // the critic learns
}

TEST(ActorCriticLearner, ALegStartClearsTheTraces) {
  Learner l = paper_actor_critic();
  drive(l, 20);
  begin_leg_learner(l);
  for (float v : memory(l).traces.w_s_h) ASSERT_EQ(v, 0.0f);
  for (float v : memory(l).traces.w_h_v) ASSERT_EQ(v, 0.0f);
}

TEST(ActorCriticLearner, SameSeedSameLevels) {
  Learner a = paper_actor_critic(3), b = paper_actor_critic(3);
  EXPECT_EQ(drive(a, 300), drive(b, 300));
  EXPECT_EQ(learn::encode_network(a.net), learn::encode_network(b.net));
}

TEST(ActorCriticLearner, SaveAndRestoreGoOnWithTheSameBits) {
  for (const char* signal : {"error-centroid", "prediction-error", "external-score"}) {
    Learner a = paper_actor_critic(2, signal);
    drive(a, 150);
    core::ByteWriter out;
    save_learner(a, out);
    Learner b = paper_actor_critic(2, signal);
    core::ByteReader in(out.bytes());
    ASSERT_EQ(restore_learner(b, in), "") << signal;
    // A checkpoint is taken at a trial boundary, where a leg starts: drive() starts one at step 150.
    EXPECT_EQ(drive(a, 200, 150), drive(b, 200, 150)) << signal;
    EXPECT_EQ(learn::encode_network(a.net), learn::encode_network(b.net)) << signal;
    EXPECT_EQ(memory(a).reward_scale.variance, memory(b).reward_scale.variance) << signal;
  }
}

// With both rates 0 the weights and V stay 0, so delta_t is the reward itself: the scaled interest of a
// scalar signal (here the score handed in), the r of a map signal.
TEST(ActorCriticLearner, TheRewardIsTheScaledInterestOrTheMapsR) {
  for (learn::RewardNorm norm : {learn::RewardNorm::kStd, learn::RewardNorm::kNone}) {
    Learner l = paper_actor_critic(1, "external-score");
    l.params.ac.eta_actor = l.params.ac.eta_critic = 0.0f;
    l.params.ac.reward_norm = norm;
    EXPECT_TRUE(memory(l).scalar_reward);
    learn::RewardScale expected;
    begin_leg_learner(l);
    for (int k = 0; k < 40; ++k) {
      const double score = 0.05 * (k % 7);
      StepInfo info;
      learner_step(l, Percept(square_at(3 + k % 30), score), info);
      if (k == 0) continue;  // a leg's first step has no TD error
      const double reward =
          norm == learn::RewardNorm::kNone ? score : learn::scaled_reward(expected, 0.01, score);
      ASSERT_TRUE(info.has_td_error);
      EXPECT_EQ(info.td_error, reward) << k;
    }
  }
  Learner m = paper_actor_critic(1, "error-centroid");
  EXPECT_FALSE(memory(m).scalar_reward);
  m.params.ac.eta_actor = m.params.ac.eta_critic = 0.0f;
  begin_leg_learner(m);
  for (int k = 0; k < 40; ++k) {
    StepInfo info;
    learner_step(m, square_at(3 + (k * 5) % 30), info);
    if (info.has_td_error) {
      EXPECT_EQ(info.td_error, info.r) << k;
    }
  }
}

TEST(ActorCriticLearner, TakesACrbpNetworkWithAZeroValueUnit) {
  LearningParams crbp;
  Learner trained = make_learner(crbp, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, 9);
  drive(trained, 300);
  Learner l = paper_actor_critic();
  ASSERT_EQ(adopt_network(l, trained.net), "");
  EXPECT_EQ(l.net.w.w_s_h, trained.net.w.w_s_h);
  EXPECT_EQ(l.net.w.w_h_v, std::vector<float>(30, 0.0f));
  // and the other way: a crbp learner leaves the value unit out
  Learner back = make_learner(crbp, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, 9);
  ASSERT_EQ(adopt_network(back, l.net), "");
  EXPECT_TRUE(back.net.w.w_h_v.empty());
}

TEST(ActorCriticLearner, ACheckpointOfTheOtherLearnerIsRefused) {
  LearningParams crbp;
  Learner a = make_learner(crbp, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, 1);
  core::ByteWriter out;
  save_learner(a, out);
  Learner b = paper_actor_critic();
  core::ByteReader in(out.bytes());
  EXPECT_NE(restore_learner(b, in), "");
}

TEST(ActorCriticLearner, StepDoesNotAllocate) {
  for (learn::AcSampling sampling : {learn::AcSampling::kUnit, learn::AcSampling::kTau}) {
    Learner l = paper_actor_critic(1, "prediction-error");
    l.params.ac.sampling = sampling;
    l.params.ac.entropy = 0.01;
    drive(l, 60);  // the first steps, whatever they size, are done
    const core::Image a = square_at(4), b = square_at(20);
    StepInfo info;
    const long before = testing_support::allocations();
    for (int k = 0; k < 100; ++k) {
      if (k % 50 == 0) begin_leg_learner(l);
      learner_step(l, Percept(k % 3 ? a : b, 0.25), info);
    }
    EXPECT_EQ(testing_support::allocations(), before);
  }
}

namespace {

// A mobile robot's actor-critic (docs/how-to/drives.md): Min of 2 units (turn / 8, drive / 8), Mout of 16
// bits.
Learner mobile_actor_critic(std::uint64_t seed = 1, const std::string& signal = "error-centroid") {
  LearningParams p;
  p.learner = "actor-critic";
  p.signal = signal;
  learn::SrnParams net;
  net.motor_in = 2;
  net.motor_out = 16;
  return make_learner(p, net, learn::CrbpParams{}, learn::SignalParams{}, seed);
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

TEST(MobileActorCritic, HasBernoulliUnitsAndTracesForAllSixteenBits) {
  const Learner l = mobile_actor_critic();
  EXPECT_EQ(memory(l).probs.size(), 16u);
  EXPECT_EQ(memory(l).unit_grad.size(), 16u);
  EXPECT_EQ(memory(l).traces.w_h_mout.size(), 30u * 16u);
  EXPECT_EQ(memory(l).traces.b_mout.size(), 16u);
}

// decide() returns the turn group's level (bits 0-7), info.drive_level the drive group's (bits 8-15).
TEST(MobileActorCritic, TheLevelsAreTheOnesOfEachGroup) {
  Learner l = mobile_actor_critic(3);
  std::array<int, 9> drives{};
  for (int k = 0; k < 200; ++k) {
    if (k % 50 == 0) begin_leg_learner(l);
    StepInfo info;
    const int turn = learner_step(l, square_at(3 + (k * 7) % 33), info);
    EXPECT_EQ(turn, ones(l.m_prev, 0)) << k;
    EXPECT_EQ(info.drive_level, ones(l.m_prev, 8)) << k;
    EXPECT_EQ(l.drive_level_prev, info.drive_level);
    ++drives[info.drive_level];
  }
  int distinct = 0;
  for (int n : drives) distinct += n > 0;
  EXPECT_GE(distinct, 3);  // the drive bits are drawn from the policy's units 8-15
}

// Step 6 (on every step) trains the prediction pass on Min = {turn / 8, drive / 8} of M_(t-1): the
// prediction weights are those of a hand call, and not those of another drive level.
TEST(MobileActorCritic, StepSixTakesTheDriveLevelAsTheSecondMotorInput) {
  Learner l = mobile_actor_critic(4);
  begin_leg_learner(l);
  StepInfo first;
  learner_step(l, square_at(6), first);
  for (int k = 0; k < 10; ++k) {
    const learn::Srn before = l.net;
    const std::vector<float> s_prev = l.s_prev, c_prev = l.c;
    const int turn = l.level_prev, drive = l.drive_level_prev;
    const core::Image s = square_at(7 + 2 * k);
    StepInfo info;
    learner_step(l, s, info);
    const auto by_hand = [&](int drive_level) {
      learn::Srn net = before;
      const std::array<float, 2> min = {sim::motor_input(turn), sim::motor_input(drive_level)};
      learn::predict_backprop(net, min, s_prev, c_prev, s.view(), 0.1f);
      return net;
    };
    const learn::Srn hand = by_hand(drive);
    // The TD update changes the actor's and the critic's weights only; Min->H and H->P are step 6's.
    EXPECT_TRUE(same_bits(l.net.w.w_min_h, hand.w.w_min_h)) << k;
    EXPECT_TRUE(same_bits(l.net.w.w_h_p, hand.w.w_h_p)) << k;
    EXPECT_TRUE(same_bits(l.net.w.b_p, hand.w.b_p)) << k;
    EXPECT_TRUE(same_bits(l.c, hand.pred_hidden)) << k;  // C_t
    EXPECT_FALSE(same_bits(l.net.w.w_min_h, by_hand(drive == 8 ? 0 : drive + 1).w.w_min_h)) << k;
  }
}

TEST(MobileActorCritic, StepDoesNotAllocate) {
  for (learn::AcSampling sampling : {learn::AcSampling::kUnit, learn::AcSampling::kTau}) {
    Learner l = mobile_actor_critic(1, "prediction-error");
    l.params.ac.sampling = sampling;
    l.params.ac.entropy = 0.01;
    drive(l, 60);
    const core::Image a = square_at(4), b = square_at(20);
    StepInfo info;
    const long before = testing_support::allocations();
    for (int k = 0; k < 100; ++k) {
      if (k % 50 == 0) begin_leg_learner(l);
      learner_step(l, Percept(k % 3 ? a : b, 0.25), info);
    }
    EXPECT_EQ(testing_support::allocations(), before);
  }
}

TEST(MobileActorCritic, SaveAndRestoreGoOnWithTheSameBits) {
  Learner a = mobile_actor_critic(2, "prediction-error");
  drive(a, 150);
  core::ByteWriter out;
  save_learner(a, out);
  Learner b = mobile_actor_critic(2, "prediction-error");
  core::ByteReader in(out.bytes());
  ASSERT_EQ(restore_learner(b, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(memory(b).traces.w_h_mout, memory(a).traces.w_h_mout);
  for (int k = 150; k < 350; ++k) {
    if (k % 50 == 0) {
      begin_leg_learner(a);
      begin_leg_learner(b);
    }
    StepInfo ia, ib;
    const core::Image image = square_at(3 + (k * 7) % 33);
    const Percept in_k(image, 0.1 * (k % 9));
    EXPECT_EQ(learner_step(a, in_k, ia), learner_step(b, in_k, ib)) << k;
    EXPECT_EQ(ia.drive_level, ib.drive_level) << k;
  }
  EXPECT_EQ(learn::encode_network(a.net), learn::encode_network(b.net));
}
