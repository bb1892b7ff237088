// The paper's per-trial measures (experiment/measures.hpp) on hand-made steps.

#include "autotelic/experiment/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "autotelic/experiment/step.hpp"

using namespace autotelic::experiment;

namespace {

constexpr double kTol = 1e-12;
constexpr double kHalfFov = std::numbers::pi / 3;  // 60 degrees

}  // namespace

TEST(TrialMeasures, ScoreAveragesOnlyTheStepsInView) {
  TrialMeasures m(kHalfFov);
  m.add_view(0.0, true);                // dead centre: 1
  m.add_view(kHalfFov / 2, true);       // half way to the edge: 0.5
  m.add_view(std::numbers::pi, false);  // behind: not in the score
  TrialRecord r;
  m.finish(r);
  EXPECT_NEAR(r.score, 0.75, kTol);
  EXPECT_NEAR(r.visible, 2.0 / 3.0, kTol);
  EXPECT_NEAR(r.bearing_score, (1.0 + (1.0 - 1.0 / 6.0) + 0.0) / 3.0, kTol);
}

TEST(TrialMeasures, NeverInViewScoresZero) {
  TrialMeasures m(kHalfFov);
  for (int k = 0; k < 5; ++k) m.add_view(2.0, false);
  TrialRecord r;
  m.finish(r);
  EXPECT_EQ(r.score, 0.0);
  EXPECT_EQ(r.visible, 0.0);
}

TEST(TrialMeasures, BearingsPastTheEdgeOfViewScoreZeroNotBelow) {
  TrialMeasures m(kHalfFov);
  m.add_view(1.5 * kHalfFov, true);  // in view by its edge, its centre outside the lens
  TrialRecord r;
  m.finish(r);
  EXPECT_EQ(r.score, 0.0);
}

TEST(TrialMeasures, RewardMixTauAndTssAreMeansOverTheirSteps) {
  TrialMeasures m(kHalfFov);
  m.add_feedback(1, 0.0);
  m.add_feedback(-1, 100.0);
  m.add_feedback(-1, 50.0);
  m.add_feedback(0, 50.0);
  m.add_tss(2.0);
  m.add_tss(4.0);
  TrialRecord r;
  m.finish(r);
  EXPECT_EQ(r.reward_pos, 1);
  EXPECT_EQ(r.reward_neg, 2);
  EXPECT_EQ(r.reward_zero, 1);
  EXPECT_NEAR(r.tau_mean, 50.0, kTol);
  EXPECT_NEAR(r.tss, 3.0, kTol);
}

TEST(TrialMeasures, TssIsEmptyWithoutPredictions) {
  TrialMeasures m(kHalfFov);
  m.add_view(0.0, true);
  TrialRecord r;
  m.finish(r);
  EXPECT_TRUE(std::isnan(r.tss));  // trials.csv leaves the field empty
}

TEST(TrialMeasures, ATrialEndFillsTheRowAndStartsAfresh) {
  TrialMeasures m(kHalfFov);
  m.add_view(0.0, true);
  TrialRecord row;
  row.trial = 4;
  row.steps = 1;
  const RunState run = start_run(Config{});
  m.on_trial_end(run, row);
  EXPECT_EQ(row.trial, 4);
  EXPECT_NEAR(row.score, 1.0, kTol);
  EXPECT_EQ(m.steps(), 0);
}

namespace {

// A step view of a world whose frame says which bodies are in view and at what bearing (degrees).
struct HandMade {
  autotelic::sim::World world;
  autotelic::agent::StepInfo info;
  StepView view;
  explicit HandMade(int bodies) {
    world.state.bodies.resize(bodies);
    view.world = &world;
    view.info = &info;
  }
  const StepView& at(std::initializer_list<std::pair<bool, double>> bodies) {
    int b = 0;
    for (auto [in_view, deg] : bodies) {
      world.frame.in_view[b] = in_view;
      world.frame.bearing_rad[b] = deg * std::numbers::pi / 180.0;
      ++b;
    }
    return view;
  }
};

}  // namespace

TEST(BodyAttention, GoesToTheInViewBodyNearestTheCentreWithinThirtyDegrees) {
  const RunState run = start_run(Config{});
  BodyAttention a;
  HandMade h(3);
  a.on_step(run, h.at({{true, 10.0}, {true, -5.0}, {false, 1.0}}));   // body 1: nearest in view
  a.on_step(run, h.at({{true, 40.0}, {true, -35.0}, {false, 0.0}}));  // nobody within 30 degrees
  a.on_step(run, h.at({{false, 0.0}, {false, 2.0}, {false, 3.0}}));   // none in view: no attention
  a.on_step(run, h.at({{true, -12.0}, {false, 0.0}, {true, 20.0}}));  // body 0
  TrialRecord row;
  a.on_trial_end(run, row);
  ASSERT_EQ(row.bodies, 3);
  EXPECT_DOUBLE_EQ(row.body[0].attention, 0.25);
  EXPECT_DOUBLE_EQ(row.body[1].attention, 0.25);
  EXPECT_DOUBLE_EQ(row.body[2].attention, 0.0);
  EXPECT_DOUBLE_EQ(row.body[0].in_view, 0.75);
  EXPECT_DOUBLE_EQ(row.body[2].in_view, 0.25);
  // centred: |bearing| < 15 degrees, in view or not (a body behind a nearer one is still centred)
  EXPECT_DOUBLE_EQ(row.body[0].centred, 0.75);  // 10, 0 and -12 degrees
  EXPECT_DOUBLE_EQ(row.body[1].centred, 0.75);  // -5, 2 and 0
  EXPECT_DOUBLE_EQ(row.body[2].centred, 0.75);  // 1, 0 and 3
  double shares = 0.0;
  for (int b = 0; b < 3; ++b) shares += row.body[b].attention;
  EXPECT_LE(shares, 1.0);
}

