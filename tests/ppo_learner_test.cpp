// The PPO learner (agent/ppo.cpp) with both policies: a reward two steps late, which it learns and CRBP does
// not; its loss gradient against finite differences; what an update reports; save and restore mid-rollout;
// the mobile robot's two motor groups; held actions (ppo.action_repeat); and no allocation in the step,
// updates included.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/agent/learners.hpp"
#include "autotelic/agent/ppo.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "delayed_reward.hpp"

using namespace autotelic;
using namespace autotelic::agent;
using testing_support::DelayedReward;
using testing_support::kRight;
using testing_support::square_at;

namespace {

constexpr learn::PpoPolicy kPolicies[] = {learn::PpoPolicy::kSrn, learn::PpoPolicy::kMlp};

const char* name_of(learn::PpoPolicy p) { return p == learn::PpoPolicy::kSrn ? "srn" : "mlp"; }

LearningParams ppo_params(learn::PpoPolicy policy, int rollout = 64) {
  LearningParams p;
  p.learner = "ppo";
  p.ppo.policy = policy;
  p.ppo.rollout_steps = rollout;
  p.ppo.minibatches = 4;
  p.ppo.action_repeat = 1;  // a draw every step unless a test says otherwise
  return p;
}

PpoMemory& memory(Learner& l) {
  PpoMemory* m = ppo_memory(l);
  EXPECT_NE(m, nullptr);
  return *m;
}

Learner paper_ppo(learn::PpoPolicy policy, std::uint64_t seed = 1,
                  const std::string& signal = "error-centroid", int rollout = 64, bool mobile = false,
                  int repeat = 1) {
  LearningParams p = ppo_params(policy, rollout);
  p.signal = signal;
  p.ppo.action_repeat = repeat;
  learn::SrnParams net;
  if (mobile) {
    net.motor_in = 2;
    net.motor_out = 16;
  }
  return make_learner(p, net, learn::CrbpParams{}, learn::SignalParams{}, seed);
}

// Steps `n` moving squares through `l`, a leg every 50 steps; returns the levels (turn, and drive * 9 on a
// mobile robot).
std::vector<int> drive(Learner& l, int n, int from = 0) {
  std::vector<int> levels;
  for (int k = from; k < from + n; ++k) {
    if (k % 50 == 0) begin_leg_learner(l);
    StepInfo info;
    const int level = learner_step(l, Percept(square_at(3 + (k * 7) % 33), 0.1 * (k % 9)), info);
    levels.push_back(level + 9 * info.drive_level);
  }
  return levels;
}

// The share of right turns at image A over the last 500 of 3000 three-step episodes (the actor-critic's
// task, delayed_reward.hpp), with the interest as the reward (no scaling needed: it is already of order 1,
// but PPO's scaling runs anyway).
double right_share(const LearningParams& p, double now, double later, std::uint64_t seed) {
  Learner l = make_learner(p, learn::SrnParams{}, learn::CrbpParams{},
                           std::make_unique<DelayedReward>(now, later, 0.0), seed);
  return testing_support::right_share(l);
}

}  // namespace

// Turning right costs 1 at once and earns 2 two steps later (a return of -1 + 0.99^2 2 > 0 against 0).
TEST(PpoDelayedReward, BothPoliciesLearnARewardTwoStepsLate) {
  for (learn::PpoPolicy policy : kPolicies) {
    LearningParams p = ppo_params(policy, 96);
    p.ppo.lr = 0.003;
    for (std::uint64_t seed : {1, 2, 3}) EXPECT_GT(right_share(p, -1, 2, seed), 0.9) << name_of(policy);
  }
}

TEST(PpoDelayedReward, CrbpDoesNot) {
  LearningParams p;
  for (std::uint64_t seed : {1, 2, 3}) EXPECT_LT(right_share(p, -1, 2, seed), 0.1);
}

