// The environment for an outside agent (experiment/env.hpp): one trial per episode, the observation is what
// the action led to, a reward of weighted parts, and a curiosity module that outlives the episodes
// unless a seeded reset restarts it.

#include "autotelic/experiment/env.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/agent/external.hpp"
#include "autotelic/learn/signals/prediction_error.hpp"
#include "scenes.hpp"

using namespace autotelic;

namespace {

constexpr double kTol = 1e-12;

// A fixed sequence of motor levels, the same for every env of a test.
int level_at(int k) { return (k * 7 + k / 13) % 9; }

}  // namespace

TEST(CheckReward, RefusesAnUnknownNameAndNamesTheChoices) {
  const std::string e = experiment::check_reward(std::vector<experiment::RewardTerm>{{"curiosity", 1.0}});
  EXPECT_NE(e.find("reward: unknown \"curiosity\""), std::string::npos) << e;
  EXPECT_NE(e.find("prediction-error"), std::string::npos) << e;
}

TEST(CheckReward, RefusesANonFiniteWeightAndNoParts) {
  EXPECT_NE(experiment::check_reward(std::vector<experiment::RewardTerm>{{"score", 1.0 / 0.0}}), "");
  EXPECT_NE(experiment::check_reward(std::vector<experiment::RewardTerm>{}), "");
  EXPECT_EQ(experiment::check_reward(std::vector<experiment::RewardTerm>{{"score", 1.0}, {"rnd", -0.5}}), "");
}

TEST(Env, AnEpisodeIsOneTrialEndingTruncated) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"score", 1.0}});
  experiment::reset_env(env, 3);
  int steps = 0;
  experiment::EnvStep s;
  do {
    s = experiment::step_env(env, level_at(steps));
    ++steps;
  } while (!s.truncated);
  ASSERT_EQ(env.run->trials.size(), 1u);
  EXPECT_EQ(env.run->trials[0].steps, steps);
}

// The env's steps see what a plain run with the same actions sees: observe_ahead's frame is step 1's.
TEST(Env, StepsAsAPlainRunOfTheSameActions) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"score", 1.0}});
  experiment::reset_env(env, 5);
  experiment::Config plain_config = scenes::paper_internal();
  plain_config.run.seed = 5;
  experiment::RunState plain = experiment::start_run(plain_config);
  auto owned = std::make_unique<agent::ActionController>();
  agent::ActionController* action = owned.get();
  plain.controller = std::move(owned);
  for (int k = 0; !env.run->trials.size(); ++k) {
    experiment::step_env(env, level_at(k));
    action->set_level(level_at(k));
    experiment::step(plain);
  }
  ASSERT_EQ(plain.trials.size(), 1u);
  const experiment::TrialRecord &a = env.run->trials[0], &b = plain.trials[0];
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.bearing_score, b.bearing_score);
  EXPECT_EQ(a.visible, b.visible);
  EXPECT_EQ(env.run->world_rng.state(), plain.world_rng.state());
}

TEST(Env, ScoreRewardIsTheStepScoreOfTheNewFrame) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"score", 2.0}});
  experiment::reset_env(env, 1);
  for (int k = 0; k < 100; ++k) {
    const experiment::EnvStep s = experiment::step_env(env, level_at(k));
    const sim::World& w = env.run->world;
    EXPECT_NEAR(
        s.reward,
        2.0 * experiment::step_score(sim::seen_decoy_bearing_rad(w), sim::decoy_in_view(w), env.half_fov_rad),
        kTol);
  }
}

TEST(Env, SameSeedSameObservationsAndRewards) {
  experiment::Env a =
      experiment::make_env(scenes::paper_internal(), {{"prediction-error", 1.0}, {"score", 1.0}});
  experiment::Env b =
      experiment::make_env(scenes::paper_internal(), {{"prediction-error", 1.0}, {"score", 1.0}});
  experiment::reset_env(a, 9);
  experiment::reset_env(b, 9);
  for (int k = 0; k < 300; ++k) {
    const experiment::EnvStep sa = experiment::step_env(a, level_at(k)),
                              sb = experiment::step_env(b, level_at(k));
    ASSERT_EQ(sa.reward, sb.reward) << "step " << k;
    ASSERT_EQ(a.run->world.frame.image.data, b.run->world.frame.image.data) << "step " << k;
  }
}

