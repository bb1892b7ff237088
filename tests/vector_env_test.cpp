// The batch of environments (experiment/vector_env.hpp): the same results on any number of threads, and
// Gymnasium 1.0's next-step autoreset.

#include "autotelic/experiment/vector_env.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "scenes.hpp"

using namespace autotelic;

namespace {

constexpr int kEnvs = 5;
constexpr int kObs = 400;

struct Outputs {
  std::vector<float> obs = std::vector<float>(kEnvs * kObs);
  std::vector<double> reward = std::vector<double>(kEnvs);
  std::unique_ptr<bool[]> truncated = std::make_unique<bool[]>(kEnvs);
  std::vector<std::int32_t> step = std::vector<std::int32_t>(kEnvs);
  experiment::BatchOut out() {
    experiment::BatchOut o;
    o.obs = obs.data();
    o.reward = reward.data();
    o.truncated = truncated.get();
    o.step = step.data();
    return o;
  }
};

// Every observation and reward of `steps` batch steps on `threads` threads, seeds 10 + i, one reset seed.
std::vector<double> trace(int threads, int steps) {
  experiment::VectorEnv v(scenes::paper_internal(), {{"score", 1.0}, {"prediction-error", 0.1}}, kEnvs,
                          threads);
  Outputs o;
  std::vector<std::uint64_t> seeds{10, 11, 12, 13, 14}, again(kEnvs, 77);
  experiment::reset_all(v, seeds, o.out());
  std::vector<double> out;
  std::vector<int> levels(kEnvs);
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < kEnvs; ++i) levels[i] = (k + 3 * i) % 9;
    experiment::step_all(v, levels, again, o.out());
    out.insert(out.end(), o.reward.begin(), o.reward.end());
    out.insert(out.end(), o.obs.begin(), o.obs.end());
  }
  return out;
}

}  // namespace

TEST(WorkerPool, CoversEverySliceOnceOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3, 7}) {
    experiment::WorkerPool pool(threads);
    for (int n : {0, 1, 5, 64}) {
      std::vector<std::atomic<int>> hits(n);
      for (int round = 0; round < 50; ++round) {
        pool.run(n, [&](int begin, int end) {
          for (int i = begin; i < end; ++i) hits[i].fetch_add(1);
        });
      }
      for (int i = 0; i < n; ++i)
        EXPECT_EQ(hits[i].load(), 50) << threads << " threads, n " << n << ", " << i;
    }
  }
}

TEST(WorkerPool, AnAdaptivePoolCoversEverySliceOnceWhicheverItChooses) {
  experiment::WorkerPool pool(3, true);
  EXPECT_TRUE(pool.adaptive());
  constexpr int n = 64,
                rounds = experiment::WorkerPool::kProbeBatches + experiment::WorkerPool::kReprobeEvery + 40;
  std::vector<std::atomic<int>> hits(n);
  std::atomic<int> chunks{0};
  for (int round = 0; round < rounds; ++round) {
    pool.run(n, [&](int begin, int end) {
      chunks.fetch_add(1);
      for (int i = begin; i < end; ++i) hits[i].fetch_add(1);
    });
    const int in_use = pool.threads_in_use();
    EXPECT_TRUE(in_use == 1 || in_use == 3) << in_use;
  }
  for (int i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), rounds) << i;
  // The probes ran batches both ways: on the caller alone (one chunk) and split over the pool (many).
  EXPECT_GT(chunks.load(), rounds);
  EXPECT_FALSE(experiment::WorkerPool(1, true).adaptive());
}

TEST(WorkerPool, AnAdaptivePoolUsesTheCallerAloneForABatchTooCheapToShare) {
  experiment::WorkerPool pool(2, true);
  std::atomic<int> sum{0};
  for (int round = 0; round < experiment::WorkerPool::kProbeBatches; ++round) {
    pool.run(2, [&](int begin, int end) { sum.fetch_add(end - begin); });
  }
  // Two additions: waking a worker costs far more than it saves.
  EXPECT_EQ(pool.threads_in_use(), 1);
  EXPECT_EQ(sum.load(), 2 * experiment::WorkerPool::kProbeBatches);
}

TEST(VectorEnv, TheSameResultsOnOneTwoAndThreeThreads) {
  const std::vector<double> one = trace(1, 800);  // past the first trial's end: autoresets included
  EXPECT_EQ(trace(2, 800), one);
  EXPECT_EQ(trace(3, 800), one);
  EXPECT_EQ(trace(0, 800), one);  // the adaptive pool
}

