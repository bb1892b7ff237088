#include "autotelic/experiment/recording.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/run_folder.hpp"
#include "test_support.hpp"

using namespace autotelic;
using namespace autotelic::run;

namespace {

constexpr double kU8Step = 1.0 / 255.0;  // one step of an 8-bit image value
constexpr double kI8Step = 1.0 / 127.0;  // one step of an 8-bit error value

std::vector<int> trials_of(const std::string& spec, int trials) {
  std::vector<int> out;
  const std::string e = parse_recorded_trials(spec, trials, out);
  EXPECT_EQ(e, "") << spec;
  return out;
}

std::string error_of(const std::string& spec, int trials) {
  std::vector<int> out;
  return parse_recorded_trials(spec, trials, out);
}

Config short_run(const std::string& record, int trials = 3) {
  Config c;
  c.run.trials = trials;
  c.run.seed = 2;
  c.record.trials.text = record;
  return c;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(RecordedTrials, KeywordsNumbersAndRangesAreSortedAndUnique) {
  EXPECT_EQ(trials_of("first,mid,last", 2000), (std::vector<int>{1, 1000, 2000}));
  EXPECT_EQ(trials_of("first,mid,last", 3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(trials_of(" last , 44,1, 40-42 ", 2000), (std::vector<int>{1, 40, 41, 42, 44, 2000}));
  EXPECT_EQ(trials_of("1,1,first", 5), (std::vector<int>{1}));
  EXPECT_EQ(trials_of("mid-last", 10), (std::vector<int>{5, 6, 7, 8, 9, 10}));
  EXPECT_TRUE(trials_of("", 10).empty());
  EXPECT_TRUE(trials_of("none", 10).empty());
}

TEST(RecordedTrials, NumbersPastTheRunAreLeftOut) {
  EXPECT_EQ(trials_of("first,44,last", 10), (std::vector<int>{1, 10}));
  EXPECT_EQ(trials_of("8-60", 10), (std::vector<int>{8, 9, 10}));
}

TEST(RecordedTrials, MalformedItemsAreErrors) {
  for (const char* bad : {"0", "x", "1,,2", "5-2", "-3", "1.5", "first-", "1-2-3"}) {
    EXPECT_NE(error_of(bad, 100), "") << bad;
  }
  EXPECT_TRUE(contains(error_of("1-2000", 2000), "more than"));
}

TEST(RecordedTrials, ConfigKeyAcceptsTextIntegerOrArrayAndNamesItselfInErrors) {
  EXPECT_TRUE(config_from_overrides({"record.trials=1,44,last"}).ok());
  EXPECT_EQ(config_from_overrides({"record.trials=44"}).config.record.trials.text, "44");
  EXPECT_EQ(config_from_overrides({"record.trials=[1, \"last\"]"}).config.record.trials.text, "1,last");
  const ConfigResult bad = config_from_overrides({"record.trials=1,zero"});
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_TRUE(contains(bad.errors[0], "record.trials")) << bad.errors[0];
  EXPECT_TRUE(contains(bad.errors[0], "zero")) << bad.errors[0];
  const ConfigResult wrong = config_from_overrides({"record.trials=true"});
  ASSERT_FALSE(wrong.ok());
  EXPECT_TRUE(contains(wrong.errors[0], "record.trials")) << wrong.errors[0];
}

TEST(RecordedTrials, ResolvedConfigReadsBackTheSameList) {
  const ConfigResult c = config_from_overrides({"record.trials=[2, 3]"});
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(contains(to_toml(c.config), "[record]\ntrials = \"2,3\""));
}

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

TEST(Recording, DoesNotChangeTheRun) {
  const RunResult with = run_experiment(short_run("first,mid,last"), {});
  const RunResult without = run_experiment(short_run(""), {});
  EXPECT_EQ(core::fnv1a64(trials_csv(with.trials)), core::fnv1a64(trials_csv(without.trials)));
  EXPECT_TRUE(without.recording.trials.empty());
  ASSERT_EQ(with.recording.trials.size(), 3u);
}

TEST(Recording, KeepsEveryStepOfTheNamedTrialsAndOnlyThose) {
  const RunResult r = run_experiment(short_run("1,3"), {});
  ASSERT_EQ(r.recording.trials.size(), 2u);
  EXPECT_EQ(r.recording.trials[0].trial, 1);
  EXPECT_EQ(r.recording.trials[0].steps, r.trials[0].steps);
  EXPECT_EQ(r.recording.trials[1].trial, 3);
  EXPECT_EQ(r.recording.trials[1].steps, r.trials[2].steps);
}

TEST(Recording, CameraImagesMatchTheFramesOfTheSameSteps) {
  Config c = short_run("1", 1);
  RunOptions o;
  o.frames = 400;  // more than one trial's steps: every step of trial 1
  const RunResult r = run_experiment(c, o);
  const TrialRecording& tr = r.recording.trials.at(0);
  ASSERT_GT(tr.steps, 0);
  int in_view = 0;
  for (int k = 0; k < tr.steps; ++k) {
    for (int i = 0; i < 400; ++i) {
      ASSERT_NEAR(tr.s[k * 400 + i] / 255.0, r.frames[k].data[i], 0.5 * kU8Step + 1e-9) << "step " << k;
    }
    in_view += tr.step[k].has(RecordedStep::kDecoyInView);
  }
  EXPECT_GT(in_view, 0);
}

TEST(Recording, ErrorMapIsCameraMinusPredictionAndLegStartsHaveNone) {
  const RunResult r = run_experiment(short_run("2"), {});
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
  const RunResult r = run_experiment(c, {});
  const TrialRecording& tr = r.recording.trials.at(0);
  constexpr double kPathSlackM = 0.3;
  EXPECT_NEAR(tr.step[0].decoy_x_m, 0.0, 0.05);
  EXPECT_NEAR(tr.step[0].decoy_y_m, c.world.decoy.path_radius_m, 0.05);
  for (int k = 0; k < tr.steps; ++k) {
    const double radius = std::hypot(tr.step[k].decoy_x_m, tr.step[k].decoy_y_m);
    EXPECT_NEAR(radius, c.world.decoy.path_radius_m, kPathSlackM) << "step " << k;
  }
  EXPECT_EQ(tr.step[tr.steps - 1].leg, 1);
}

TEST(Recording, HandcodedRunsKeepImagesWithoutPredictionOrFeedback) {
  Config c = short_run("1", 1);
  c.run.controller = "handcoded";
  const RunResult r = run_experiment(c, {});
  const TrialRecording& tr = r.recording.trials.at(0);
  ASSERT_GT(tr.steps, 0);
  for (int k = 0; k < tr.steps; ++k) {
    EXPECT_FALSE(tr.step[k].has(RecordedStep::kHasPrediction));
    EXPECT_FALSE(tr.step[k].has(RecordedStep::kHasFeedback));
  }
}

TEST(RecordingFile, RoundTripGivesTheSameBytes) {
  const RunResult r = run_experiment(short_run("1,3"), {});
  const std::string bytes = encode_recording(r.recording);
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(bytes, back, error)) << error;
  ASSERT_EQ(back.trials.size(), 2u);
  EXPECT_EQ(back.trials[1].steps, r.recording.trials[1].steps);
  EXPECT_EQ(encode_recording(back), bytes);
}

TEST(RecordingFile, TruncatedFlippedOrForeignFilesAreRejected) {
  const RunResult r = run_experiment(short_run("1", 1), {});
  const std::string good = encode_recording(r.recording);
  Recording rec;
  std::string error;
  core::Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    EXPECT_FALSE(decode_recording(autotelic::testing_support::damaged(good, i, rng), rec, error))
        << "case " << i;
    EXPECT_FALSE(error.empty());
  }
  EXPECT_FALSE(decode_recording("hello, world", rec, error));
  EXPECT_FALSE(decode_recording("", rec, error));
}

TEST(RecordingFile, RestoreFillsTheBuffersOfAFreshRecording) {
  const Config c = short_run("1,3");
  const RunResult r = run_experiment(c, {});
  Recording back;
  std::string error;
  ASSERT_TRUE(decode_recording(encode_recording(r.recording), back, error)) << error;
  Recording fresh = make_recording(c);
  EXPECT_EQ(restore_recording(fresh, back), "");
  EXPECT_EQ(fresh.trials[0].capacity, 2 * c.world.max_leg_steps);
  EXPECT_EQ(encode_recording(fresh), encode_recording(r.recording));
  Recording other = make_recording(short_run("2"));
  EXPECT_NE(restore_recording(other, back), "");
}

TEST(RecordingFile, WrittenFileHoldsTheEncodedBytes) {
  const RunResult r = run_experiment(short_run("1,3"), {});
  const std::string path = testing::TempDir() + "/recording-file-" + std::to_string(::getpid()) + ".bin";
  ASSERT_EQ(write_recording_file(path, r.recording), "");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, encode_recording(r.recording));
  std::remove(path.c_str());
  EXPECT_NE(write_recording_file("/no/such/folder/recording.bin", r.recording), "");
}
