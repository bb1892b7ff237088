// mix (learn/signals/mix.hpp): parts weighed into one signal. CRBP's r is the sign of the weighted r and
// tau the largest; the actor-critic's reward the weighted sum of what it would take from each part alone.
// On hand-made inputs, against the parts stepped alone on random ones, and through the open step.

#include "autotelic/learn/signals/mix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "autotelic/agent/learner.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/step.hpp"
#include "signal_test_support.hpp"

using namespace autotelic;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

SignalParams mix_of(std::map<std::string, double> parts) {
  SignalParams p = params_at_0_3();
  p.mix.parts = std::move(parts);
  return p;
}

// S_t, P_(t-1) and S_(t-1) as a run could give them, with a leg body's score and a well-being.
struct RandomInputs {
  core::Rng rng{7};
  std::vector<float> s = std::vector<float>(kWidth * kHeight), p = s, s_prev = s;
  SignalInput next() {
    s_prev = s;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i] = rng.uniform() < 0.2 ? static_cast<float>(rng.uniform()) : 0.0f;
      p[i] = static_cast<float>(rng.uniform(-0.1, 0.6));
    }
    SignalInput in{s, p, s_prev, static_cast<int>(rng.uniform() * 9), rng.uniform()};
    in.wellbeing = rng.uniform(-1.0, 1.0);
    return in;
  }
};

SignalInput with(double score, double wellbeing, const std::vector<float>& s = kNothing) {
  SignalInput in{s, kNothing, kNothing, 4, score};
  in.wellbeing = wellbeing;
  return in;
}

}  // namespace

TEST(Mix, OfOneSignalWithWeightOneIsThatSignal) {
  for (const char* name : {"error-centroid", "prediction-error", "progress-centroid"}) {
    const SignalParams p = mix_of({{name, 1.0}});
    const auto mix = make_signal("mix", p), alone = make_signal(name, p);
    std::vector<float> map_mix(kWidth * kHeight), map_alone(kWidth * kHeight);
    RandomInputs inputs;
    int differing = 0;
    for (int t = 0; t < 300; ++t) {
      if (t % 60 == 0) {
        mix->reset();
        alone->reset();
      }
      const SignalInput in = inputs.next();
      const Feedback a = mix->step(in, map_mix), b = alone->step(in, map_alone);
      differing += a.r != b.r || a.tau != b.tau || a.interest != b.interest ||
                   a.centroid.present != b.centroid.present || a.centroid.col != b.centroid.col ||
                   a.centroid.row != b.centroid.row || map_mix != map_alone || a.parts != 1 ||
                   a.part_interest[0] != b.interest;
    }
    EXPECT_EQ(differing, 0) << name;
    EXPECT_EQ(mix->map_info().kind, alone->map_info().kind) << name;
  }
}

TEST(Mix, RIsTheSignOfTheWeightedSumOfThePartsR) {
  // drives (level) and external-score: each first sets its baseline (0.5), then W rises (drives r = +1)
  // while the score falls (external-score r = -1). The weights decide.
  const auto r_with = [](double w_drives, double w_score) {
    SignalParams p = mix_of({{"drives", w_drives}, {"external-score", w_score}});
    p.drives.reward = DrivesReward::kLevel;
    const auto mix = make_signal("mix", p);
    std::vector<float> map(kWidth * kHeight);
    EXPECT_EQ(mix->step(with(0.5, 0.5), map).r, 0);
    return mix->step(with(0.1, 0.9), map).r;
  };
  EXPECT_EQ(r_with(2.0, 1.0), 1);
  EXPECT_EQ(r_with(0.5, 1.0), -1);
  EXPECT_EQ(r_with(1.0, 1.0), 0);  // +1 - 1: no learning
  EXPECT_EQ(r_with(0.0, 1.0), -1);
}

TEST(Mix, TauIsTheLargestOfThePartsTau) {
  SignalParams p = mix_of({{"error-centroid", 1.0}, {"external-score", 1.0}});
  p.comparison.tau_rule = TauRule::kConstant;  // external-score's tau: 30 always
  p.comparison.tau = 30.0;
  const auto mix = make_signal("mix", p);
  std::vector<float> map(kWidth * kHeight);
  EXPECT_EQ(mix->step(with(0.5, 0.0), map).tau, 100.0);                // no centroid: error-centroid's 100
  EXPECT_EQ(mix->step(with(0.5, 0.0, square(20, 4)), map).tau, 30.0);  // a centroid appeared: its 0
}

