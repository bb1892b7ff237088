// The live view: its frames, and that a run drawn live is the same run.

#include "autotelic/view/live.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "autotelic/io/run_folder.hpp"
#include "scenes.hpp"

using namespace autotelic::experiment;
using namespace autotelic::view;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

int count(const std::string& s, const std::string& part) {
  int n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The frames of the first steps of a short learner run that have an error map.
std::vector<std::string> frames_of_a_run(const LiveLayout& layout, int wanted) {
  Config c;
  c.run.trials = 1;
  struct Frames final : Observer {
    const LiveLayout& layout;
    int wanted;
    std::vector<std::string> frames;
    Frames(const LiveLayout& l, int w) : layout(l), wanted(w) {}
    void on_step(const RunState& s, const StepView& v) override {
      if (static_cast<int>(frames.size()) < wanted && v.info->has_prediction)
        frames.push_back(live_frame(s, v, layout));
    }
  } watch(layout, wanted);
  RunState s = start_run(c);
  s.observers.push_back(&watch);
  run_to_end(s);
  return watch.frames;
}

}  // namespace

TEST(Live, FrameShowsTrialScoreFeedbackAndTwoImagesOfHalfBlocks) {
  LiveLayout layout;
  layout.scale = 2;
  const std::vector<std::string> frames = frames_of_a_run(layout, 3);
  ASSERT_EQ(frames.size(), 3u);
  const std::string& f = frames.back();
  EXPECT_EQ(f.rfind("\x1b[H", 0), 0u);  // drawn in place from the home position
  EXPECT_TRUE(contains(f, "trial 1/1"));
  EXPECT_TRUE(contains(f, "score so far"));
  EXPECT_TRUE(contains(f, "r = "));
  EXPECT_TRUE(contains(f, "tau = "));
  EXPECT_TRUE(contains(f, "camera image S_t"));
  EXPECT_TRUE(contains(f, "error map E_t"));
  // 40 x 10 pixels at scale 2: 80 half-blocks across, 10 text rows per image.
  EXPECT_EQ(count(f, "\u2580"), 2 * 80 * 10);
}

TEST(Live, TheMapsKindAndThresholdComeFromTheSignal) {
  Config c;
  c.signal.centroid.error_threshold = 0.35;
  EXPECT_DOUBLE_EQ(live_layout(start_run(c)).error_threshold, 0.35f);
  EXPECT_EQ(live_layout(start_run(c)).map_kind, autotelic::learn::MapKind::kError);
  c.learning.signal = "visual-centroid";
  EXPECT_EQ(live_layout(start_run(c)).error_threshold, 0.0);
  EXPECT_EQ(live_layout(start_run(c)).map_kind, autotelic::learn::MapKind::kImage);
}