TEST(VectorEnv, AnEndedEpisodeIsResetByTheNextStepItsActionIgnored) {
  experiment::VectorEnv v(scenes::paper_internal(), {{"score", 1.0}}, kEnvs, 1);
  Outputs o;
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5}, again{21, 22, 23, 24, 25};
  experiment::reset_all(v, seeds, o.out());
  std::vector<int> levels(kEnvs, 4);
  int k = 0;
  while (!o.truncated[0]) {
    experiment::step_all(v, levels, again, o.out());
    ++k;
  }
  EXPECT_TRUE(v.autoreset[0]);
  levels[0] = 0;  // ignored: env 0 is reset
  experiment::step_all(v, levels, again, o.out());
  EXPECT_EQ(o.reward[0], 0.0);
  EXPECT_FALSE(o.truncated[0]);
  EXPECT_EQ(o.step[0], 0);
  EXPECT_EQ(v.envs[0].seed, 21u);
  experiment::Env fresh = experiment::make_env(scenes::paper_internal(), {{"score", 1.0}});
  experiment::reset_env(fresh, 21);
  EXPECT_EQ(std::vector<float>(o.obs.begin(), o.obs.begin() + kObs), fresh.run->world.frame.image.data);
  EXPECT_GT(k, 100);
}

// docs/how-to/drives.md: a mobile robot's batch takes a drive level per env beside its turn level; env i goes
// where a single env of its seed goes with the same two levels.
TEST(VectorEnv, MobileEnvsDriveAsSingleEnvsOfTheSameLevels) {
  const std::vector<experiment::RewardTerm> terms{{"drives", 1.0}};
  experiment::VectorEnv v(scenes::homeostasis(), terms, kEnvs, 2);
  Outputs o;
  std::vector<double> x(kEnvs), y(kEnvs), energy(kEnvs);
  experiment::BatchOut out = o.out();
  out.x_m = x.data();
  out.y_m = y.data();
  out.energy = energy.data();
  std::vector<std::uint64_t> seeds{30, 31, 32, 33, 34}, again(kEnvs, 77);
  experiment::reset_all(v, seeds, out);
  std::vector<experiment::Env> single;
  for (int i = 0; i < kEnvs; ++i) {
    single.push_back(experiment::make_env(scenes::homeostasis(), terms));
    experiment::reset_env(single.back(), seeds[i]);
  }
  std::vector<int> levels(kEnvs), drives(kEnvs);
  double moved = 0.0;
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < kEnvs; ++i) {
      levels[i] = (k + 3 * i) % 9;
      drives[i] = (k / 7 + i) % 2 ? 8 : (k + i) % 9;
    }
    experiment::step_all(v, levels, drives, again, out);
    for (int i = 0; i < kEnvs; ++i) {
      const experiment::EnvStep s = experiment::step_env(single[i], levels[i], drives[i]);
      const sim::ArenaState& st = single[i].run->world.state;
      ASSERT_EQ(o.reward[i], s.reward) << "env " << i << " step " << k;
      ASSERT_EQ(x[i], st.robot_pos.x) << "env " << i << " step " << k;
      ASSERT_EQ(y[i], st.robot_pos.y) << "env " << i << " step " << k;
      ASSERT_EQ(energy[i], st.drives.energy) << "env " << i << " step " << k;
      moved += st.events.moved_m;
    }
  }
  EXPECT_GT(moved, 1.0);
}

// A single env is a batch of one (python/'s ArenaEnv): its outputs in BatchBuffers are the env's own step,
// world and drives, through the one table of the drives' fields.
TEST(VectorEnv, ABatchOfOneWritesTheEnvsStepWorldAndDrivesIntoItsBuffers) {
  const std::vector<experiment::RewardTerm> terms{{"drives", 1.0}};
  experiment::VectorEnv v(scenes::homeostasis(), terms, 1, 1);
  experiment::BatchBuffers buffers(1, 0, v.bodies, true);
  experiment::BatchOut out = buffers.out();
  out.obs = nullptr;
  const std::uint64_t seed[1] = {40};
  experiment::reset_all(v, seed, out);
  experiment::Env single = experiment::make_env(scenes::homeostasis(), terms);
  experiment::reset_env(single, 40);
  std::vector<int> turn(1), drive(1);
  int fields = 0;
  experiment::for_each_drive_field([&](std::string_view, auto, auto) { ++fields; });
  EXPECT_EQ(fields, experiment::kDriveFields);
  for (int k = 0; k < 100; ++k) {
    turn[0] = (k * 5) % 9;
    drive[0] = k % 3 ? 8 : k % 9;
    experiment::step_all(v, turn, drive, seed, out);
    const experiment::EnvStep s = experiment::step_env(single, turn[0], drive[0]);
    const sim::ArenaState& st = single.run->world.state;
    ASSERT_EQ(buffers.reward[0], s.reward) << "step " << k;
    ASSERT_EQ(buffers.interest[0], s.interest) << "step " << k;
    ASSERT_EQ(buffers.step[0], single.run->step_in_trial) << "step " << k;
    ASSERT_FALSE(buffers.visible[0]) << "step " << k;  // no leg body: never written
    ASSERT_EQ(*out.energy, st.drives.energy) << "step " << k;
    ASSERT_EQ(*out.wellbeing, st.drives.wellbeing) << "step " << k;
    ASSERT_EQ(*out.bumped, st.events.bumped) << "step " << k;
    ASSERT_EQ(*out.meals, st.events.meals) << "step " << k;
    ASSERT_EQ(*out.x_m, st.robot_pos.x) << "step " << k;
    ASSERT_EQ(*out.y_m, st.robot_pos.y) << "step " << k;
  }
}

