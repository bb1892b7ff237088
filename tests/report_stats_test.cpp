// The report's statistics (view/report_stats.hpp) on hand-made numbers: quantiles, the spread across seeds,
// averaging down, the moving-average level, and the grouping of runs into experiments.

#include "autotelic/view/report_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace autotelic;
using experiment::TrialRecord;
using io::RunFolder;

namespace {

constexpr double kExact = 1e-12;  // sums of a few doubles

RunFolder run_of(const std::string& dir, std::uint64_t seed, const std::vector<double>& scores) {
  RunFolder r;
  r.dir = dir;
  r.config.run.seed = seed;
  r.config.run.trials = static_cast<int>(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) {
    TrialRecord t;
    t.trial = static_cast<int>(i) + 1;
    t.steps = 360;
    t.score = scores[i];
    r.trials.push_back(t);
  }
  return r;
}

}  // namespace

TEST(Quantile, MedianOfOddAndEvenCounts) {
  std::vector<double> odd = {3.0, 1.0, 2.0};
  EXPECT_EQ(view::quantile(odd, 0.5), 2.0);
  std::vector<double> even = {4.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(view::quantile(even, 0.5), 2.5);
  std::vector<double> one = {7.0};
  EXPECT_EQ(view::quantile(one, 0.25), 7.0);
  EXPECT_EQ(view::quantile(one, 0.75), 7.0);
}

TEST(Quantile, QuartilesInterpolateBetweenOrderStatistics) {
  std::vector<double> five = {5.0, 4.0, 3.0, 2.0, 1.0};
  EXPECT_EQ(view::quantile(five, 0.25), 2.0);
  EXPECT_EQ(view::quantile(five, 0.75), 4.0);
  std::vector<double> four = {1.0, 2.0, 3.0, 4.0};
  EXPECT_NEAR(view::quantile(four, 0.25), 1.75, kExact);  // h = 3 x 0.25: a quarter of the way from 1 to 2
  EXPECT_NEAR(view::quantile(four, 0.75), 3.25, kExact);
  EXPECT_EQ(view::quantile(four, 0.0), 1.0);
  EXPECT_EQ(view::quantile(four, 1.0), 4.0);
}

TEST(MeanOf, LeavesOutNaNs) {
  EXPECT_NEAR(view::mean_of({1.0, view::kNoValue, 2.0, 6.0}), 3.0, kExact);
  EXPECT_TRUE(std::isnan(view::mean_of({view::kNoValue})));
  EXPECT_TRUE(std::isnan(view::mean_of({})));
}

TEST(Spread, PerTrialAcrossSeedsWithShortRunsAndNaNs) {
  const RunFolder a = run_of("a", 1, {0.1, 0.4, 0.9});
  const RunFolder b = run_of("b", 2, {0.2, 0.6});
  RunFolder c = run_of("c", 3, {0.3, 0.5, 0.7});
  c.trials[2].score = view::kNoValue;
  const view::Spread s = view::spread({&a, &b, &c}, 4, &TrialRecord::score);
  ASSERT_EQ(s.median.size(), 4u);
  EXPECT_NEAR(s.median[0], 0.2, kExact);
  EXPECT_NEAR(s.q1[0], 0.15, kExact);
  EXPECT_NEAR(s.q3[0], 0.25, kExact);
  EXPECT_NEAR(s.median[1], 0.5, kExact);
  EXPECT_EQ(s.median[2], 0.9);  // b has no trial 3 and c's is NaN: a alone
  EXPECT_EQ(s.q1[2], 0.9);
  EXPECT_TRUE(std::isnan(s.median[3]));  // nobody has trial 4
}

TEST(BinMeans, AveragesConsecutiveTrialsAtTheirMeanTrialNumber) {
  const view::Binned b = view::bin_means({1.0, 2.0, 3.0, 4.0, 5.0}, 5, 2);
  EXPECT_EQ(b.x, (std::vector<double>{1.5, 3.5, 5.0}));
  EXPECT_EQ(b.y, (std::vector<double>{1.5, 3.5, 5.0}));
  const view::Binned one = view::bin_means({1.0, 2.0}, 2, 1);
  EXPECT_EQ(one.x, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(one.y, (std::vector<double>{1.0, 2.0}));
}

TEST(BinMeans, NaNsAreLeftOutAndABinOfThemHasNoValue) {
  const double nan = view::kNoValue;
  const view::Binned b = view::bin_means({nan, 4.0, nan, nan}, 4, 2);
  EXPECT_EQ(b.y[0], 4.0);
  EXPECT_TRUE(std::isnan(b.y[1]));
}

TEST(BinMeans, TwoThousandTrialsBecomeAtMostFourHundredPoints) {
  const std::vector<double> v(2000, 0.5);
  const view::Binned b = view::bin_means(v, 2000, 5);
  EXPECT_EQ(b.x.size(), 400u);
  EXPECT_EQ(b.x.front(), 3.0);
  EXPECT_EQ(b.x.back(), 1998.0);
}

TEST(MovingAverage, FirstTrialWhoseFiveTrialMeanReachesTheLevel) {
  // MA5 at trial 8 is (0 + 0 + 1 + 1 + 1) / 5 = 0.6, at trial 9 it is 0.8.
  const RunFolder r = run_of("r", 1, {0, 0, 0, 0, 0, 1, 1, 1, 1, 1});
  EXPECT_EQ(view::first_moving_average_at(r, 0.7), 9);
  EXPECT_EQ(view::first_moving_average_at(r, 0.5), 8);
  EXPECT_EQ(view::first_moving_average_at(r, 1.01), 0);
}

TEST(MovingAverage, IsDefinedFromTheFifthTrialOn) {
  const std::vector<double> ma = view::moving_average({1, 1, 1, 1, 0.5, 0});
  ASSERT_EQ(ma.size(), 6u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(ma[i])) << "trial " << i + 1;
  EXPECT_NEAR(ma[4], 0.9, kExact);  // (1 + 1 + 1 + 1 + 0.5) / 5
  EXPECT_NEAR(ma[5], 0.7, kExact);  // (1 + 1 + 1 + 0.5 + 0) / 5
}

TEST(MovingAverage, AHighStartBeforeAFullWindowDoesNotCount) {
  // A partial window at trial 1 would be 0.9; the first full window (trials 1-5) is 0.26.
  const RunFolder r = run_of("s", 1, {0.9, 0.1, 0.1, 0.1, 0.1, 0.1});
  EXPECT_EQ(view::first_moving_average_at(r, 0.8), 0);
  const view::MovingAveragePeak peak = view::peak_moving_average(r);
  EXPECT_EQ(peak.trial, 5);
  EXPECT_NEAR(peak.value, 0.26, kExact);
  EXPECT_EQ(view::first_moving_average_at(run_of("short", 1, {1, 1, 1, 1}), 0.8), 0);
  EXPECT_EQ(view::peak_moving_average(run_of("short", 1, {1, 1, 1, 1})).trial, 0);
}

TEST(MovingAverage, PeakIsTheFirstOfEqualsWithinTheTrialsAsked) {
  // MA5: trial 5 0.2, 6 0.4, 7 0.4, 8 0.6, 9 0.8.
  const RunFolder r = run_of("r", 1, {0, 0, 0, 0, 1, 1, 0, 1, 1});
  EXPECT_EQ(view::peak_moving_average(r, 7).trial, 6);
  EXPECT_NEAR(view::peak_moving_average(r, 7).value, 0.4, kExact);
  EXPECT_EQ(view::peak_moving_average(r).trial, 9);
  EXPECT_EQ(view::peak_moving_average(r, 100).trial, 9);
}

TEST(Groups, FolderNameIsTheParentOfASeedFolder) {
  EXPECT_EQ(view::folder_name("out/exp2/seed-3"), "exp2");
  EXPECT_EQ(view::folder_name("out/exp2/seed-3/"), "exp2");
  EXPECT_EQ(view::folder_name("out/hand"), "hand");
  EXPECT_EQ(view::folder_name("seed-1"), "seed-1");
}

TEST(Groups, RunsDifferingOnlyInSeedAreOneExperiment) {
  std::vector<RunFolder> runs = {run_of("e/seed-1", 1, {0.1, 0.2}), run_of("e/seed-2", 2, {0.3, 0.4, 0.5}),
                                 run_of("other", 1, {0.5}), run_of("hand", 1, {0.9})};
  runs[1].config.run.trials = 2;  // the same config as seed-1 but for the seed
  runs[2].config.run.trials = 2;
  runs[2].config.world.wall_radius_m = 3.0;
  runs[3].config.run.trials = 2;
  runs[3].config.run.controller = "handcoded";
  const std::vector<view::Group> groups = view::group_runs(runs);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].name, "e");
  ASSERT_EQ(groups[0].runs.size(), 2u);
  EXPECT_EQ(groups[0].runs[1], &runs[1]);
  EXPECT_EQ(groups[0].trials, 3);  // the longest run's
  EXPECT_EQ(groups[1].name, "other");
  EXPECT_FALSE(groups[1].handcoded);
  EXPECT_TRUE(groups[2].handcoded);
  EXPECT_EQ(groups[2].description, "hand-coded tracker");
}