// The harness is not what makes PPO turn right: with no later reward it shuns the cost.
TEST(PpoDelayedReward, WithoutTheLaterRewardPpoShunsTheCost) {
  for (learn::PpoPolicy policy : kPolicies) {
    LearningParams p = ppo_params(policy, 96);
    p.ppo.lr = 0.003;
    EXPECT_LT(right_share(p, -1, 0, 1), 0.1) << name_of(policy);
  }
}

// The loss of a minibatch (clipped surrogate, value loss, entropy bonus) against central finite differences
// of the policy's weights, for both policies, with the stored log-probabilities from other weights (the
// ratio is not 1) and a clip wide enough that no sample sits on its kink.
TEST(PpoLearner, TheLossGradientMatchesFiniteDifferences) {
  for (learn::PpoPolicy policy : kPolicies) {
    Learner l = paper_ppo(policy, 5, "prediction-error", 64);
    l.params.ppo.clip = 10.0;
    l.params.ppo.ent_coef = 0.05;
    drive(l, 40);  // 40 transitions stored, no update yet
    PpoMemory& m = memory(l);
    ASSERT_EQ(m.rollout.count, 40);
    core::Rng noise(3);
    for (int k = 0; k < 40; ++k) m.rollout.ret[k] = static_cast<float>(noise.uniform(-1.0, 1.0));
    std::vector<double> advantage(40);
    for (double& a : advantage) a = noise.uniform(-2.0, 2.0);
    // The weights move away from those that acted, so that the ratios differ from 1.
    std::vector<float>& out_w = policy == learn::PpoPolicy::kSrn ? l.net.w.w_h_mout : m.actor.w.w3;
    for (float& w : out_w) w += static_cast<float>(noise.uniform(-0.3, 0.3));
    auto loss = [&]() {
      double sum = 0.0;
      for (int k = 0; k < 40; ++k) sum += add_sample_gradient(l, m, k, advantage[k], 1.0 / 40).loss;
      return sum;
    };
    auto zero = [&]() {
      for (auto* g : {&m.grad.w_s_h, &m.grad.w_c_h, &m.grad.b_h, &m.grad.w_h_mout, &m.grad.b_mout,
                      &m.grad.w_h_v, &m.grad.b_v})
        std::fill(g->begin(), g->end(), 0.0f);
      m.actor_grad.for_each([](std::vector<float>& g) { std::fill(g.begin(), g.end(), 0.0f); });
      m.critic_grad.for_each([](std::vector<float>& g) { std::fill(g.begin(), g.end(), 0.0f); });
    };
    zero();
    loss();
    struct Checked {
      std::vector<float>* w;
      std::vector<float> g;
      const char* name;
    };
    std::vector<Checked> checked;
    if (policy == learn::PpoPolicy::kSrn) {
      checked = {{&l.net.w.w_h_mout, m.grad.w_h_mout, "w_h_mout"},
                 {&l.net.w.b_h, m.grad.b_h, "b_h"},
                 {&l.net.w.w_c_h, m.grad.w_c_h, "w_c_h"},
                 {&l.net.w.w_h_v, m.grad.w_h_v, "w_h_v"},
                 {&l.net.w.b_v, m.grad.b_v, "b_v"},
                 {&l.net.w.b_mout, m.grad.b_mout, "b_mout"}};
    } else {
      checked = {{&m.actor.w.w3, m.actor_grad.w3, "actor w3"},
                 {&m.actor.w.w1, m.actor_grad.w1, "actor w1"},
                 {&m.actor.w.b2, m.actor_grad.b2, "actor b2"},
                 {&m.critic.w.w1, m.critic_grad.w1, "critic w1"},
                 {&m.critic.w.w3, m.critic_grad.w3, "critic w3"}};
    }
    constexpr float kEps = 2e-3f;
    int compared = 0;
    for (Checked& c : checked) {
      const std::size_t stride = c.w->size() > 200 ? c.w->size() / 37 : 1;
      for (std::size_t i = 0; i < c.w->size(); i += stride) {
        const float keep = (*c.w)[i];
        (*c.w)[i] = keep + kEps;
        const double up = loss();
        (*c.w)[i] = keep - kEps;
        const double down = loss();
        (*c.w)[i] = keep;
        const double fd = (up - down) / (2.0 * kEps);
        EXPECT_NEAR(c.g[i], fd, 2e-3 + 0.03 * std::abs(fd))
            << name_of(policy) << " " << c.name << "[" << i << "]";
        ++compared;
      }
    }
    EXPECT_GT(compared, 100);
  }
}