TEST(Env, PredictionErrorRewardsTheModulesSquaredError) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"prediction-error", 1.0}});
  experiment::reset_env(env, 2);
  int compared = 0;
  for (int k = 0; k < 200; ++k) {
    const experiment::EnvStep s = experiment::step_env(env, level_at(k));
    if (s.tss == 0.0) continue;  // a leg's first transition compares nothing
    ++compared;
    EXPECT_NEAR(s.reward,
                learn::squared_error(env.run->world.frame.image.view(), env.curiosity->net.prediction), kTol);
  }
  EXPECT_GT(compared, 150);
}

TEST(Env, TheModuleOutlivesAResetAndResetCuriosityMakesItNew) {
  const std::vector<experiment::RewardTerm> terms{{"prediction-error", 1.0}};
  experiment::Env fresh = experiment::make_env(scenes::paper_internal(), terms);
  experiment::Env used = experiment::make_env(scenes::paper_internal(), terms);
  experiment::reset_env(used, 4);
  for (int k = 0; k < 200; ++k) experiment::step_env(used, level_at(k));
  experiment::reset_env(used, 4);
  experiment::reset_env(fresh, 4);
  EXPECT_NE(experiment::step_env(used, 1).reward,
            experiment::step_env(fresh, 1).reward);  // the first compares
  EXPECT_NE(experiment::step_env(used, 1).reward, experiment::step_env(fresh, 1).reward);
  experiment::reset_curiosity(used);
  experiment::reset_env(used, 4);
  experiment::Env again = experiment::make_env(scenes::paper_internal(), terms);
  experiment::reset_env(again, 4);
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(experiment::step_env(used, level_at(k)).reward,
              experiment::step_env(again, level_at(k)).reward);
}

TEST(Env, AStepNeverAllocates) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"score", 1.0}, {"rnd", 1.0}});
  experiment::reset_env(env, 6);
  experiment::step_env(env, 4);
  const long before = testing_support::allocations();
  for (int k = 0; k < 300 && env.run->trials.empty(); ++k) experiment::step_env(env, level_at(k));
  EXPECT_EQ(testing_support::allocations(), before);
}

namespace {

// The paper's world with the camera, the sonar ring and the error sense (docs/how-to/senses.md).
experiment::Config camera_sonar_error() {
  const experiment::ConfigResult r = experiment::config_from_overrides(
      {"senses=[\"camera\", \"sonar\", \"error\"]", "signal.fusion=\"bearing\""});
  EXPECT_TRUE(r.ok());
  return r.config;
}

}  // namespace

TEST(CheckReward, RefusesASignalOfTheCameraImageAloneWithOtherSenses) {
  const std::vector<experiment::RewardTerm> rnd{{"rnd", 1.0}};
  const std::string e = experiment::check_reward(rnd, camera_sonar_error());
  EXPECT_NE(e.find("reward: \"rnd\""), std::string::npos) << e;
  EXPECT_NE(e.find("senses = [\"camera\", \"sonar\", \"error\"]"), std::string::npos) << e;
  EXPECT_EQ(experiment::check_reward(rnd, scenes::paper_internal()), "");
  EXPECT_EQ(experiment::check_reward(std::vector<experiment::RewardTerm>{{"prediction-error", 1.0}},
                                     camera_sonar_error()),
            "");
}

// With several banks the module predicts P (camera and sonar) from all of S, and is rewarded for the
// squared error of S's predicted banks.
TEST(Env, PredictionErrorOverSeveralBanksIsTheErrorOfThePredictedBanks) {
  experiment::Env env = experiment::make_env(camera_sonar_error(), {{"prediction-error", 1.0}});
  experiment::reset_env(env, 2);
  const core::BankLayout& layout = env.run->world.layout;
  ASSERT_EQ(env.curiosity->net.prediction.size(), static_cast<std::size_t>(layout.p_size));
  std::vector<float> target(static_cast<std::size_t>(layout.p_size));
  int compared = 0;
  for (int k = 0; k < 100; ++k) {
    const experiment::EnvStep s = experiment::step_env(env, level_at(k));
    if (s.tss == 0.0) continue;
    ++compared;
    core::gather_predicted(layout, sim::sensed(env.run->world), target);
    EXPECT_NEAR(s.tss, learn::squared_error(target, env.curiosity->net.prediction), kTol);
  }
  EXPECT_GT(compared, 50);
}