TEST(Live, ScaleOneHalvesTheImages) {
  LiveLayout layout;
  layout.scale = 1;
  const std::vector<std::string> frames = frames_of_a_run(layout, 1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(count(frames[0], "\u2580"), 2 * 40 * 5);
}

TEST(Live, PlainLayoutHasNoColourEscapes) {
  LiveLayout layout;
  layout.color = false;
  const std::vector<std::string> frames = frames_of_a_run(layout, 1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(contains(frames[0], "\x1b[38;5;"));
}

TEST(Live, ViewRedrawsAtMostItsRateAndLeavesTheRunUnchanged) {
  Config c;
  c.run.trials = 2;
  RunState plain = start_run(c);
  run_to_end(plain);
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  long long drawn = 0;
  RunState live = start_run(c);
  {
    LiveView view(sink, c, 1e-3);  // one frame per 1000 s: only the first step draws
    live.observers.push_back(&view);
    run_to_end(live);
    live.observers.pop_back();
    drawn = view.frames_drawn();
  }
  std::fclose(sink);
  EXPECT_EQ(autotelic::io::trials_csv(live.trials), autotelic::io::trials_csv(plain.trials));
  EXPECT_EQ(live.steps_done, plain.trials[0].steps + plain.trials[1].steps);
  EXPECT_EQ(drawn, 1);
}

TEST(Live, RateIsAPositiveNumberOfStepsPerSecondOrReal) {
  double r = 0.0;
  EXPECT_EQ(parse_live_rate("real", r), "");
  EXPECT_EQ(r, 10.0);
  EXPECT_EQ(r, kRealStepsPerS);
  EXPECT_EQ(parse_live_rate("2.5", r), "");
  EXPECT_EQ(r, 2.5);
  EXPECT_EQ(parse_live_rate("1000", r), "");
  EXPECT_EQ(r, 1000.0);
  for (const char* bad : {"0", "-1", "abc", "", "inf", "nan", "5x", "Real", " 5"}) {
    r = 7.0;
    EXPECT_EQ(parse_live_rate(bad, r),
              "--live-rate " + std::string(bad) +
                  ": expected a positive number of steps per second, or real (10 steps/s, the paper's robot)")
        << bad;
    EXPECT_EQ(r, 7.0) << bad;
  }
}

TEST(Live, StepKIsDueKOverTheRateSecondsAfterTheFirst) {
  const auto start = std::chrono::steady_clock::time_point{} + std::chrono::seconds(100);
  EXPECT_EQ(live_step_due(start, 0, 10.0), start);
  EXPECT_EQ(live_step_due(start, 10, 10.0), start + std::chrono::seconds(1));
  EXPECT_EQ(live_step_due(start, 5, 2.0), start + std::chrono::milliseconds(2500));
}

TEST(Live, TheViewKeepsThePaceItIsGivenAndNoneByDefault) {
  Config c;
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  {
    LiveView plain(sink, c);
    EXPECT_EQ(plain.steps_per_s(), 0.0);
    LiveView paced(sink, c, 15.0, kRealStepsPerS);
    EXPECT_EQ(paced.steps_per_s(), 10.0);
  }
  std::fclose(sink);
}

TEST(Live, APacedViewLeavesTheRunUnchanged) {
  Config c;
  c.run.trials = 1;
  RunState plain = start_run(c);
  run_to_end(plain);
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  RunState live = start_run(c);
  {
    LiveView view(sink, c, 15.0, 1e7);  // a pace far above what the run reaches: no waiting to speak of
    live.observers.push_back(&view);
    run_to_end(live);
    live.observers.pop_back();
  }
  std::fclose(sink);
  EXPECT_EQ(autotelic::io::trials_csv(live.trials), autotelic::io::trials_csv(plain.trials));
}

TEST(Live, CommandLineLiveRateNeedsLiveAndAGoodRate) {
  const fs::path base = fs::path(testing::TempDir()) / ("live-rate-" + std::to_string(getpid()));
  fs::remove_all(base);
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  const std::string bin = AUTOTELIC_BIN;
  const auto run = [&](const std::string& flags, const std::string& log) {
    return std::system((bin + " run " + cfg + " " + flags + " --out " + (base / "out").string() + " 2>" + log)
                           .c_str()) >>
           8;
  };
  fs::create_directories(base);
  const std::string log = (base / "log.txt").string();
  EXPECT_EQ(run("--live-rate 5", log), 2);
  EXPECT_TRUE(contains(slurp(log), "autotelic: run: --live-rate 5 paces the live view: it needs --live"))
      << slurp(log);
  EXPECT_FALSE(fs::exists(base / "out"));
  for (const char* bad : {"0", "-2", "fast"}) {
    EXPECT_EQ(run("--live --live-rate " + std::string(bad), log), 2) << bad;
    EXPECT_TRUE(contains(slurp(log), "autotelic: --live-rate " + std::string(bad) + ": expected a positive"))
        << slurp(log);
    EXPECT_FALSE(fs::exists(base / "out")) << bad;
  }
  EXPECT_EQ(run("--live --live-rate 1e7", log), 0) << slurp(log);
  EXPECT_TRUE(fs::exists(base / "out" / "summary.json"));
  fs::remove_all(base);
}

TEST(Live, CommandLineRunWithLiveWritesTheSameFolder) {
  const fs::path base = fs::path(testing::TempDir()) / ("live-" + std::to_string(getpid()));
  fs::remove_all(base);
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  const std::string bin = AUTOTELIC_BIN;
  ASSERT_EQ(std::system((bin + " run " + cfg + " --out " + (base / "a").string() + " 2>/dev/null").c_str()),
            0);
  const std::string log = (base / "live.txt").string();
  ASSERT_EQ(
      std::system((bin + " run " + cfg + " --live --out " + (base / "b").string() + " 2>" + log).c_str()), 0);
  EXPECT_EQ(slurp(base / "a" / "trials.csv"), slurp(base / "b" / "trials.csv"));
  EXPECT_EQ(slurp(base / "a" / "recording.bin"), slurp(base / "b" / "recording.bin"));
  const std::string shown = slurp(log);
  EXPECT_TRUE(contains(shown, "autotelic --live")) << shown.substr(0, 200);
  EXPECT_TRUE(contains(shown, "\u2580"));
  EXPECT_EQ(std::system((bin + " run " + cfg + " --live --seeds 1-2 --out " + (base / "c").string() +
                         " >/dev/null 2>&1")
                            .c_str()) >>
                8,
            2);
  fs::remove_all(base);
}

TEST(Live, WithTheSonarTheFrameDrawsItsRingBesideTheCameraAndPAndE) {
  const ConfigResult r = config_from_overrides({"senses=[\"camera\", \"sonar\"]", "run.trials=1"});
  ASSERT_TRUE(r.ok());
  LiveLayout layout;
  layout.scale = 2;
  struct First final : Observer {
    const LiveLayout& layout;
    std::string frame;
    explicit First(const LiveLayout& l) : layout(l) {}
    void on_step(const RunState& s, const StepView& v) override {
      if (frame.empty() && v.info->has_prediction) frame = live_frame(s, v, layout);
    }
  } watch(layout);
  RunState s = start_run(r.config);
  s.observers.push_back(&watch);
  for (int k = 0; k < 5; ++k) step(s);
  const std::string& f = watch.frame;
  ASSERT_FALSE(f.empty());
  EXPECT_TRUE(contains(f, "S_t: camera | sonar (16 cells around the robot"));
  EXPECT_TRUE(contains(f, "prediction P_(t-1): camera | sonar"));
  EXPECT_TRUE(contains(f, "error map E_t"));
  // S, P and E, each 40 + 1 + 6 cells across at scale 2: 94 half-blocks across, 10 text rows.
  EXPECT_EQ(count(f, "\u2580"), 3 * 94 * 10);
}

namespace {

// The last frame (plain layout) and the arena map of a short run of configs/homeostasis.toml: a mobile robot
// with drives and food.
struct MobileFrame {
  std::string frame;
  LiveArena arena;
  double distance_m = 0.0;
};

MobileFrame last_frame_of_a_mobile_run() {
  Config c = autotelic::scenes::with(autotelic::scenes::homeostasis(), 1, 3);
  c.world.trial_steps = 240;
  struct Last final : Observer {
    LiveLayout layout;
    MobileFrame out;
    void on_step(const RunState& s, const StepView& v) override {
      out.frame = live_frame(s, v, layout);
      out.arena = live_arena(*v.world, 24);
      out.distance_m = v.world->state.totals.distance_m;
    }
  } watch;
  watch.layout.color = false;
  RunState s = start_run(c);
  s.observers.push_back(&watch);
  run_to_end(s);
  return watch.out;
}

}  // namespace

TEST(Live, AMobileRobotIsDrawnWhereItIsWithItsDrives) {
  const MobileFrame m = last_frame_of_a_mobile_run();
  ASSERT_GT(m.distance_m, 0.5);  // it drove somewhere
  EXPECT_TRUE(m.arena.robot_col != 12 || m.arena.robot_row != 12)
      << m.arena.robot_col << "," << m.arena.robot_row;
  EXPECT_EQ(m.arena.at(m.arena.robot_col, m.arena.robot_row), 160);
  EXPECT_TRUE(contains(m.frame, "energy "));
  EXPECT_TRUE(contains(m.frame, "restless "));
  EXPECT_TRUE(contains(m.frame, "  W "));
  EXPECT_TRUE(contains(m.frame, "arena from above"));
  EXPECT_TRUE(contains(m.frame, "R"));
}

TEST(Live, ARobotAtTheCentreIsInTheMiddlePixelAndFoodIsGreen) {
  Config c = autotelic::scenes::with(autotelic::scenes::homeostasis(), 1, 3);
  const RunState s = start_run(c);
  const LiveArena a = live_arena(s.world, 24);
  EXPECT_EQ(a.robot_col, 12);
  EXPECT_EQ(a.robot_row, 12);
  // food1 at (1, 0): east of the centre, on the middle row.
  int green_east = 0;
  for (int col = 13; col < 24; ++col) green_east += a.at(col, 12) == 34;
  EXPECT_EQ(green_east, 1);
}

TEST(Live, AFixedRobotsFrameHasNoArenaOrDrives) {
  LiveLayout layout;
  const std::vector<std::string> frames = frames_of_a_run(layout, 1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(contains(frames[0], "arena from above"));
  EXPECT_FALSE(contains(frames[0], "energy "));
}
