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
  m.add_view(0.0, true);              // dead centre: 1
  m.add_view(kHalfFov / 2, true);     // half way to the edge: 0.5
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