TEST(BodyAttention, ABodyAwayForTheTrialCountsNowhere) {
  const RunState run = start_run(Config{});
  BodyAttention a;
  HandMade h(2);
  h.world.state.bodies[1].present = false;
  a.on_step(run, h.at({{true, 20.0}, {true, 0.0}}));
  TrialRecord row;
  a.on_trial_end(run, row);
  EXPECT_DOUBLE_EQ(row.body[0].attention, 1.0);  // the absent one, dead ahead, takes none
  EXPECT_DOUBLE_EQ(row.body[1].in_view, 0.0);
  EXPECT_DOUBLE_EQ(row.body[1].centred, 0.0);
}

TEST(TrialMeasures, InterestIsAveragedOverTheStepsWithAPrediction) {
  HandMade h(1);
  TrialMeasures m(kHalfFov);
  const RunState run = start_run(Config{});
  h.info.has_feedback = true;
  h.info.has_prediction = false;  // a leg's first step: no prediction, and no interest counted
  h.info.interest = 100.0;
  m.on_step(run, h.at({{true, 0.0}}));
  h.info.has_prediction = true;
  for (const double interest : {1.0, 2.0, 6.0}) {
    h.info.interest = interest;
    m.on_step(run, h.at({{true, 0.0}}));
  }
  TrialRecord r;
  m.finish(r);
  EXPECT_NEAR(r.interest_mean, 3.0, kTol);
}

TEST(TrialMeasures, InterestIsZeroWithoutPredictionsAndStartsAfreshEachTrial) {
  TrialMeasures m(kHalfFov);
  m.add_view(0.0, true);
  TrialRecord r;
  m.finish(r);
  EXPECT_EQ(r.interest_mean, 0.0);
  m.add_tss(1.0, 8.0);
  TrialRecord row;
  row.trial = 1;
  row.steps = 1;
  m.on_trial_end(start_run(Config{}), row);
  EXPECT_NEAR(row.interest_mean, 8.0, kTol);
  m.add_tss(1.0, 2.0);
  m.finish(r);
  EXPECT_NEAR(r.interest_mean, 2.0, kTol);
}

TEST(TrialMeasures, PpoMeansAreOverTheUpdatesThatEndedEachCountedOnce) {
  HandMade h(1);
  TrialMeasures m(kHalfFov, 0, true);
  const RunState run = start_run(Config{});
  h.info.has_value = true;
  const double values[] = {1.0, 2.0, 3.0, 6.0};
  for (std::size_t i = 0; i < 4; ++i) {
    h.info.value = values[i];
    h.info.has_update = i == 1 || i == 3;  // two updates end, each at one step
    h.info.approx_kl = i == 1 ? 0.01 : 0.03;
    h.info.clip_fraction = i == 1 ? 0.1 : 0.3;
    h.info.entropy = i == 1 ? 5.0 : 4.0;
    m.on_step(run, h.at({{true, 0.0}}));
  }
  TrialRecord r;
  m.finish(r);
  EXPECT_TRUE(r.has_ppo);
  EXPECT_NEAR(r.ppo_value_mean, 3.0, kTol);
  EXPECT_NEAR(r.ppo_approx_kl, 0.02, kTol);
  EXPECT_NEAR(r.ppo_clip_fraction, 0.2, kTol);
  EXPECT_NEAR(r.ppo_entropy, 4.5, kTol);
}

TEST(TrialMeasures, PpoStatisticsAreEmptyInATrialWithoutAnUpdate) {
  HandMade h(1);
  TrialMeasures m(kHalfFov, 0, true);
  const RunState run = start_run(Config{});
  h.info.has_value = true;
  h.info.value = 2.0;
  h.info.has_update = true;
  h.info.approx_kl = 0.5;
  m.on_step(run, h.at({{true, 0.0}}));
  TrialRecord first;
  first.trial = 1;
  first.steps = 1;
  m.on_trial_end(run, first);
  EXPECT_NEAR(first.ppo_approx_kl, 0.5, kTol);
  h.info.has_update = false;  // the next trial's step: no update ends
  m.on_step(run, h.at({{true, 0.0}}));
  TrialRecord second;
  m.finish(second);
  EXPECT_TRUE(second.has_ppo);  // the trial of a PPO run still, its value set
  EXPECT_NEAR(second.ppo_value_mean, 2.0, kTol);
  EXPECT_TRUE(std::isnan(second.ppo_approx_kl));
  EXPECT_TRUE(std::isnan(second.ppo_clip_fraction));
  EXPECT_TRUE(std::isnan(second.ppo_entropy));
}

TEST(TrialMeasures, ARunWithoutPpoColumnsHasNoPpoMeasures) {
  TrialMeasures m(kHalfFov);
  m.add_view(0.0, true);
  m.add_update(0.1, 0.2, 0.3);
  TrialRecord r;
  m.finish(r);
  EXPECT_FALSE(r.has_ppo);
  EXPECT_FALSE(has_ppo_measures(Config{}));  // crbp's entry has no ppo_columns
}
