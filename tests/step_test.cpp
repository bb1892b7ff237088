// The open step (experiment/step.hpp): golden runs, the order of the named points, and that a run driven
// step by step, trial by trial or to the end is the same run.

#include "autotelic/experiment/step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/io/run_folder.hpp"
#include "scenes.hpp"

using namespace autotelic;
using namespace autotelic::experiment;

namespace {

Config short_learner_run(std::uint64_t seed, const char* signal = "error-centroid") {
  Config c;
  c.run.trials = 3;
  c.run.seed = seed;
  c.learning.signal = signal;
  return c;
}

std::vector<TrialRecord> run_all(const Config& c) {
  RunState s = start_run(c);
  run_to_end(s);
  return s.trials;
}

std::uint64_t hash_of_run(const Config& c) { return core::fnv1a64(io::trials_csv(run_all(c))); }

// Writes down the named points as they come.
struct Trace final : Observer {
  std::string points;
  void on_leg_start(const RunState&, sim::Leg leg) override {
    points += leg == sim::Leg::kLeftward ? "L" : "R";
  }
  void on_step(const RunState&, const StepView&) override { points += "."; }
  void on_trial_end(const RunState&, TrialRecord&) override { points += "E"; }
  void on_trial_done(const RunState&) override { points += "D"; }
};

}  // namespace

// Golden values pin the whole loop (world, camera, network, CRBP, signals). A change of behaviour changes
// them; update them only for a change that is meant, and say so in its commit.
TEST(Step, GoldenHashOfAShortInternalRun) {
  EXPECT_EQ(hash_of_run(short_learner_run(1)), 10191293631903974965ULL);
}

TEST(Step, GoldenHashOfAShortExternalRun) {
  EXPECT_EQ(hash_of_run(short_learner_run(1, "visual-centroid")), 15755754805255572435ULL);
}

TEST(Step, GoldenHashesOfShortActorCriticRuns) {
  Config map = short_learner_run(1);
  map.learning.learner = "actor-critic";
  map.network.value = 1;
  Config scalar = map;
  scalar.learning.signal = "prediction-error";
  scalar.learning.ac.sampling = learn::AcSampling::kTau;
  scalar.learning.ac.entropy = 0.01;
  EXPECT_EQ(hash_of_run(map), 14437454884904668662ULL);
  EXPECT_EQ(hash_of_run(scalar), 2357676919834087522ULL);
}

// The paper's three configs as their files give them (configs/*.toml, 3 trials, seed 1): the robot fixed at
// the centre, no food, no drives. A change to the mobile path, food or drives must leave these bytes alone.
TEST(Step, GoldenHashesOfThePapersConfigs) {
  const std::uint64_t internal = hash_of_run(scenes::with(scenes::paper_internal(), 3, 1));
  const std::uint64_t external = hash_of_run(scenes::with(scenes::paper_external(), 3, 1));
  const std::uint64_t handcoded = hash_of_run(scenes::with(scenes::handcoded(), 3, 1));
  EXPECT_EQ(internal, 10191293631903974965ULL) << internal;  // the defaults' (above): the paper's
  EXPECT_EQ(external, 11410649754336851039ULL) << external;
  EXPECT_EQ(handcoded, 3836491563984496492ULL) << handcoded;
}

// configs/homeostasis.toml for 3 trials (run.trial_steps = 360 each), seed 1: the mobile robot, its drive
// group, three foods, the drives and the drives signal, and trials.csv's drives columns. The value pins the
// behaviour of main at 3e7dc04 (computed from that build, not derived by hand): a later change to the mobile
// path shows here; update it only for a change that is meant, and say so in its commit.
TEST(Step, GoldenHashOfAShortHomeostasisRun) {
  const Config c = scenes::with(scenes::homeostasis(), 3, 1);
  ASSERT_TRUE(c.world.mobile.mobile);
  const std::uint64_t h = hash_of_run(c);
  EXPECT_EQ(h, 6996992061636337695ULL) << h;
  EXPECT_EQ(hash_of_run(c), h);  // same seed, same bytes
}

TEST(Step, SameSeedSameTrials) {
  EXPECT_EQ(hash_of_run(short_learner_run(4)), hash_of_run(short_learner_run(4)));
  EXPECT_NE(hash_of_run(short_learner_run(4)), hash_of_run(short_learner_run(5)));
}

