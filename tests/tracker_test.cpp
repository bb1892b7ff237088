#include "autotelic/agent/tracker.hpp"

#include <gtest/gtest.h>

#include "autotelic/experiment/step.hpp"

using namespace autotelic;
using namespace autotelic::agent;
using autotelic::experiment::Config;
using autotelic::experiment::RunState;

namespace {

core::Image image_with_column(int col) {
  core::Image img(40, 10);
  for (int row = 3; row < 7; ++row) img.at(col, row) = 1.0f;
  return img;
}

}  // namespace

TEST(Tracker, CentredDecoyStops) {
  TrackerParams p;
  TrackerState s;
  core::Image img(40, 10);
  img.at(19, 5) = img.at(20, 5) = 1.0f;
  EXPECT_EQ(tracker_level(p, s, img), 4);
}

TEST(Tracker, DecoyRightOfCentreTurnsRightFasterTheFartherItIs) {
  TrackerParams p;
  TrackerState s;
  const int near = tracker_level(p, s, image_with_column(22));
  const int far = tracker_level(p, s, image_with_column(30));
  EXPECT_GT(near, 4);
  EXPECT_GT(far, near);
  EXPECT_EQ(tracker_level(p, s, image_with_column(39)), 8);
}

TEST(Tracker, DecoyLeftOfCentreTurnsLeft) {
  TrackerParams p;
  TrackerState s;
  EXPECT_LT(tracker_level(p, s, image_with_column(12)), 4);
}

TEST(Tracker, ControllerStateSurvivesSaveAndRestore) {
  TrackerController a(TrackerParams{});
  StepInfo info;
  a.decide(image_with_column(3), info);  // last seen on the left
  core::ByteWriter out;
  a.save(out);
  TrackerController b(TrackerParams{});
  core::ByteReader in(out.bytes());
  ASSERT_EQ(b.restore(in), "");
  const core::Image empty(40, 10);
  EXPECT_EQ(b.decide(empty, info), a.decide(empty, info));
  EXPECT_LT(b.decide(empty, info), 4);
  std::string bad = out.bytes();
  bad[0] = 7;
  core::ByteReader bad_in(bad);
  EXPECT_NE(b.restore(bad_in), "");
}

TEST(Tracker, NothingInViewTurnsTowardWhereTheDecoyWasLastSeen) {
  TrackerParams p;
  TrackerState s;
  const core::Image empty(40, 10);
  tracker_level(p, s, image_with_column(35));
  EXPECT_EQ(tracker_level(p, s, empty), 4 + p.search_levels);
  tracker_level(p, s, image_with_column(3));
  EXPECT_EQ(tracker_level(p, s, empty), 4 - p.search_levels);
}

// The paper's hand-coded tracker scored 0.92; ours must track as well over whole trials.
TEST(Tracker, HandcodedRunScoresAboveNinetyOverTenTrials) {
  Config c;
  c.run.controller = "handcoded";
  c.run.trials = 10;
  RunState r = autotelic::experiment::start_run(c);
  autotelic::experiment::run_to_end(r);
  ASSERT_EQ(r.trials.size(), 10u);
  double mean = 0.0;
  for (const auto& t : r.trials) mean += t.score / 10;
  EXPECT_GT(mean, 0.90);
  EXPECT_LT(mean, 1.0);
}

TEST(Tracker, RandomHeadingStillFindsTheDecoy) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Config c;
    c.run.controller = "handcoded";
    c.run.trials = 2;
    c.run.seed = seed;
    RunState r = autotelic::experiment::start_run(c);
    autotelic::experiment::run_to_end(r);
    EXPECT_GT(r.trials.back().visible, 0.8) << "seed " << seed;
  }
}
