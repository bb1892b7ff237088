// Experiments side by side (view/report_compare.hpp) on hand-made run folders: phases around a body's
// arrival, grouping by world, labels from the keys that differ, the per-seed means and their quartiles, and
// the Markdown tables.

#include "autotelic/view/report_compare.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace autotelic;
using experiment::Config;
using experiment::TrialRecord;
using io::RunFolder;
using view::Group;

namespace {

constexpr double kExact = 1e-12;

// A run of `trials` trials of `config` whose attention on body 0 is `attention` in every trial and whose
// score is `score`.
RunFolder run_of(const Config& config, std::uint64_t seed, int trials, double score, double attention) {
  RunFolder r;
  r.dir = "runs/x/seed-" + std::to_string(seed);
  r.config = config;
  r.config.run.seed = seed;
  r.bodies = {"decoy"};
  for (int t = 1; t <= trials; ++t) {
    TrialRecord rec;
    rec.trial = t;
    rec.steps = 360;
    rec.score = score;
    rec.visible = 0.5;
    rec.bodies = 1;
    rec.body[0].attention = attention;
    r.trials.push_back(rec);
  }
  return r;
}

Config with_signal(const std::string& signal) {
  Config c;
  c.learning.signal = signal;
  return c;
}

}  // namespace

TEST(PhasesOf, TenthsAtTheEndsOnly) {
  const std::vector<view::Phase> p = view::phases_of(Config{}, 500);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].first, 1);
  EXPECT_EQ(p[0].last, 50);
  EXPECT_EQ(p[1].first, 451);
  EXPECT_EQ(p[1].last, 500);
}

TEST(PhasesOf, ATenthBeforeAndFromABodysArrival) {
  Config c;
  sim::BodyParams newcomer = c.world.bodies.front();
  newcomer.name = "newcomer";
  newcomer.carries_legs = false;
  newcomer.enabled = true;
  newcomer.appear_trial = 300;
  c.world.bodies.push_back(newcomer);
  const std::vector<view::Phase> p = view::phases_of(c, 1000);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[1].first, 200);
  EXPECT_EQ(p[1].last, 299);
  EXPECT_EQ(p[2].first, 300);
  EXPECT_EQ(p[2].last, 399);
  EXPECT_NE(p[2].name.find("newcomer appears"), std::string::npos);
  EXPECT_EQ(p[3].first, 901);
  EXPECT_EQ(p[1].bodies, std::vector<int>({0}));     // before it appears: the decoy only
  EXPECT_EQ(p[2].bodies, std::vector<int>({0, 1}));  // from trial 300: both
}

TEST(CompareGroups, LabelsNameTheKeysThatDiffer) {
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 10, 0.5, 0.2),
                                 run_of(with_signal("rnd"), 1, 10, 0.5, 0.2)};
  const std::vector<Group> groups = view::group_runs(runs);
  const std::vector<view::Comparison> cmp = view::compare_groups(groups);
  ASSERT_EQ(cmp.size(), 1u);
  ASSERT_EQ(cmp[0].labels.size(), 2u);
  EXPECT_EQ(cmp[0].labels[0], "learning.signal = error-centroid");
  EXPECT_EQ(cmp[0].labels[1], "learning.signal = rnd");
}

TEST(DifferenceLabels, NameEveryGroupByItsOwnValueAcrossWorlds) {
  Config wide = with_signal("error-centroid");
  wide.world.wall_radius_m = 3.0;
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 10, 0.5, 0.2),
                                 run_of(wide, 1, 10, 0.5, 0.2)};
  const std::vector<Group> groups = view::group_runs(runs);
  const std::vector<std::string> labels = view::difference_labels({&groups[0], &groups[1]});
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[1], "world.wall_radius_m = 3.0");
  EXPECT_NE(labels[0], labels[1]);
}

TEST(DifferenceLabels, PastMaxKeysTheRestAreCounted) {
  Config other = with_signal("rnd");
  other.signal.centroid.error_threshold = 0.35;
  other.world.wall_radius_m = 3.0;
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 10, 0.5, 0.2),
                                 run_of(other, 1, 10, 0.5, 0.2)};
  const std::vector<Group> groups = view::group_runs(runs);
  const std::vector<std::string> labels = view::difference_labels({&groups[0], &groups[1]}, 1);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_NE(labels[1].find(" and 2 more keys"), std::string::npos) << labels[1];
}

TEST(CompareGroups, OtherWorldsAreNotCompared) {
  Config wide = with_signal("rnd");
  wide.world.wall_radius_m = 3.0;
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 10, 0.5, 0.2),
                                 run_of(wide, 1, 10, 0.5, 0.2)};
  const std::vector<Group> groups = view::group_runs(runs);
  EXPECT_TRUE(view::compare_groups(groups).empty());  // two worlds of one experiment each
}