TEST(PpoLearner, AnUpdateEndsEachFullRolloutAndReportsItsStatistics) {
  for (learn::PpoPolicy policy : kPolicies) {
    Learner l = paper_ppo(policy, 2, "prediction-error", 32);
    begin_leg_learner(l);
    int updates = 0;
    for (int k = 0; k < 100; ++k) {
      StepInfo info;
      learner_step(l, Percept(square_at(3 + (k * 7) % 33), 0.0), info);
      EXPECT_TRUE(info.has_value);
      if (info.has_update) {
        ++updates;
        EXPECT_EQ(k % 32, 0) << "the update comes with the reward of the rollout's last transition";
        EXPECT_GE(info.approx_kl, 0.0);
        EXPECT_GE(info.clip_fraction, 0.0);
        EXPECT_LE(info.clip_fraction, 1.0);
        EXPECT_GT(info.entropy, 0.0);
      }
    }
    EXPECT_EQ(updates, 3) << name_of(policy);  // at steps 32, 64 and 96
  }
}

TEST(PpoLearner, LearnsAndNotWhenDisabledOrAtRateZero) {
  for (learn::PpoPolicy policy : kPolicies) {
    Learner on = paper_ppo(policy, 1, "prediction-error", 32);
    const std::vector<float> before = on.net.w.w_h_mout;
    const std::vector<float> actor_before = memory(on).actor.w.w3;
    drive(on, 100);
    if (policy == learn::PpoPolicy::kSrn) {
      EXPECT_NE(on.net.w.w_h_mout, before);
    } else {
      EXPECT_NE(memory(on).actor.w.w3, actor_before);
      EXPECT_EQ(on.net.w.w_h_mout, before);  // the srn's motor pass is not the policy
    }
    Learner off = paper_ppo(policy, 1, "prediction-error", 32);
    off.params.enabled = false;
    const std::string network = learn::encode_network(off.net);
    drive(off, 100);
    EXPECT_EQ(learn::encode_network(off.net), network);
    EXPECT_EQ(memory(off).rollout.count, 0);
    Learner zero = paper_ppo(policy, 1, "prediction-error", 32);  // the motor-learning-off control
    zero.params.ppo.lr = 0.0;
    drive(zero, 100);
    EXPECT_EQ(zero.net.w.w_h_mout, before);
    EXPECT_EQ(memory(zero).actor.w.w3, actor_before);
    EXPECT_NE(zero.net.w.w_h_p, Learner(paper_ppo(policy, 1)).net.w.w_h_p);  // step 6 still learns
  }
}

TEST(PpoLearner, SameSeedSameLevels) {
  for (learn::PpoPolicy policy : kPolicies) {
    Learner a = paper_ppo(policy, 3), b = paper_ppo(policy, 3);
    EXPECT_EQ(drive(a, 300), drive(b, 300)) << name_of(policy);
    Learner c = paper_ppo(policy, 4);
    EXPECT_NE(drive(c, 300), drive(a, 300, 300)) << name_of(policy);
  }
}