TEST(Step, SteppingOneByOneIsTheSameRunAsRunningToTheEnd) {
  const Config c = short_learner_run(7);
  RunState s = start_run(c);
  int boundaries = 0;
  long long steps = 0;
  while (!run_finished(s)) {
    const Boundary b = step(s);
    ++steps;
    boundaries += b != Boundary::kNone;
  }
  EXPECT_EQ(boundaries, 2 * c.run.trials);  // a leg end and a trial end per trial
  EXPECT_EQ(steps, s.steps_done);
  EXPECT_EQ(io::trials_csv(s.trials), io::trials_csv(run_all(c)));
}

TEST(Step, NamedPointsComeInTheirOrder) {
  Config c = short_learner_run(2);
  c.run.trials = 2;
  RunState s = start_run(c);
  Trace trace;
  s.observers.push_back(&trace);
  run_to_end(s);
  // Per trial: the leftward leg starts, its steps, the rightward leg, its steps, the row, the boundary.
  const std::string& p = trace.points;
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front(), 'L');
  std::size_t at = 0;
  for (const TrialRecord& t : s.trials) {
    const std::size_t left = p.find('L', at), right = p.find('R', left), end = p.find("ED", right);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(static_cast<int>(end - left - 2), t.steps);  // every step between L and ED, R aside
    EXPECT_EQ(p.substr(left + 1, right - left - 1).find_first_not_of('.'), std::string::npos);
    at = end + 2;
  }
  EXPECT_EQ(at, p.size());
}

TEST(Step, ObserversSeeTheStepBeforeItActs) {
  // The view's world is the one S_t saw: the heading an observer sees is the heading before step 9 turns.
  struct Headings final : Observer {
    std::vector<double> seen;
    void on_step(const RunState&, const StepView& v) override { seen.push_back(v.world->state.heading_rad); }
  } headings;
  Config c = short_learner_run(3);
  c.run.trials = 1;
  RunState s = start_run(c);
  s.observers.push_back(&headings);
  const double first = s.world.state.heading_rad;
  step(s);
  ASSERT_EQ(headings.seen.size(), 1u);
  EXPECT_EQ(headings.seen[0], first);
  EXPECT_NE(s.world.state.heading_rad, first);  // step 9 turned it (the first level is not "stop" here)
}

TEST(Step, LearnerRunReportsFeedbackAndPredictionError) {
  const std::vector<TrialRecord> trials = run_all(short_learner_run(2));
  ASSERT_EQ(trials.size(), 3u);
  for (const TrialRecord& t : trials) {
    EXPECT_EQ(t.reward_pos + t.reward_neg + t.reward_zero, t.steps);
    EXPECT_FALSE(std::isnan(t.tss));
    EXPECT_GE(t.tau_mean, 0.0);
    EXPECT_LE(t.tau_mean, 100.0);
  }
}

TEST(Step, PredictionErrorFallsOverTheFirstTrials) {
  Config c = short_learner_run(3);
  c.run.trials = 10;
  const std::vector<TrialRecord> trials = run_all(c);
  EXPECT_LT(trials.back().tss, 0.5 * trials.front().tss);
}

TEST(Step, FramesKeepTheFirstCameraImages) {
  Config c = short_learner_run(1);
  c.run.trials = 1;
  c.run.frames = 4;
  experiment::Run run(c);
  run_to_end(run.state);
  ASSERT_EQ(run.frames.frames().size(), 4u);
  const std::vector<float>& first = run.frames.frames()[0].data;
  EXPECT_EQ(first.size(), 400u);
  // The first frame is the first observation: a fresh start renders it again.
  RunState again = start_run(c);
  sim::observe(again.world, again.world_rng);
  EXPECT_EQ(first, again.world.frame.image.data);
}

TEST(Step, StepsAfterTheFirstTrialNeverAllocate) {
  const Config c = scenes::with(scenes::paper_internal(), 3, 1);
  RunState s = start_run(c);
  run_trial(s);  // the first trial touches everything once
  const long before = testing_support::allocations();
  for (int k = 0; k < 200; ++k) step(s);
  EXPECT_EQ(testing_support::allocations() - before, 0);
}

TEST(Step, TheWorldStreamGoesIntoTheState) {
  // The first heading is drawn from the world stream; the stream's state after it is the run's.
  const Config c = short_learner_run(9);
  core::Rng fresh(9, core::Stream::kWorld);
  fresh.uniform();
  EXPECT_EQ(start_run(c).world_rng, fresh);
}