// The error sense of S_(t+1) is E_t, the module's comparison of the step before (docs/beyond.md: E_(t-1)).
TEST(Env, TheErrorSenseShowsTheModulesLastError) {
  experiment::Env env = experiment::make_env(camera_sonar_error(), {{"prediction-error", 1.0}});
  experiment::reset_env(env, 3);
  const sim::World& world = env.run->world;
  ASSERT_GE(world.error_bank, 0);
  for (float v : sim::bank_cells(world, world.error_bank)) EXPECT_EQ(v, 0.0f);
  experiment::step_env(env, 4);
  std::vector<float> last = env.curiosity->error;
  for (int k = 0; k < 5; ++k) {
    experiment::step_env(env, level_at(k));
    const std::span<const float> shown = sim::bank_cells(world, world.error_bank);
    ASSERT_EQ(shown.size(), last.size());
    for (std::size_t i = 0; i < last.size(); ++i)
      ASSERT_EQ(shown[i], last[i]) << "step " << k << " cell " << i;
    last = env.curiosity->error;
  }
}

TEST(Env, AStepWithSeveralBanksNeverAllocates) {
  experiment::Env env =
      experiment::make_env(camera_sonar_error(), {{"score", 1.0}, {"prediction-error", 1.0}});
  experiment::reset_env(env, 6);
  experiment::step_env(env, 4);
  const long before = testing_support::allocations();
  for (int k = 0; k < 300 && env.run->trials.empty(); ++k) experiment::step_env(env, level_at(k));
  EXPECT_EQ(testing_support::allocations(), before);
}

namespace {

// A fixed sequence of drive levels, mostly forward (the mobile robot's second motor group).
int drive_at(int k) { return (k * 5 + 3) % 9 < 3 ? 4 : 8 - (k % 3); }

}  // namespace

// docs/how-to/drives.md: drive level 8 goes forward at robot.max_speed_mps along the heading (unless it
// bumps), level 4 stays.
TEST(Env, AMobileRobotDrivesAtItsDriveLevel) {
  const experiment::Config& config = scenes::homeostasis();
  experiment::Env env = experiment::make_env(config, {{"score", 1.0}});
  ASSERT_TRUE(env.mobile);
  experiment::reset_env(env, 4);
  const sim::ArenaState& st = env.run->world.state;
  const core::Vec2 start = st.robot_pos;
  const double heading = st.heading_rad;
  experiment::step_env(env, 4, 8);
  ASSERT_FALSE(st.events.bumped);
  const double step_m = config.world.mobile.max_speed_mps * config.world.dt_s;
  EXPECT_NEAR(st.robot_pos.x - start.x, step_m * std::cos(heading), kTol);
  EXPECT_NEAR(st.robot_pos.y - start.y, step_m * std::sin(heading), kTol);
  EXPECT_NEAR(st.events.moved_m, step_m, kTol);
  const core::Vec2 moved = st.robot_pos;
  experiment::step_env(env, 4, 4);
  EXPECT_EQ(st.robot_pos.x, moved.x);
  EXPECT_EQ(st.robot_pos.y, moved.y);
}

// The drives signal as a reward reads W of the state the action led to: its reward is W's change.
TEST(Env, TheDrivesRewardIsTheChangeOfWellbeing) {
  experiment::Env env = experiment::make_env(scenes::homeostasis(), {{"drives", 1.0}});
  experiment::reset_env(env, 2);
  double w_prev = env.run->world.state.drives.wellbeing;
  int changed = 0;
  for (int k = 0; k < 200; ++k) {
    const experiment::EnvStep s = experiment::step_env(env, level_at(k), drive_at(k));
    const double w = env.run->world.state.drives.wellbeing;
    if (k > 0) {
      EXPECT_NEAR(s.reward, w - w_prev, kTol) << "step " << k;
    }
    changed += s.reward != 0.0;
    w_prev = w;
  }
  EXPECT_GT(changed, 100);
}

