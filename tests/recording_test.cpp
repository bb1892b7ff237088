// The recording in memory (experiment/recording.hpp): what the recorder keeps of each step, and that it
// changes nothing in the run.

#include "autotelic/experiment/recording.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/io/run_folder.hpp"
#include "recorded_runs.hpp"

using namespace autotelic;
using namespace autotelic::experiment;
using autotelic::testing_support::Ran;
using autotelic::testing_support::short_run;

namespace {

constexpr double kU8Step = 1.0 / 255.0;  // one step of an 8-bit image value
constexpr double kI8Step = 1.0 / 127.0;  // one step of an 8-bit error value

}  // namespace

TEST(Recording, BuffersAreSizedForTheLongestTrialWhenTheRunStarts) {
  Config c = short_run("1,3");
  c.world.max_leg_steps = 250;
  const Recording r = make_recording(c);
  ASSERT_EQ(r.trials.size(), 2u);
  EXPECT_EQ(r.trials[1].trial, 3);
  EXPECT_EQ(r.trials[0].capacity, 500);
  EXPECT_EQ(r.trials[0].s.size(), 500u * 400u);
  EXPECT_EQ(r.trials[0].steps, 0);
}

// Without a leg body a trial is run.trial_steps long, whatever max_leg_steps says: a recorded trial keeps
// every one of its steps.
TEST(Recording, WithoutALegBodyTheBuffersHoldTrialStepsAndKeepEveryStep) {
  Config c = short_run("1");
  c.run.trials = 1;
  for (auto& b : c.world.bodies) b.carries_legs = false;
  c.world.max_leg_steps = 50;  // 100 steps would be too few for the trial of 300
  c.world.trial_steps = 300;
  const Recording empty = make_recording(c);
  ASSERT_EQ(empty.trials.size(), 1u);
  EXPECT_EQ(empty.trials[0].capacity, 300);
  const Ran r(c);
  ASSERT_EQ(r.state.trials.size(), 1u);
  EXPECT_EQ(r.state.trials[0].steps, 300);
  EXPECT_EQ(r.recording.trials[0].steps, 300);
}

TEST(Recording, DoesNotChangeTheRun) {
  Ran with(short_run("first,mid,last"));
  Ran without(short_run(""));
  EXPECT_EQ(core::fnv1a64(io::trials_csv(with.state.trials)),
            core::fnv1a64(io::trials_csv(without.state.trials)));
  EXPECT_TRUE(without.recording.trials.empty());
  ASSERT_EQ(with.recording.trials.size(), 3u);
}

TEST(Recording, KeepsEveryStepOfTheNamedTrialsAndOnlyThose) {
  const Ran r(short_run("1,3"));
  ASSERT_EQ(r.recording.trials.size(), 2u);
  EXPECT_EQ(r.recording.trials[0].trial, 1);
  EXPECT_EQ(r.recording.trials[0].steps, r.state.trials[0].steps);
  EXPECT_EQ(r.recording.trials[1].trial, 3);
  EXPECT_EQ(r.recording.trials[1].steps, r.state.trials[2].steps);
}

TEST(Recording, CameraImagesMatchTheFramesOfTheSameSteps) {
  Config c = short_run("1", 1);
  c.run.frames = 800;  // more than one trial's steps: every step of trial 1
  const Ran r(c);
  const TrialRecording& tr = r.recording.trials.at(0);
  ASSERT_GT(tr.steps, 0);
  int in_view = 0;
  for (int k = 0; k < tr.steps; ++k) {
    for (int i = 0; i < 400; ++i) {
      ASSERT_NEAR(tr.s[k * 400 + i] / 255.0, r.frames.frames()[k].data[i], 0.5 * kU8Step + 1e-9)
          << "step " << k;
    }
    in_view += tr.step[k].has(RecordedStep::kDecoyInView);
  }
  EXPECT_GT(in_view, 0);
}

