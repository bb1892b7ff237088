#include "autotelic/agent/tracker.hpp"

#include <gtest/gtest.h>

#include "autotelic/experiment/step.hpp"

using namespace autotelic;
using namespace autotelic::run;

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
  const RunResult r = run_experiment(c, {});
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
    const RunResult r = run_experiment(c, {});
    EXPECT_GT(r.trials.back().visible, 0.8) << "seed " << seed;
  }
}