TEST(Mix, InterestIsTheWeightedSumAndEachPartsIsKeptInNameOrder) {
  SignalParams p = mix_of({{"external-score", 0.5}, {"drives", 2.0}, {"error-centroid", 0.25}});
  p.drives.reward = DrivesReward::kLevel;
  const auto mix = make_signal("mix", p);
  std::vector<float> map(kWidth * kHeight);
  const Feedback fb = mix->step(with(0.75, -0.5, square(10, 2)), map);
  ASSERT_EQ(fb.parts, 3);
  EXPECT_EQ(fb.part_interest[0], -0.5);  // drives
  EXPECT_EQ(fb.part_interest[1], 4.0);   // error-centroid: four cells above the threshold
  EXPECT_EQ(fb.part_interest[2], 0.75);  // external-score
  EXPECT_EQ(fb.interest, 2.0 * -0.5 + 0.25 * 4.0 + 0.5 * 0.75);
}

TEST(Mix, ActorCriticRewardIsTheWeightedSumOfEachPartsOwnReward) {
  // Against the parts alone: a map part's r, a scalar part's interest over its own running spread.
  const SignalParams p =
      mix_of({{"error-centroid", 0.5}, {"external-score", 1.5}, {"prediction-error", 2.0}});
  const auto mix = make_signal("mix", p), centroid = make_signal("error-centroid", p),
             score = make_signal("external-score", p), novelty = make_signal("prediction-error", p);
  RewardScale score_scale, novelty_scale;
  const double rate = p.mix.reward_rate;
  std::vector<float> map(kWidth * kHeight), scratch(kWidth * kHeight);
  RandomInputs inputs;
  int differing = 0, rewarded = 0;
  for (int t = 0; t < 300; ++t) {
    const SignalInput in = inputs.next();
    const Feedback fb = mix->step(in, map);
    const double r_centroid = centroid->step(in, scratch).r;
    const double r_score = scaled_reward(score_scale, rate, score->step(in, scratch).interest);
    const double r_novelty = scaled_reward(novelty_scale, rate, novelty->step(in, scratch).interest);
    const double expected = 0.5 * r_centroid + 1.5 * r_score + 2.0 * r_novelty;  // in part order
    differing += fb.reward != expected;
    rewarded += fb.reward != 0.0;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(rewarded, 250);  // the comparison says something
}

TEST(Mix, ActorCriticRewardWithoutNormalisationTakesTheInterests) {
  SignalParams p = mix_of({{"drives", 2.0}, {"external-score", 0.5}});
  p.drives.reward = DrivesReward::kLevel;
  p.mix.reward_norm = RewardNorm::kNone;
  const auto mix = make_signal("mix", p);
  std::vector<float> map(kWidth * kHeight);
  EXPECT_EQ(mix->step(with(0.8, 0.25), map).reward, 2.0 * 0.25 + 0.5 * 0.8);
}

TEST(Mix, NormalisesEachScalarPartByItsOwnSpread) {
  // Two parts, one interest 100 times the other's: normalised, each gives the same reward.
  SignalParams p = mix_of({{"drives", 1.0}});
  p.drives.reward = DrivesReward::kLevel;
  const auto small = make_signal("mix", p);
  p.mix.parts = {{"external-score", 1.0}};
  const auto large = make_signal("mix", p);
  std::vector<float> map(kWidth * kHeight);
  core::Rng rng(3);
  for (int t = 0; t < 100; ++t) {
    const double x = rng.uniform();
    const double a = small->step(with(0.0, 0.01 * x), map).reward;
    const double b = large->step(with(x, 0.0), map).reward;
    EXPECT_NEAR(a, b, 1e-9 * (1.0 + std::abs(b))) << t;
  }
}

TEST(Mix, MapIsTheFirstMapRoutePartsOrElseTheErrorMap) {
  SignalParams p = mix_of({{"external-score", 1.0}, {"visual-centroid", 1.0}});
  const auto mix = make_signal("mix", p);
  EXPECT_EQ(mix->map_info().kind, MapKind::kImage);  // visual-centroid's
  std::vector<float> s = square(5, 5), p_prev = grid({{5, 5}}, 0.5f), map(kWidth * kHeight);
  const Feedback fb = mix->step({s, p_prev, kNothing, 4}, map);
  EXPECT_FLOAT_EQ(map[5 * kWidth + 5], 1.0f);  // S_t itself, not E_t's 0.5
  EXPECT_TRUE(fb.centroid.present);
  p.mix.parts = {{"external-score", 1.0}, {"prediction-error", 1.0}};
  const auto scalar = make_signal("mix", p);
  EXPECT_EQ(scalar->map_info().kind, MapKind::kError);
  EXPECT_EQ(scalar->map_info().threshold, static_cast<float>(p.centroid.error_threshold));
  const Feedback fs = scalar->step({s, p_prev, kNothing, 4}, map);
  EXPECT_FLOAT_EQ(map[5 * kWidth + 5], 0.5f);  // E_t = S_t - P_(t-1)
  EXPECT_FALSE(fs.centroid.present);
}

TEST(Mix, ResetResetsEveryPart) {
  const SignalParams p = mix_of({{"drives", 1.0}, {"error-centroid", 1.0}});
  const auto mix = make_signal("mix", p);
  std::vector<float> map(kWidth * kHeight);
  mix->step(with(0.0, 0.2, square(10, 2)), map);
  mix->reset();
  const Feedback fb = mix->step(with(0.0, 0.9, square(30, 2)), map);
  EXPECT_EQ(fb.part_interest[0], 0.0);  // drives: no W_(t-1) after a reset
  EXPECT_EQ(fb.r, 0);                   // error-centroid: no previous centroid (and drives holds)
}

TEST(Mix, StateSurvivesSaveAndRestoreWithEveryPartsSpread) {
  const SignalParams p = mix_of({{"drives", 1.0}, {"error-centroid", 0.5}, {"prediction-error", 1.0}});
  const auto a = make_signal("mix", p), b = make_signal("mix", p);
  std::vector<float> map_a(kWidth * kHeight), map_b(kWidth * kHeight);
  RandomInputs inputs;
  for (int t = 0; t < 150; ++t) a->step(inputs.next(), map_a);
  core::ByteWriter out;
  a->save(out);
  core::ByteReader in(out.bytes());
  ASSERT_EQ(b->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  int differing = 0;
  for (int t = 0; t < 100; ++t) {
    const SignalInput in_t = inputs.next();
    const Feedback fa = a->step(in_t, map_a), fb = b->step(in_t, map_b);
    differing += fa.r != fb.r || fa.tau != fb.tau || fa.reward != fb.reward || fa.interest != fb.interest ||
                 map_a != map_b;
  }
  EXPECT_EQ(differing, 0);
}

TEST(Mix, StateOfAnotherMixIsRefused) {
  const auto two = make_signal("mix", mix_of({{"drives", 1.0}, {"prediction-error", 1.0}}));
  const auto one = make_signal("mix", mix_of({{"drives", 1.0}}));
  core::ByteWriter out;
  two->save(out);
  core::ByteReader in(out.bytes());
  EXPECT_NE(one->restore(in), "");
}

TEST(Mix, UnknownPartsItselfOrTooManyPartsMakeNoSignal) {
  EXPECT_EQ(make_signal("mix", mix_of({{"drives", 1.0}, {"novelty", 1.0}})), nullptr);
  EXPECT_EQ(make_signal("mix", mix_of({{"mix", 1.0}})), nullptr);
  std::map<std::string, double> every;
  for (const SignalEntry& e : signal_registry()) {
    if (e.name != "mix") every[std::string(e.name)] = 1.0;
  }
  ASSERT_GT(every.size(), static_cast<std::size_t>(kMaxMixParts));
  EXPECT_EQ(make_signal("mix", mix_of(every)), nullptr);
  while (every.size() > static_cast<std::size_t>(kMaxMixParts)) every.erase(every.begin());
  const auto full = make_signal("mix", mix_of(every));
  ASSERT_NE(full, nullptr);
  std::vector<float> map(kWidth * kHeight);
  EXPECT_EQ(full->step(RandomInputs{}.next(), map).parts, kMaxMixParts);
}

TEST(Mix, IsOnTheMixedRoute) {
  EXPECT_EQ(make_signal("mix", mix_of({{"drives", 1.0}}))->route(), Route::kMixed);
}

// Through the learner: StepInfo carries the parts' interests; the actor-critic takes the mix's reward.
TEST(MixLearner, StepInfoCarriesThePartsInterests) {
  agent::LearningParams learning;
  learning.signal = "mix";
  SrnParams net;
  SignalParams p = mix_of({{"drives", 1.0}, {"external-score", 1.0}});
  p.drives.reward = DrivesReward::kLevel;
  agent::Learner l = agent::make_learner(learning, net, CrbpParams{}, p, 1);
  core::Image image(kWidth, kHeight);
  const std::vector<float> s(kWidth * kHeight, 0.0f);
  agent::StepInfo first, second;
  agent::learner_step(l, agent::Percept(image, s, 0.25, 0.5), first);  // a leg's first step only acts
  EXPECT_EQ(first.parts, 0);
  agent::learner_step(l, agent::Percept(image, s, 0.25, -0.5), second);
  ASSERT_EQ(second.parts, 2);
  EXPECT_EQ(second.part_interest[0], -0.5);  // drives, the Percept's well-being
  EXPECT_EQ(second.part_interest[1], 0.25);  // external-score
  EXPECT_EQ(second.interest, -0.25);
}

namespace {

experiment::Config paper_with(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"run.trials=3"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const experiment::ConfigResult r =
      experiment::load_config(std::string(AUTOTELIC_CONFIGS) + "/paper-internal.toml", all);
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.config;
}

// The trials' every measure, bit for bit.
int differing_trials(const std::vector<experiment::TrialRecord>& a,
                     const std::vector<experiment::TrialRecord>& b) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const experiment::TrialRecord &x = a[k], &y = b[k];
    n += x.steps != y.steps || x.score != y.score || x.bearing_score != y.bearing_score ||
         x.visible != y.visible || x.tss != y.tss || x.reward_pos != y.reward_pos ||
         x.reward_neg != y.reward_neg || x.reward_zero != y.reward_zero || x.tau_mean != y.tau_mean ||
         x.interest_mean != y.interest_mean || x.value_mean != y.value_mean ||
         x.td_error_mean != y.td_error_mean;
  }
  return n;
}

std::vector<experiment::TrialRecord> trials_of(const experiment::Config& c) {
  experiment::RunState s = experiment::start_run(c);
  experiment::run_to_end(s);
  return s.trials;
}

}  // namespace