TEST(VectorEnv, ABatchOfOneStepsWithoutAllocating) {
  experiment::VectorEnv v(scenes::paper_internal(), {{"score", 1.0}, {"prediction-error", 1.0}}, 1, 1);
  experiment::BatchBuffers buffers(1, 400, v.bodies, true);
  const experiment::BatchOut out = buffers.out();
  const std::uint64_t seed[1] = {41};
  experiment::reset_all(v, seed, out);
  std::vector<int> turn(1, 2), drive;
  experiment::step_all(v, turn, drive, seed, out);
  const long before = testing_support::allocations();
  for (int k = 0; k < 200 && v.envs[0].run->trials.empty(); ++k) {
    turn[0] = (k * 7) % 9;
    experiment::step_all(v, turn, drive, seed, out);
  }
  EXPECT_EQ(testing_support::allocations(), before);
  EXPECT_GT(v.envs[0].run->step_in_trial, 100);
}

// Without a leg body (docs/how-to/drives.md) there is no bearing to give: 0 would read as "centred".
TEST(VectorEnv, WithoutALegBodyNoBearingOrVisibleIsWritten) {
  for (const bool leg : {false, true}) {
    experiment::VectorEnv v(leg ? scenes::paper_internal() : scenes::homeostasis(), {{"score", 1.0}}, 1, 1);
    EXPECT_EQ(v.leg_body, leg);
    double bearing = 123.0;
    bool visible = true;
    experiment::BatchOut out;
    out.bearing_deg = &bearing;
    out.visible = &visible;
    const std::uint64_t seed[1] = {5};
    experiment::reset_all(v, seed, out);
    std::vector<int> turn(1, 2);
    for (int k = 0; k < 20; ++k) experiment::step_all(v, turn, seed, out);
    EXPECT_EQ(bearing == 123.0, !leg) << leg;
  }
}

// An ended episode's row goes out whole: the world's trials.csv row of its trial.
TEST(VectorEnv, AnEndedEpisodesRowIsItsTrialsRecord) {
  experiment::VectorEnv v(scenes::paper_internal(), {{"prediction-error", 1.0}}, 1, 1);
  experiment::BatchBuffers buffers(1, 0, v.bodies, false);
  experiment::BatchOut out = buffers.out();
  const std::uint64_t seed[1] = {6};
  experiment::reset_all(v, seed, out);
  std::vector<int> turn(1);
  for (int k = 0; k < 2000 && !buffers.ended[0]; ++k) {
    turn[0] = (k * 5) % 9;
    experiment::step_all(v, turn, seed, out);
  }
  ASSERT_TRUE(buffers.ended[0]);
  const experiment::TrialRecord& row = v.envs[0].run->trials.back();
  const experiment::TrialRecord& out_row = buffers.episode_row[0];
  EXPECT_EQ(out_row.steps, row.steps);
  EXPECT_EQ(out_row.score, row.score);
  EXPECT_EQ(out_row.tss, row.tss);
  EXPECT_EQ(out_row.interest_mean, row.interest_mean);
  EXPECT_EQ(out_row.bodies, row.bodies);
  EXPECT_EQ(out_row.body[0].attention, row.body[0].attention);
  EXPECT_FALSE(std::isnan(out_row.tss));
}

// reset_all's restart: the envs it names begin their module again from their seed (a seeded reset), the
// others keep learning (an unseeded reset); an autoreset keeps it too.
TEST(VectorEnv, ResetAllRestartsTheModulesOfTheEnvsItNamesOnly) {
  const std::vector<experiment::RewardTerm> terms{{"prediction-error", 1.0}};
  experiment::VectorEnv v(scenes::paper_internal(), terms, 2, 2);
  Outputs o;
  const std::vector<std::uint64_t> seeds{5, 5}, again(2, 77);
  std::vector<int> levels(2);
  const auto rewards = [&](std::span<const std::uint8_t> restart) {
    experiment::reset_all(v, seeds, o.out(), restart);
    std::vector<double> env0, env1;
    for (int k = 0; k < 60; ++k) {
      levels[0] = levels[1] = (k * 7) % 9;
      experiment::step_all(v, levels, again, o.out());
      env0.push_back(o.reward[0]);
      env1.push_back(o.reward[1]);
    }
    return std::pair{env0, env1};
  };
  const auto [first0, first1] = rewards({});
  EXPECT_EQ(first0, first1);
  const std::vector<std::uint8_t> restart{1, 0};
  const auto [second0, second1] = rewards(restart);
  EXPECT_EQ(second0, first0);  // made new from seed 5
  EXPECT_NE(second1, first1);  // learnt from the first 60 steps
}
