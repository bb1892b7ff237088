// The browser page's view of a running run (view/serve_feed.hpp, view/serve_data.hpp): an observer that
// copies frames at most so many times a second and every trial's row, never allocating in the step and
// changing nothing of the run's bytes.

#include "autotelic/view/serve_feed.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "alloc_counter.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/view/serve_data.hpp"

namespace experiment = autotelic::experiment;
namespace io = autotelic::io;
namespace view = autotelic::view;

namespace {

experiment::Config config_of(const std::vector<std::string>& sets, const std::string& file = "") {
  const experiment::ConfigResult c =
      file.empty() ? experiment::config_from_overrides(sets) : experiment::load_config(file, sets);
  EXPECT_TRUE(c.ok()) << (c.errors.empty() ? "" : c.errors.front());
  return c.config;
}

// A run of `trials` trials watched by `feed` (or not).
experiment::RunState watched_run(const experiment::Config& config, view::LiveFeed* feed) {
  experiment::RunState s = experiment::start_run(config);
  if (feed != nullptr) s.observers.push_back(feed);
  while (!experiment::run_finished(s)) experiment::run_trial(s);
  return s;
}

TEST(LiveFeed, TakesEveryStepAtAHighRateAndOneFrameAtALowOne) {
  const experiment::Config c = config_of({"run.trials=1"});
  view::LiveFeed fast(c, 1e9), slow(c, 0.1);
  experiment::RunState s = experiment::start_run(c);
  s.observers.push_back(&fast);
  s.observers.push_back(&slow);
  experiment::run_trial(s);
  view::LiveFrame f = view::sized_frame(c), g = view::sized_frame(c);
  ASSERT_TRUE(fast.read_frame(f));
  ASSERT_TRUE(slow.read_frame(g));
  EXPECT_EQ(f.seq, s.steps_done);
  EXPECT_EQ(g.seq, 1);  // a trial takes far less than the 10 s between frames
  EXPECT_EQ(f.steps_done, s.steps_done);
  EXPECT_EQ(f.path_len, std::min<long long>(s.steps_done, view::kLivePathSteps));
}

TEST(LiveFeed, TheFrameIsTheLastStepsCameraImage) {
  const experiment::Config c = config_of({"run.trials=1"});
  view::LiveFeed feed(c, 1e9);
  experiment::RunState s = experiment::start_run(c);
  s.observers.push_back(&feed);
  experiment::run_trial(s);
  view::LiveFrame f;
  ASSERT_TRUE(feed.read_frame(f));
  ASSERT_EQ(f.s.size(), static_cast<std::size_t>(c.camera.width * c.camera.height));
  // The step's S_t as the world still shows it after the trial's last step (no observation since).
  EXPECT_EQ(f.s, s.world.frame.image.data);
  const nlohmann::json j = nlohmann::json::parse(view::frame_json(feed));
  EXPECT_EQ(j["s"]["w"], c.camera.width);
  EXPECT_EQ(j["s"]["v"].size(), f.s.size());
  EXPECT_EQ(j["arena"]["bodies"].size(), f.bodies.size());
}

TEST(LiveFeed, ItsStepNeverAllocates) {
  const experiment::Config c = config_of({"run.trials=2"});
  view::LiveFeed feed(c, 1e9);
  experiment::RunState s = experiment::start_run(c);
  experiment::run_trial(s);  // the run's own buffers settle in its first trial
  s.observers.push_back(&feed);
  const long before = autotelic::testing_support::allocations();
  for (int k = 0; k < 50; ++k) experiment::step(s);
  const long with_feed = autotelic::testing_support::allocations() - before;
  s.observers.pop_back();
  const long before_plain = autotelic::testing_support::allocations();
  for (int k = 0; k < 50; ++k) experiment::step(s);
  EXPECT_EQ(with_feed, autotelic::testing_support::allocations() - before_plain);
}

TEST(LiveFeed, KeepsEveryTrialsRow) {
  const experiment::Config c = config_of({"run.trials=3"});
  view::LiveFeed feed(c, 10.0);
  const experiment::RunState s = watched_run(c, &feed);
  std::vector<experiment::TrialRecord> rows;
  feed.read_rows(rows);
  EXPECT_EQ(io::trials_csv(rows, io::trial_column_set(c)), io::trials_csv(s.trials, io::trial_column_set(c)));
}

TEST(LiveFeed, AWatchedRunHasTheBytesOfAnUnwatchedOne) {
  // The paper's world, and the mobile robot with food and drives.
  for (const std::string world : {"", AUTOTELIC_CONFIGS "/homeostasis.toml"}) {
    const experiment::Config c = config_of({"run.trials=3"}, world);
    view::LiveFeed feed(c, 1e9);
    const experiment::RunState watched = watched_run(c, &feed);
    const experiment::RunState alone = watched_run(c, nullptr);
    EXPECT_EQ(io::encode_checkpoint(watched), io::encode_checkpoint(alone)) << world;
    EXPECT_EQ(io::trials_csv(watched.trials, io::trial_column_set(c)),
              io::trials_csv(alone.trials, io::trial_column_set(c)))
        << world;
  }
}

TEST(LiveHub, NamesEachFeedByItsFolderUnderTheRoot) {
  const experiment::Config c = config_of({"run.trials=1"});
  view::LiveHub hub("runs/x", 10.0, 0.0);
  experiment::Observer* one = hub.watch("runs/x/seed-3", c);
  EXPECT_EQ(hub.watch("runs/x/seed-3", c), one);
  hub.watch("runs/x", c);
  EXPECT_EQ(hub.ids(), (std::vector<std::string>{".", "seed-3"}));
  EXPECT_EQ(hub.find("seed-3"), one);
  EXPECT_EQ(hub.find("seed-4"), nullptr);
}

}  // namespace