TEST(MixRun, AMixOfErrorCentroidAloneRunsThePapersTrialsUnderCrbp) {
  const auto plain = trials_of(paper_with({}));
  const auto mixed = trials_of(paper_with({"learning.signal=mix", "signal.mix.error-centroid=1"}));
  EXPECT_EQ(differing_trials(plain, mixed), 0);
  // Weighed by 0.5, the sign and so every step is the same; only the interest is halved.
  const auto halved = trials_of(paper_with({"learning.signal=mix", "signal.mix.error-centroid=0.5"}));
  ASSERT_EQ(halved.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_GT(plain[k].interest_mean, 0.0) << k;
    EXPECT_EQ(halved[k].interest_mean, 0.5 * plain[k].interest_mean) << k;
    EXPECT_EQ(halved[k].reward_pos, plain[k].reward_pos) << k;
    EXPECT_EQ(halved[k].tss, plain[k].tss) << k;
  }
}

TEST(MixRun, AMixOfOneScalarSignalAloneRunsItsTrialsUnderTheActorCritic) {
  const std::vector<std::string> ac = {"learning.learner=actor-critic"};
  auto with_ac = [&](std::vector<std::string> more) {
    more.insert(more.begin(), ac.begin(), ac.end());
    return trials_of(paper_with(more));
  };
  const auto plain = with_ac({"learning.signal=external-score"});
  const auto mixed = with_ac({"learning.signal=mix", "signal.mix.external-score=1"});
  EXPECT_EQ(differing_trials(plain, mixed), 0);
  const auto doubled = with_ac({"learning.signal=mix", "signal.mix.external-score=2"});
  EXPECT_GT(differing_trials(plain, doubled), 0);  // a larger reward: other updates
  const auto centroid = with_ac({"learning.signal=error-centroid"});
  const auto mixed_centroid = with_ac({"learning.signal=mix", "signal.mix.error-centroid=1"});
  EXPECT_EQ(differing_trials(centroid, mixed_centroid), 0);
}