TEST(Env, AMobileStepWithAModuleNeverAllocates) {
  experiment::Env env =
      experiment::make_env(scenes::homeostasis(), {{"drives", 1.0}, {"prediction-error", 1.0}});
  experiment::reset_env(env, 6);
  experiment::step_env(env, 4, 8);
  const long before = testing_support::allocations();
  for (int k = 0; k < 300 && env.run->trials.empty(); ++k)
    experiment::step_env(env, level_at(k), drive_at(k));
  EXPECT_EQ(testing_support::allocations(), before);
}

// reward_scale "interest-std" (learn/reward.hpp): each scalar-route signal part's interest over its own
// running spread before it is weighed, as the mix and the actor-critic take it; the score part as it is.
TEST(Env, InterestStdScalesEachSignalPartOverItsOwnSpread) {
  const experiment::Config& config = scenes::paper_internal();
  const std::vector<experiment::RewardTerm> terms{{"score", 1.0}, {"prediction-error", 0.5}};
  experiment::Env raw = experiment::make_env(config, terms);
  experiment::Env scaled = experiment::make_env(config, terms, learn::RewardScaling::kInterestStd);
  experiment::reset_env(raw, 3);
  experiment::reset_env(scaled, 3);
  learn::RewardScale expected;
  int scaled_steps = 0;
  for (int k = 0; k < 200; ++k) {
    const experiment::EnvStep a = experiment::step_env(raw, level_at(k));
    const experiment::EnvStep b = experiment::step_env(scaled, level_at(k));
    ASSERT_EQ(a.interest, b.interest) << "step " << k;  // the same world and module
    if (a.tss == 0.0) {                                 // nothing compared: the score part alone
      ASSERT_EQ(b.reward, a.reward) << "step " << k;
      continue;
    }
    const double interest = raw.curiosity->part_reward[0];
    const double r = learn::scaled_reward(expected, config.learning.ac.reward_rate, interest);
    ASSERT_NEAR(b.reward, a.reward - 0.5 * interest + 0.5 * r, kTol) << "step " << k;
    ASSERT_EQ(scaled.curiosity->part_reward[0], r) << "step " << k;
    scaled_steps += r != 0.0;
  }
  EXPECT_GT(scaled_steps, 150);
}

// reward_scale "return-std": the raw sum over the running spread of its discounted return (ac.gamma), the
// return restarting at each reset and the spread kept.
TEST(Env, ReturnStdScalesTheSumOverTheSpreadOfItsDiscountedReturn) {
  const experiment::Config& config = scenes::paper_internal();
  const std::vector<experiment::RewardTerm> terms{{"score", 1.0}};
  experiment::Env raw = experiment::make_env(config, terms);
  experiment::Env scaled = experiment::make_env(config, terms, learn::RewardScaling::kReturnStd);
  const learn::RewardScaleParams params{.rate = config.learning.ac.reward_rate,
                                        .gamma = config.learning.ac.gamma};
  learn::RewardScale expected;
  double differ = 0;
  for (int episode = 0; episode < 2; ++episode) {
    experiment::reset_env(raw, 5 + episode);
    experiment::reset_env(scaled, 5 + episode);
    learn::begin_episode(expected);
    for (int k = 0; raw.run->trials.empty(); ++k) {
      const experiment::EnvStep a = experiment::step_env(raw, level_at(k));
      const experiment::EnvStep b = experiment::step_env(scaled, level_at(k));
      const double r = learn::scale_reward(learn::RewardScaling::kReturnStd, params, expected, a.reward);
      ASSERT_EQ(b.reward, r) << "episode " << episode << " step " << k;
      differ += std::abs(b.reward - a.reward);
    }
  }
  EXPECT_EQ(scaled.return_scale.count, expected.count);
  EXPECT_GT(differ, 1.0);
}

TEST(Env, AScaledStepNeverAllocates) {
  for (learn::RewardScaling scaling :
       {learn::RewardScaling::kInterestStd, learn::RewardScaling::kReturnStd}) {
    experiment::Env env =
        experiment::make_env(scenes::paper_internal(), {{"score", 1.0}, {"prediction-error", 1.0}}, scaling);
    experiment::reset_env(env, 6);
    experiment::step_env(env, 4);
    const long before = testing_support::allocations();
    for (int k = 0; k < 300 && env.run->trials.empty(); ++k) experiment::step_env(env, level_at(k));
    EXPECT_EQ(testing_support::allocations(), before);
  }
}