TEST(Recording, ErrorMapIsCameraMinusPredictionAndLegStartsHaveNone) {
  const Ran r(short_run("2"));
  const TrialRecording& tr = r.recording.trials.at(0);
  int with_prediction = 0, legs_started = 0, with_centroid = 0;
  for (int k = 0; k < tr.steps; ++k) {
    const RecordedStep& st = tr.step[k];
    EXPECT_TRUE(st.has(RecordedStep::kHasFeedback));
    EXPECT_LE(st.level, 8);
    if (!st.has(RecordedStep::kHasPrediction)) {
      ++legs_started;
      continue;
    }
    ++with_prediction;
    for (int i = 0; i < 400; ++i) {
      const double e = tr.s[k * 400 + i] / 255.0 - tr.p[k * 400 + i] / 255.0;
      ASSERT_NEAR(tr.e[k * 400 + i] / 127.0, e, kU8Step + kI8Step) << "step " << k << " cell " << i;
    }
    if (st.has(RecordedStep::kHasCentroid)) {
      ++with_centroid;
      EXPECT_GE(st.centroid_col, 0.0f);
      EXPECT_LE(st.centroid_col, 39.0f);
      EXPECT_GE(st.centroid_row, 0.0f);
      EXPECT_LE(st.centroid_row, 9.0f);
    } else {
      // No error centroid is punished (the paper), but for a leg's second step, which has nothing to compare
      // with.
      const bool second_of_leg = !tr.step[k - 1].has(RecordedStep::kHasPrediction);
      EXPECT_EQ(st.r, second_of_leg ? 0 : -1) << "step " << k;
      EXPECT_EQ(st.tau, 100.0f);
    }
  }
  EXPECT_EQ(legs_started, 2);  // the first step of each leg has no P_(t-1)
  EXPECT_GT(with_prediction, 100);
  EXPECT_GT(with_centroid, 0);
}

TEST(Recording, DecoyPositionsStayOnItsPathAndStartDueNorth) {
  Config c = short_run("1", 1);
  const Ran r(c);
  const TrialRecording& tr = r.recording.trials.at(0);
  constexpr double kPathSlackM = 0.3;
  const double path_radius_m = c.world.bodies[0].wall_follow.path_radius_m;
  ASSERT_EQ(tr.leg_body, 0);
  EXPECT_NEAR(tr.at(0, 0).x_m, 0.0, 0.05);
  EXPECT_NEAR(tr.at(0, 0).y_m, path_radius_m, 0.05);
  for (int k = 0; k < tr.steps; ++k) {
    const double radius = std::hypot(tr.at(k, 0).x_m, tr.at(k, 0).y_m);
    EXPECT_NEAR(radius, path_radius_m, kPathSlackM) << "step " << k;
  }
  EXPECT_EQ(tr.step[tr.steps - 1].leg, 1);
}

TEST(Recording, HandcodedRunsKeepImagesWithoutPredictionOrFeedback) {
  Config c = short_run("1", 1);
  c.run.controller = "handcoded";
  const Ran r(c);
  const TrialRecording& tr = r.recording.trials.at(0);
  ASSERT_GT(tr.steps, 0);
  for (int k = 0; k < tr.steps; ++k) {
    EXPECT_FALSE(tr.step[k].has(RecordedStep::kHasPrediction));
    EXPECT_FALSE(tr.step[k].has(RecordedStep::kHasFeedback));
  }
}

TEST(Recording, KeepsEveryBodysPoseAndWhetherItWasInView) {
  Config c = short_run("1", 1);
  c.world.bodies[1].enabled = true;  // the stationary decoy
  const Ran r(c);
  const Recording& rec = r.recording;
  ASSERT_EQ(rec.body_names, (std::vector<std::string>{"decoy", "stationary_decoy"}));
  const TrialRecording& tr = rec.trials.at(0);
  ASSERT_EQ(tr.bodies, 2);
  int stationary_seen = 0, decoy_seen = 0;
  for (int k = 0; k < tr.steps; ++k) {
    EXPECT_FLOAT_EQ(tr.at(k, 1).x_m, static_cast<float>(c.world.bodies[1].x_m));  // it never moves
    EXPECT_FLOAT_EQ(tr.at(k, 1).y_m, static_cast<float>(c.world.bodies[1].y_m));
    stationary_seen += tr.at(k, 1).in_view;
    decoy_seen += tr.at(k, 0).in_view;
    EXPECT_EQ(tr.at(k, 0).in_view == 1, tr.step[k].has(RecordedStep::kDecoyInView)) << "step " << k;
    // The recorded bearing is the bearing of the recorded pose from the recorded heading.
    const double expect = std::remainder(
        std::atan2(tr.at(k, 1).y_m, tr.at(k, 1).x_m) - tr.step[k].heading_rad, 2 * 3.14159265358979323846);
    EXPECT_NEAR(std::remainder(tr.at(k, 1).bearing_rad - expect, 2 * 3.14159265358979323846), 0.0, 1e-5);
  }
  EXPECT_GT(decoy_seen, 0);
  EXPECT_GT(stationary_seen, 0);
}
