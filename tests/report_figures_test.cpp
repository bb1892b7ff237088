// The report's charts (view/report_figures.hpp) on hand-made runs: chart spans, the paper's mark, the
// hand-coded level, the mix of r and attention per body.

#include "autotelic/view/report_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace autotelic;
using experiment::TrialRecord;
using io::RunFolder;

namespace {

int count(const std::string& s, const std::string& part) {
  int n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

RunFolder run_with_signal(const std::string& signal, int trials) {
  RunFolder r;
  r.dir = "x/seed-1";
  r.config.learning.signal = signal;
  r.config.run.trials = trials;
  for (int t = 1; t <= trials; ++t) {
    TrialRecord rec;
    rec.trial = t;
    rec.steps = 360;
    rec.score = 0.5;
    r.trials.push_back(rec);
  }
  return r;
}

}  // namespace

TEST(ChartSpan, LongRunsAreAveragedDownToAtMostFourHundredPoints) {
  EXPECT_EQ(view::span_for(100, view::kFigure3Trials).last_trial, 100);
  EXPECT_EQ(view::span_for(2000, view::kFigure3Trials).last_trial, 150);
  EXPECT_EQ(view::span_for(2000, view::kFigure3Trials).bin, 1);
  EXPECT_EQ(view::span_for(400, 0).bin, 1);
  EXPECT_EQ(view::span_for(401, 0).bin, 2);
  EXPECT_EQ(view::span_for(2000, 0).bin, 5);
  EXPECT_EQ(view::per_point(view::span_for(2000, 0)), "each point the mean of 5 trials");
  EXPECT_EQ(view::per_point(view::span_for(12, 0)), "one point per trial");
}

TEST(ScoreChart, PaperPeakIsMarkedForAnErrorMapSignalOnly) {
  const RunFolder error = run_with_signal("error-centroid", 50);
  const RunFolder visual = run_with_signal("visual-centroid", 50);
  view::Group g;
  g.runs = {&error};
  const view::ChartSpan span = view::span_for(50, view::kFigure3Trials);
  EXPECT_EQ(view::score_chart(g, span, view::kNoValue, "a", "").marks.size(), 1u);
  g.runs = {&visual};
  EXPECT_EQ(view::score_chart(g, span, view::kNoValue, "b", "").marks.size(), 0u);
  g.runs = {&error};
  EXPECT_EQ(view::score_chart(g, view::span_for(40, 0), view::kNoValue, "c", "").marks.size(), 0u);  // < 44
}

TEST(ScoreChart, HandcodedLevelIsALevelLine) {
  const RunFolder r = run_with_signal("error-centroid", 10);
  view::Group g;
  g.runs = {&r};
  const view::ChartSpan span = view::span_for(10, 0);
  EXPECT_TRUE(view::score_chart(g, span, view::kNoValue, "a", "").levels.empty());
  const view::svg::Chart with = view::score_chart(g, span, 0.9, "a", "");
  ASSERT_EQ(with.levels.size(), 1u);
  EXPECT_EQ(with.levels[0].y, 0.9);
}

TEST(RewardMix, BandsStackTheFractionsOfSteps) {
  RunFolder r = run_with_signal("error-centroid", 1);
  r.trials[0].reward_pos = 1;
  r.trials[0].reward_zero = 1;
  r.trials[0].reward_neg = 2;
  view::Group g;
  g.runs = {&r};
  const view::svg::Chart c = view::reward_mix_chart(g, view::span_for(1, 0), "m");
  ASSERT_EQ(c.areas.size(), 3u);  // +1, 0, -1 from the bottom
  EXPECT_EQ(c.areas[0].lo[0], 0.0);
  EXPECT_EQ(c.areas[0].hi[0], 0.25);
  EXPECT_EQ(c.areas[1].hi[0], 0.5);
  EXPECT_EQ(c.areas[2].hi[0], 1.0);
}

TEST(Attention, OneLineAndBandPerBodyAndALineWhereABodyAppears) {
  std::vector<RunFolder> runs = {run_with_signal("error-centroid", 20),
                                 run_with_signal("error-centroid", 20)};
  for (RunFolder& r : runs) {
    r.bodies = {"decoy", "newcomer"};
    experiment::Config& c = r.config;
    sim::BodyParams newcomer;
    newcomer.name = "newcomer";
    newcomer.appear_trial = 8;
    c.world.bodies.push_back(newcomer);
    for (TrialRecord& t : r.trials) {
      t.bodies = 2;
      t.body[0].attention = t.trial < 8 ? 0.6 : 0.2;
      t.body[1].attention = t.trial < 8 ? 0.0 : 0.5;
    }
  }
  runs[1].trials[3].body[0].attention = 0.4;  // seeds differ at trial 4: the median is their mean
  view::Group g;
  g.name = "x";
  g.runs = {&runs[0], &runs[1]};
  g.trials = 20;
  const view::svg::Chart c = view::attention_chart(g, view::span_for(20, 0), "att");
  const std::string svg = view::svg::render(c);
  EXPECT_EQ(count(svg, "class=\"attention-line\""), 2);
  EXPECT_EQ(count(svg, "class=\"attention-band\""), 2);
  EXPECT_EQ(count(svg, "class=\"event-line\""), 1);  // the newcomer appears at trial 8; the decoy never moves
  const view::svg::Line& decoy = c.lines.front();
  ASSERT_EQ(decoy.y.size(), 20u);
  EXPECT_DOUBLE_EQ(decoy.y[0], 0.6);
  EXPECT_DOUBLE_EQ(decoy.y[3], 0.5);
  EXPECT_DOUBLE_EQ(decoy.y[10], 0.2);
}

TEST(PpoCharts, FourChartsWhoseLinesSkipTheTrialsWithoutAnUpdate) {
  RunFolder r = run_with_signal("error-centroid", 6);
  for (TrialRecord& t : r.trials) {
    t.has_ppo = true;
    t.ppo_value_mean = 0.5 * t.trial;
    if (t.trial == 2 || t.trial == 5) {  // the updates ended in trials 2 and 5 only
      t.ppo_approx_kl = 0.01 * t.trial;
      t.ppo_clip_fraction = 0.1 * t.trial;
      t.ppo_entropy = 3.0;
    }
  }
  view::Group g;
  g.runs = {&r};
  const std::vector<view::svg::Chart> charts = view::ppo_charts(g, view::span_for(6, 0), "p");
  ASSERT_EQ(charts.size(), 4u);
  EXPECT_EQ(charts[0].id, "p-value");
  EXPECT_EQ(charts[1].id, "p-approx-kl");
  EXPECT_EQ(charts[2].id, "p-clip-fraction");
  EXPECT_EQ(charts[3].id, "p-entropy");
  ASSERT_EQ(charts[0].lines.size(), 1u);
  EXPECT_EQ(charts[0].lines[0].y.size(), 6u);  // the value: every trial
  const view::svg::Line& kl = charts[1].lines.at(0);
  EXPECT_EQ(kl.x, (std::vector<double>{2.0, 5.0}));
  ASSERT_EQ(kl.y.size(), 2u);
  EXPECT_DOUBLE_EQ(kl.y[0], 0.02);
  EXPECT_DOUBLE_EQ(kl.y[1], 0.05);
  EXPECT_EQ(charts[2].y_min, 0.0);  // a fraction: the whole of [0, 1]
  EXPECT_EQ(charts[2].y_max, 1.0);
  EXPECT_EQ(count(view::svg::render(charts[1]), "nan"), 0);
}

TEST(Svg, ABandWithoutValuesForSomeTrialsBreaksIntoClosedShapesOfTheRest) {
  // A shorter run's trials past its end have no value: the band stops there, and starts again after a gap.
  view::svg::Chart c;
  c.x_max = 10;
  c.y_min = 0;
  c.y_max = 1;
  const double gap = std::numeric_limits<double>::quiet_NaN();
  c.areas.push_back(
      {{1, 2, 3, 4, 5, 6}, {0.1, 0.1, gap, 0.2, 0.2, gap}, {0.5, 0.5, 0.5, 0.6, 0.6, 0.6}, "gap-band"});
  const std::string svg = view::svg::render(c);
  EXPECT_EQ(count(svg, "nan"), 0);
  const std::string start = "<path class=\"gap-band\" d=\"";
  const std::size_t at = svg.find(start);
  ASSERT_NE(at, std::string::npos);
  const std::size_t from = at + start.size();
  const std::string d = svg.substr(from, svg.find('"', from) - from);
  EXPECT_EQ(count(d, "M"), 2) << d;  // points 1-2 and 4-5
  EXPECT_EQ(count(d, "Z"), 2) << d;
}
