#include "autotelic/experiment/step.hpp"

#include <gtest/gtest.h>

#include "autotelic/core/rng.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/io/run_folder.hpp"

using namespace autotelic;
using namespace autotelic::run;

namespace {

Config short_learner_run(std::uint64_t seed, const char* signal = "error-centroid") {
  Config c;
  c.run.trials = 3;
  c.run.seed = seed;
  c.learning.signal = signal;
  return c;
}

std::uint64_t hash_of_run(const Config& c) { return core::fnv1a64(trials_csv(run_experiment(c, {}).trials)); }

}  // namespace

// Golden values pin the whole loop (world, camera, network, CRBP, signals). A change of behaviour changes
// them; update them only for a change that is meant, and say so in its commit.
TEST(Experiment, GoldenHashOfAShortInternalRun) {
  EXPECT_EQ(hash_of_run(short_learner_run(1)), 10191293631903974965ULL);
}

TEST(Experiment, GoldenHashOfAShortExternalRun) {
  EXPECT_EQ(hash_of_run(short_learner_run(1, "visual-centroid")), 15755754805255572435ULL);
}

TEST(Experiment, SameSeedSameTrials) {
  EXPECT_EQ(hash_of_run(short_learner_run(4)), hash_of_run(short_learner_run(4)));
  EXPECT_NE(hash_of_run(short_learner_run(4)), hash_of_run(short_learner_run(5)));
}

TEST(Experiment, LearnerRunReportsFeedbackAndPredictionError) {
  const RunResult r = run_experiment(short_learner_run(2), {});
  ASSERT_EQ(r.trials.size(), 3u);
  for (const TrialRecord& t : r.trials) {
    EXPECT_EQ(t.reward_pos + t.reward_neg + t.reward_zero, t.steps);
    EXPECT_FALSE(std::isnan(t.tss));
    EXPECT_GE(t.tau_mean, 0.0);
    EXPECT_LE(t.tau_mean, 100.0);
  }
  ASSERT_TRUE(r.network.has_value());
}

TEST(Experiment, PredictionErrorFallsOverTheFirstTrials) {
  Config c = short_learner_run(3);
  c.run.trials = 10;
  const RunResult r = run_experiment(c, {});
  EXPECT_LT(r.trials.back().tss, 0.5 * r.trials.front().tss);
}

TEST(Experiment, FramesKeepTheFirstCameraImages) {
  Config c = short_learner_run(1);
  c.run.trials = 1;
  RunOptions o;
  o.frames = 4;
  const RunResult r = run_experiment(c, o);
  ASSERT_EQ(r.frames.size(), 4u);
  EXPECT_EQ(r.frames[0].data.size(), 400u);
}

TEST(NetworkFile, RoundTripGivesTheSameWeights) {
  const RunResult r = run_experiment(short_learner_run(6), {});
  const std::string bytes = encode_network(*r.network);
  learn::Srn back;
  std::string error;
  ASSERT_TRUE(decode_network(bytes, back, error)) << error;
  EXPECT_EQ(back.w.w_s_h, r.network->w.w_s_h);
  EXPECT_EQ(back.w.b_p, r.network->w.b_p);
  EXPECT_EQ(encode_network(back), bytes);
}