// An episode's row is what a run of the world measures, with the module's interest_mean and tss: their means
// over the episode's compared steps (a leg's first transition compares nothing).
TEST(Env, AnEpisodesRowHasTheModulesMeanInterestAndTss) {
  experiment::Env env = experiment::make_env(scenes::paper_internal(), {{"prediction-error", 0.5}});
  experiment::reset_env(env, 4);
  double interest = 0.0, tss = 0.0;
  int compared = 0, k = 0;
  experiment::EnvStep s;
  do {
    s = experiment::step_env(env, level_at(k++));
    if (s.tss == 0.0) continue;
    interest += s.interest;
    tss += s.tss;
    ++compared;
  } while (!s.truncated);
  const experiment::TrialRecord& row = env.run->trials.back();
  EXPECT_GT(compared, k - 3);
  EXPECT_NEAR(row.tss, tss / compared, kTol);
  EXPECT_NEAR(row.interest_mean, interest / compared, kTol);
  EXPECT_NEAR(row.interest_mean, 0.5 * row.tss, kTol);  // prediction-error's interest is its tss, weighed

  experiment::Env plain = experiment::make_env(scenes::paper_internal(), {{"score", 1.0}});
  experiment::reset_env(plain, 4);
  k = 0;
  do s = experiment::step_env(plain, level_at(k++));
  while (!s.truncated);
  EXPECT_TRUE(std::isnan(plain.run->trials.back().tss));  // no module: no tss, as trials.csv's empty field
  EXPECT_EQ(plain.run->trials.back().interest_mean, 0.0);
}

TEST(CheckReward, RefusesTheScoreInAWorldWithoutALegBodyAndNamesTheConfigsSignal) {
  const experiment::Config& config = scenes::homeostasis();  // a mobile robot: no body carries the legs
  for (const char* name : {"score", "external-score"}) {
    const std::string e = experiment::check_reward(std::vector<experiment::RewardTerm>{{name, 1.0}}, config);
    EXPECT_NE(e.find("reward: \"" + std::string(name) + "\" reads the score"), std::string::npos) << e;
    EXPECT_NE(e.find("learning.signal \"drives\""), std::string::npos) << e;
  }
  EXPECT_EQ(experiment::check_reward(std::vector<experiment::RewardTerm>{{"drives", 1.0}}, config), "");
  EXPECT_EQ(
      experiment::check_reward(std::vector<experiment::RewardTerm>{{"score", 1.0}}, scenes::paper_internal()),
      "");
}

namespace {

// One reward of each kind (docs/python.md): the score, a map-route and a scalar-route signal, a dict, the
// drives, and both scalings.
struct RewardCase {
  const char* what;
  const experiment::Config* config;
  std::vector<experiment::RewardTerm> terms;
  learn::RewardScaling scaling = learn::RewardScaling::kNone;
};

std::vector<RewardCase> reward_cases() {
  return {
      {"score", &scenes::paper_internal(), {{"score", 1.0}}},
      {"error-centroid (map route)", &scenes::paper_internal(), {{"error-centroid", 1.0}}},
      {"prediction-error (scalar route)", &scenes::paper_internal(), {{"prediction-error", 1.0}}},
      {"a dict", &scenes::paper_internal(), {{"score", 1.0}, {"rnd", -0.5}, {"visual-centroid", 0.25}}},
      {"drives", &scenes::homeostasis(), {{"drives", 1.0}}},
      {"interest-std",
       &scenes::paper_internal(),
       {{"prediction-error", 1.0}},
       learn::RewardScaling::kInterestStd},
      {"return-std", &scenes::paper_internal(), {{"score", 1.0}}, learn::RewardScaling::kReturnStd},
  };
}

constexpr int kEpisodeSteps = 400;  // more than a trial: the whole episode

// An episode's first `steps` rewards, interests, tss and sums of S_t after a reset of run seed `seed`.
std::vector<double> episode_of(experiment::Env& env, std::uint64_t seed, experiment::ModuleReset module,
                               int steps) {
  experiment::reset_env(env, seed, module);
  std::vector<double> out;
  for (int k = 0; k < steps && env.run->trials.empty(); ++k) {
    const experiment::EnvStep s = experiment::step_env(env, level_at(k), drive_at(k));
    double sum = 0.0;
    for (float x : sim::sensed(env.run->world)) sum += x;
    out.insert(out.end(), {s.reward, s.interest, s.tss, sum});
  }
  return out;
}

}  // namespace

