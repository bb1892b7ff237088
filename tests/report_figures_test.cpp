// The report's figures (view/report_figures.hpp) on hand-made runs: chart spans, the paper's mark, the arena
// drawing every body where the recording puts it, the choice of strip rows, and the PNG data URIs.

#include "autotelic/view/report_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace autotelic;
using experiment::RecordedPose;
using experiment::RecordedStep;
using experiment::TrialRecord;
using experiment::TrialRecording;
using io::RunFolder;

namespace {

constexpr double kSvgRounding = 1e-3;  // coordinates are written with 3 decimals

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

// The mean of the corners in the points attribute of the first <polygon> of class `cls`, in SVG units.
std::pair<double, double> polygon_centre(const std::string& svg, const std::string& cls) {
  const std::size_t at = svg.find("<polygon class=\"" + cls + "\"");
  const std::size_t from = svg.find("points=\"", at) + 8;
  std::istringstream in(svg.substr(from, svg.find('"', from) - from));
  double sx = 0.0, sy = 0.0;
  int n = 0;
  for (std::string pt; in >> pt; ++n) {
    sx += std::stod(pt.substr(0, pt.find(',')));
    sy += std::stod(pt.substr(pt.find(',') + 1));
  }
  return {sx / n, sy / n};
}

// A recorded trial of `steps` steps of one leg, every body at the arena centre, the leg body in view and
// predicted at every step, its bearing from the heading given per step.
TrialRecording trial_with_bearings(const std::vector<double>& bearing_rad, int bodies, int leg_body) {
  TrialRecording tr;
  tr.trial = 1;
  tr.steps = tr.capacity = static_cast<int>(bearing_rad.size());
  tr.bodies = bodies;
  tr.leg_body = leg_body;
  tr.step.resize(tr.steps);
  tr.pose.resize(static_cast<std::size_t>(tr.steps) * bodies);
  for (int k = 0; k < tr.steps; ++k) {
    tr.step[k].flags = RecordedStep::kDecoyInView | RecordedStep::kHasPrediction | RecordedStep::kHasFeedback;
    tr.pose[static_cast<std::size_t>(k) * bodies + leg_body].bearing_rad = static_cast<float>(bearing_rad[k]);
  }
  return tr;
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

TEST(Arena, DrawsEveryBodyOfTheWorld) {
  experiment::Config c;
  c.world.bodies[1].enabled = true;  // the paper's stationary decoy
  sim::BodyParams crate;
  crate.name = "crate";
  crate.gray = 0.3f;
  crate.x_m = -1.0;
  c.world.bodies.push_back(crate);
  const std::string svg = view::arena_svg(c, nullptr, 0, "arena");
  EXPECT_EQ(count(svg, "data-body="), 3);
  EXPECT_EQ(count(svg, "class=\"decoy\""), 1);
  EXPECT_EQ(count(svg, "class=\"stationary-decoy\""), 2);  // the crate is stationary too
  EXPECT_EQ(count(svg, "data-body=\"crate\""), 1);
  EXPECT_EQ(count(svg, "class=\"robot\""), 1);
}

TEST(Arena, BodiesAreWhereTheRecordingPutsThem) {
  experiment::Config c;
  c.world.bodies[1].enabled = true;
  TrialRecording tr = trial_with_bearings({0.0, 0.0, 0.0}, 2, 0);
  tr.pose[2 * 2 + 0] = RecordedPose{1.25f, -0.5f, 0.0f, 0.0f, 1};  // step 2, the leg body
  tr.pose[2 * 2 + 1] = RecordedPose{-0.75f, 1.0f, 0.0f, 0.0f, 0};  // step 2, the stationary decoy
  const std::string svg = view::arena_svg(c, &tr, 2, "arena");
  const auto [dx, dy] = polygon_centre(svg, "decoy");
  EXPECT_NEAR(dx, 1.25, kSvgRounding);
  EXPECT_NEAR(dy, 0.5, kSvgRounding);  // SVG's y points south
  const auto [sx, sy] = polygon_centre(svg, "stationary-decoy");
  EXPECT_NEAR(sx, -0.75, kSvgRounding);
  EXPECT_NEAR(sy, -1.0, kSvgRounding);
}

TEST(Strips, StartWhereTheLegBodyIsClosestToTheCentreOfView) {
  const TrialRecording tr = trial_with_bearings({0.9, 0.8, 0.7, 0.1, 0.0, 0.1, 0.0, 0.6, 0.9, 0.9}, 1, 0);
  EXPECT_EQ(view::strip_start(tr), 3);  // steps 4-7 sum to 0.2, the least
}

TEST(Strips, StepsOutOfViewAreNotShownWhenBetterOnesExist) {
  TrialRecording tr = trial_with_bearings({0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5, 0.5}, 1, 0);
  tr.step[1].flags = 0;  // the leg body out of view at step 2
  EXPECT_EQ(view::strip_start(tr), 2);
}

TEST(Strips, PhasesFollowThePaper) {
  EXPECT_STREQ(view::phase_of(35), "early phase");
  EXPECT_STREQ(view::phase_of(36), "middle phase");
  EXPECT_STREQ(view::phase_of(60), "middle phase");
  EXPECT_STREQ(view::phase_of(61), "late phase");
}

TEST(Png, Base64OfTheRfc4648Vectors) {
  EXPECT_EQ(view::base64(""), "");
  EXPECT_EQ(view::base64("f"), "Zg==");
  EXPECT_EQ(view::base64("fo"), "Zm8=");
  EXPECT_EQ(view::base64("foo"), "Zm9v");
  EXPECT_EQ(view::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(view::base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(Png, DataUriHoldsAPng) {
  const std::vector<unsigned char> rgb(2 * 3 * 3, 128);
  const std::string uri = view::png_data_uri(rgb, 2, 3);
  // "iVBORw0KGgo" is base64 of the PNG signature 89 50 4E 47 0D 0A 1A 0A.
  EXPECT_EQ(uri.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u) << uri;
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