TEST(AcrossSeeds, MediansOfPerSeedMeansOverThePhase) {
  const Config c = with_signal("rnd");
  std::vector<RunFolder> runs;
  for (int seed = 1; seed <= 5; ++seed) runs.push_back(run_of(c, seed, 20, 0.1 * seed, 0.0));
  // Seed 3's attention is 1 in trials 11-20 only: its mean over 11-20 is 1, over 1-20 it is 0.5.
  for (int t = 10; t < 20; ++t) runs[2].trials[t].body[0].attention = 1.0;
  const std::vector<Group> groups = view::group_runs(runs);
  ASSERT_EQ(groups.size(), 1u);
  const auto score = [](const TrialRecord& t, int) { return t.score; };
  const auto attention = [](const TrialRecord& t, int b) { return t.body[b].attention; };
  const view::Quartiles s = view::across_seeds(groups[0], 1, 20, score, 0);
  EXPECT_NEAR(s.median, 0.3, kExact);
  EXPECT_NEAR(s.q1, 0.2, kExact);
  EXPECT_NEAR(s.q3, 0.4, kExact);
  EXPECT_NEAR(view::across_seeds(groups[0], 11, 20, attention, 0).q3, 0.0, kExact);
  std::vector<RunFolder> two = {runs[2]};
  const std::vector<Group> g2 = view::group_runs(two);
  EXPECT_NEAR(view::across_seeds(g2[0], 11, 20, attention, 0).median, 1.0, kExact);
  EXPECT_NEAR(view::across_seeds(g2[0], 1, 20, attention, 0).median, 0.5, kExact);
}

TEST(ComparisonMarkdown, ARowPerExperimentAndAColumnPerBodyAndPhase) {
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 100, 0.8, 0.25),
                                 run_of(with_signal("prediction-error"), 1, 100, 0.4, 0.5)};
  const std::string md = view::comparison_markdown(view::group_runs(runs));
  EXPECT_NE(md.find("| learning.signal = error-centroid | 1 | 0.8 [0.8, 0.8] | 0.5 [0.5, 0.5] | 0.25 [0.25, "
                    "0.25] | 0.25 [0.25, 0.25] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("att. decoy, 1-10 | att. decoy, 91-100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("learning.signal = prediction-error | 1 | 0.4"), std::string::npos) << md;
}

TEST(ComparisonHtml, NothingWhenNoWorldHasTwoExperiments) {
  std::vector<RunFolder> runs = {run_of(with_signal("rnd"), 1, 10, 0.5, 0.2),
                                 run_of(with_signal("rnd"), 2, 10, 0.5, 0.2)};
  EXPECT_EQ(view::comparison_html(view::group_runs(runs)), "");
}

TEST(CompareGroups, TheTrackerIsNamedByItsControllerOnly) {
  Config tracker = with_signal("error-centroid");
  tracker.run.controller = "handcoded";
  std::vector<RunFolder> runs = {run_of(with_signal("error-centroid"), 1, 10, 0.5, 0.2),
                                 run_of(with_signal("rnd"), 1, 10, 0.5, 0.2),
                                 run_of(tracker, 1, 10, 0.9, 0.8)};
  runs[2].config.run.controller = "handcoded";
  std::vector<Group> groups = view::group_runs(runs);
  groups[2].handcoded = true;
  const std::vector<view::Comparison> cmp = view::compare_groups(groups);
  ASSERT_EQ(cmp.size(), 1u);
  ASSERT_EQ(cmp[0].labels.size(), 3u);
  EXPECT_EQ(cmp[0].labels[0], "learning.signal = error-centroid");  // not run.controller = learner
  EXPECT_EQ(cmp[0].labels[2], "run.controller = handcoded");        // not its unused signal
}

TEST(ComparisonHtml, AWorldWithoutALegBodyHasNoScoreChartOrColumn) {
  Config a = with_signal("error-centroid"), b = with_signal("prediction-error");
  for (Config* c : {&a, &b}) {
    for (sim::BodyParams& body : c->world.bodies) body.carries_legs = false;
  }
  std::vector<RunFolder> runs = {run_of(a, 1, 20, 0.0, 0.25), run_of(b, 1, 20, 0.0, 0.5)};
  const std::vector<Group> groups = view::group_runs(runs);
  const std::string html = view::comparison_html(groups);
  ASSERT_NE(html.find("<section class=\"comparison\""), std::string::npos);
  EXPECT_EQ(html.find("cmp1-score"), std::string::npos);
  EXPECT_NE(html.find("cmp1-att-decoy"), std::string::npos);
  EXPECT_NE(html.find("</td><td>1</td><td>&ndash;</td>"), std::string::npos) << html;  // the score cell
  const std::string md = view::comparison_markdown(groups);
  EXPECT_NE(md.find("| learning.signal = error-centroid | 1 | - | 0.5 [0.5, 0.5] |"), std::string::npos)
      << md;
  // With the paper's decoy the same runs have a score chart.
  std::vector<RunFolder> scored = {run_of(with_signal("error-centroid"), 1, 20, 0.0, 0.25),
                                   run_of(with_signal("prediction-error"), 1, 20, 0.0, 0.5)};
  EXPECT_NE(view::comparison_html(view::group_runs(scored)).find("cmp1-score"), std::string::npos);
}