// A checkpoint is taken at a trial boundary, mid-rollout: restored, the run goes on with the same bits, with
// a draw every step and with each draw held for 3 steps (the held action's reward so far is in the rollout).
TEST(PpoLearner, SaveAndRestoreMidRolloutGoOnWithTheSameBits) {
  for (learn::PpoPolicy policy : kPolicies) {
    for (const char* signal : {"error-centroid", "prediction-error"}) {
      for (int repeat : {1, 3}) {
        Learner a = paper_ppo(policy, 2, signal, 64, false, repeat);
        drive(a, 150);  // repeat 1: two updates, 22 transitions into the third rollout
        ASSERT_EQ(memory(a).rollout.count, repeat == 1 ? 22 : 51);  // repeat 3: 17 draws a leg of 50 steps
        core::ByteWriter out;
        save_learner(a, out);
        Learner b = paper_ppo(policy, 2, signal, 64, false, repeat);
        core::ByteReader in(out.bytes());
        ASSERT_EQ(restore_learner(b, in), "") << signal;
        EXPECT_EQ(in.remaining(), 0u);
        EXPECT_EQ(drive(a, 200, 150), drive(b, 200, 150))
            << name_of(policy) << " " << signal << " " << repeat;
        EXPECT_EQ(learn::encode_network(a.net), learn::encode_network(b.net));
        EXPECT_EQ(memory(a).actor.w.w1, memory(b).actor.w.w1);
        EXPECT_EQ(memory(a).adam.m, memory(b).adam.m);
      }
    }
  }
}

// ppo.action_repeat 3: each drawn action is held 3 steps from a leg's start (a leg start draws anew), one
// transition per draw, whose reward is the sum of the rewards of the steps after it up to the next draw.
TEST(PpoLearner, AHeldActionIsOneTransitionWithItsStepsRewardsSummed) {
  for (learn::PpoPolicy policy : kPolicies) {
    for (bool mobile : {false, true}) {
      Learner l = paper_ppo(policy, 4, "error-centroid", 64, mobile, 3);  // map route: the reward is r
      std::vector<int> codes, draws;
      std::vector<double> r;
      for (int k = 0; k < 100; ++k) {
        if (k % 50 == 0) begin_leg_learner(l);
        StepInfo info;
        const int level = learner_step(l, Percept(square_at(3 + (k * 7) % 33), 0.0), info);
        codes.push_back(level + 9 * info.drive_level);
        r.push_back(info.r);
        EXPECT_EQ(info.has_value, (k % 50) % 3 == 0) << k;  // a draw reports V(S_t); a held step does not
        if (info.has_value) draws.push_back(k);
        EXPECT_FALSE(info.has_update);
      }
      for (int k = 0; k < 100; ++k) {
        if ((k % 50) % 3 != 0) {
          EXPECT_EQ(codes[k], codes[k - 1]) << name_of(policy) << " step " << k;
        }
      }
      const learn::Rollout& rollout = memory(l).rollout;
      ASSERT_EQ(rollout.count, 34);
      ASSERT_EQ(draws.size(), 34u);
      int changes = 0;
      for (std::size_t j = 0; j + 1 < draws.size(); ++j) {
        double sum = 0.0;
        for (int t = draws[j] + 1; t <= draws[j + 1]; ++t) sum += r[t];
        EXPECT_EQ(rollout.reward[j], static_cast<float>(sum)) << name_of(policy) << " transition " << j;
        changes += codes[draws[j]] != codes[draws[j + 1]];
      }
      EXPECT_GT(changes, 10) << "the draws are not all the same action";
    }
  }
}

TEST(PpoLearner, ATruncatedCheckpointIsRefused) {
  Learner a = paper_ppo(learn::PpoPolicy::kMlp, 2);
  drive(a, 70);
  core::ByteWriter out;
  save_learner(a, out);
  for (std::size_t cut : {out.bytes().size() - 1, out.bytes().size() - 5000}) {
    Learner b = paper_ppo(learn::PpoPolicy::kMlp, 2);
    core::ByteReader in(std::string_view(out.bytes()).substr(0, cut));
    EXPECT_NE(restore_learner(b, in), "");
  }
}