TEST(Groups, DescriptionComesFromTheSignalsMap) {
  experiment::Config c;
  c.learning.signal = "error-centroid";
  EXPECT_EQ(view::describe(c).rfind("internal reinforcement, error-centroid: ", 0), 0u) << view::describe(c);
  c.learning.signal = "visual-centroid";
  EXPECT_EQ(view::describe(c).rfind("external reinforcement, visual-centroid: ", 0), 0u) << view::describe(c);
}

TEST(Groups, DescriptionNamesALearnerOtherThanThePapers) {
  experiment::Config c;
  EXPECT_EQ(view::describe(c).find("; learner"), std::string::npos) << view::describe(c);
  c.learning.learner = "actor-critic";
  const std::string d = view::describe(c);
  EXPECT_EQ(d.substr(d.size() - std::string("; learner actor-critic").size()), "; learner actor-critic") << d;
}

TEST(Groups, ErrorCentroidSaysPlainlyThatEveryCellCountsAlike) {
  experiment::Config c;
  c.learning.signal = "error-centroid";
  const std::string d = view::describe(c);
  EXPECT_EQ(d.find("weigh 1"), std::string::npos) << d;
  EXPECT_NE(d.find("each counted alike whatever its error"), std::string::npos) << d;
}

TEST(Groups, RepresentativeRunHasTheMedianMeanScore) {
  const std::vector<RunFolder> runs = {run_of("a", 1, {0.2, 0.2}), run_of("b", 2, {0.9, 0.9}),
                                       run_of("c", 3, {0.5, 0.5})};
  view::Group g;
  for (const RunFolder& r : runs) g.runs.push_back(&r);
  EXPECT_EQ(view::representative(g).dir, "c");
  g.runs.pop_back();  // of two, the lower
  EXPECT_EQ(view::representative(g).dir, "a");
}