// A seeded reset (ModuleReset::kRestart) begins everything the reward depends on again from the seed, so
// the same seed and actions give the same episode however much the env learnt before.
TEST(Env, ARestartingResetGivesTheSameEpisodeForEveryRewardKind) {
  for (const RewardCase& c : reward_cases()) {
    experiment::Env env = experiment::make_env(*c.config, c.terms, c.scaling);
    const std::vector<double> first = episode_of(env, 7, experiment::ModuleReset::kRestart, kEpisodeSteps);
    episode_of(env, 8, experiment::ModuleReset::kKeep, kEpisodeSteps);  // learns from another episode
    EXPECT_EQ(episode_of(env, 7, experiment::ModuleReset::kRestart, kEpisodeSteps), first) << c.what;
    experiment::Env fresh = experiment::make_env(*c.config, c.terms, c.scaling);
    EXPECT_EQ(episode_of(fresh, 7, experiment::ModuleReset::kKeep, kEpisodeSteps), first) << c.what;
  }
}

// A reset that keeps the module (an unseeded reset, an autoreset) goes on learning: the same seed then gives
// another episode's rewards, for every kind whose reward has a state (the plain score has none).
TEST(Env, AKeepingResetGoesOnLearningForEveryRewardKindWithAState) {
  for (const RewardCase& c : reward_cases()) {
    if (c.terms.size() == 1 && c.terms[0].name == "score" && c.scaling == learn::RewardScaling::kNone)
      continue;
    experiment::Env env = experiment::make_env(*c.config, c.terms, c.scaling);
    const std::vector<double> first = episode_of(env, 7, experiment::ModuleReset::kRestart, kEpisodeSteps);
    EXPECT_NE(episode_of(env, 7, experiment::ModuleReset::kKeep, kEpisodeSteps), first) << c.what;
  }
}

TEST(Env, ARestartingResetMakesTheWeightsOfAFreshEnvOfItsSeed) {
  experiment::Env used = experiment::make_env(scenes::paper_internal(), {{"prediction-error", 1.0}});
  episode_of(used, 3, experiment::ModuleReset::kKeep, 200);
  experiment::reset_env(used, 11, experiment::ModuleReset::kRestart);
  experiment::Env fresh = experiment::make_env(scenes::paper_internal(), {{"prediction-error", 1.0}});
  experiment::reset_env(fresh, 11);
  EXPECT_EQ(used.curiosity->net.w.w_s_h, fresh.curiosity->net.w.w_s_h);
  EXPECT_EQ(used.curiosity->net.w.w_h_p, fresh.curiosity->net.w.w_h_p);
}

TEST(DefaultReward, IsTheScoreWithALegBodyAndTheConfigsSignalWithout) {
  const auto names = [](const std::vector<experiment::RewardTerm>& terms) {
    std::vector<std::pair<std::string, double>> out;
    for (const experiment::RewardTerm& t : terms) out.emplace_back(t.name, t.weight);
    return out;
  };
  using Parts = std::vector<std::pair<std::string, double>>;
  EXPECT_EQ(names(experiment::default_reward(scenes::paper_internal())), (Parts{{"score", 1.0}}));
  EXPECT_EQ(names(experiment::default_reward(scenes::homeostasis())), (Parts{{"drives", 1.0}}));
  experiment::Config mix = scenes::homeostasis();  // its [signal.mix]: drives 1, error-centroid 1
  mix.learning.signal = "mix";
  EXPECT_EQ(names(experiment::default_reward(mix)), (Parts{{"drives", 1.0}, {"error-centroid", 1.0}}));
  EXPECT_EQ(experiment::check_reward(experiment::default_reward(mix), mix), "");
}