// A mobile robot: the srn draws 16 Bernoulli bits, the mlp a turn and a drive level, each from its own head.
TEST(MobilePpo, BothPoliciesDriveWithBothGroups) {
  for (learn::PpoPolicy policy : kPolicies) {
    Learner l = paper_ppo(policy, 1, "prediction-error", 32, true);
    EXPECT_EQ(memory(l).groups, 2);
    std::vector<int> turns(9), drives(9);
    for (int code : drive(l, 400)) {
      ++turns[code % 9];
      ++drives[code / 9];
    }
    int turn_levels = 0, drive_levels = 0;
    for (int k = 0; k < 9; ++k) turn_levels += turns[k] > 0, drive_levels += drives[k] > 0;
    EXPECT_GE(turn_levels, 4) << name_of(policy);
    EXPECT_GE(drive_levels, 4) << name_of(policy);
  }
}

TEST(PpoLearner, StepDoesNotAllocateUpdatesIncluded) {
  for (learn::PpoPolicy policy : kPolicies) {
    for (bool mobile : {false, true}) {
      Learner l = paper_ppo(policy, 1, "prediction-error", 32, mobile);
      drive(l, 60);  // past an update
      const core::Image a = square_at(4), b = square_at(20);
      StepInfo info;
      const long before = testing_support::allocations();
      int updates = 0;
      for (int k = 0; k < 100; ++k) {
        if (k % 50 == 0) begin_leg_learner(l);
        learner_step(l, Percept(k % 3 ? a : b, 0.25), info);
        updates += info.has_update;
        info = StepInfo{};
      }
      EXPECT_EQ(testing_support::allocations(), before) << name_of(policy) << (mobile ? " mobile" : "");
      EXPECT_GE(updates, 3);
    }
  }
}

// network.bin keeps the mlp beside the SRN (network format 5); a learner given it acts as the saved one.
TEST(PpoLearner, TheNetworkFileKeepsTheMlpPolicy) {
  Learner a = paper_ppo(learn::PpoPolicy::kMlp, 6, "prediction-error", 32);
  drive(a, 120);
  LearnerController saved(std::move(a));
  const std::string bytes = learn::encode_network(*saved.network(), saved.own_tensors());
  learn::Srn loaded;
  std::string error;
  ASSERT_TRUE(learn::decode_network(bytes, loaded, error)) << error;
  EXPECT_EQ(loaded.extra.size(), 12u);
  LearnerController b(paper_ppo(learn::PpoPolicy::kMlp, 99, "prediction-error", 32));
  ASSERT_EQ(b.adopt_network(loaded), "");
  EXPECT_EQ(ppo_memory(b.learner())->actor.w.w1, ppo_memory(saved.learner())->actor.w.w1);
  EXPECT_EQ(ppo_memory(b.learner())->critic.w.b3, ppo_memory(saved.learner())->critic.w.b3);
  // A policy of another size is refused by name; an srn policy refuses an mlp's file.
  Learner wide = paper_ppo(learn::PpoPolicy::kMlp, 1, "prediction-error", 32);
  LearningParams p = ppo_params(learn::PpoPolicy::kMlp, 32);
  p.ppo.hidden = 16;
  LearnerController small(make_learner(p, learn::SrnParams{}, learn::CrbpParams{}, learn::SignalParams{}, 1));
  EXPECT_NE(small.adopt_network(loaded).find("ppo.hidden"), std::string::npos);
  LearnerController srn(paper_ppo(learn::PpoPolicy::kSrn, 1));
  EXPECT_NE(srn.adopt_network(loaded), "");
  // Without the mlp (a crbp network) only the SRN is taken.
  learn::Srn plain;
  ASSERT_TRUE(learn::decode_network(learn::encode_network(*saved.network()), plain, error)) << error;
  EXPECT_TRUE(plain.extra.empty());
  EXPECT_EQ(b.adopt_network(plain), "");
}

TEST(PpoLearner, OtherNetworksKeepTheirFileFormat) {
  Learner l = paper_ppo(learn::PpoPolicy::kSrn, 1);
  const std::string bytes = learn::encode_network(l.net);
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + 8, sizeof version);
  EXPECT_EQ(version, learn::kNetworkFormatVersion);  // a value unit, no banks, no extra tensors: version 3
}
