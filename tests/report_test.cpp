// `autotelic report`: the charts it draws (parsed back from the SVG text), its grouping, the file it writes,
// and what it says about bad run folders.

#include "autotelic/view/report.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "autotelic/io/agent_run.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/view/svg.hpp"
#include "test_support.hpp"

using namespace autotelic::io;
using namespace autotelic::view;
using autotelic::experiment::TrialRecord;
namespace fs = std::filesystem;

using autotelic::testing_support::data;
using autotelic::testing_support::Outcome;
using autotelic::testing_support::sh;
using autotelic::testing_support::slurp;

namespace {

constexpr int kSeeds = 3;
constexpr int kTrials = 12;

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("report-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs made once for the whole file: three seeds of a learner and one hand-coded run.
struct Runs {
  fs::path root, learner, handcoded;
};

const Runs& runs() {
  static const Runs r = [] {
    Runs out;
    out.root = scratch("runs-" + std::to_string(getpid()));  // ctest runs each test in its own process
    out.learner = out.root / "learner";
    out.handcoded = out.root / "hand";
    const Outcome a = sh("run " + data("tiny_learner.toml") + " --seeds 1-" + std::to_string(kSeeds) +
                         " --trials " + std::to_string(kTrials) + " --out " + out.learner.string());
    EXPECT_EQ(a.code, 0) << a.output;
    const Outcome b = sh("run " + data("tiny_handcoded.toml") + " --out " + out.handcoded.string());
    EXPECT_EQ(b.code, 0) << b.output;
    return out;
  }();
  return r;
}

std::vector<RunFolder> read_all(const std::vector<std::string>& args) {
  std::vector<std::string> dirs;
  EXPECT_EQ(find_run_folders(args, dirs), "");
  std::vector<RunFolder> out(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) EXPECT_EQ(read_run_folder(dirs[i], out[i]), "") << dirs[i];
  return out;
}

// The <svg> element with id `id` in `html`, "" when there is none.
std::string svg_with_id(const std::string& html, const std::string& id) {
  const std::size_t at = html.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t from = html.rfind("<svg", at);
  const std::size_t to = html.find("</svg>", at);
  return html.substr(from, to - from);
}

int count(const std::string& s, const std::string& part) {
  int n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

// The numbers of the tick labels of class `cls`, in order.
std::vector<double> ticks(const std::string& svg, const std::string& cls) {
  std::vector<double> out;
  const std::string mark = "class=\"" + cls + "\"";
  for (std::size_t at = svg.find(mark); at != std::string::npos; at = svg.find(mark, at + 1)) {
    const std::size_t from = svg.find('>', at) + 1;
    out.push_back(std::stod(svg.substr(from, svg.find('<', from) - from)));
  }
  return out;
}

}  // namespace

TEST(Report, SeedFolderCountsAsAllItsSeeds) {
  std::vector<std::string> dirs;
  ASSERT_EQ(find_run_folders({runs().learner.string(), runs().handcoded.string()}, dirs), "");
  ASSERT_EQ(dirs.size(), static_cast<std::size_t>(kSeeds) + 1);
  EXPECT_TRUE(contains(dirs[0], "seed-1"));
  EXPECT_TRUE(contains(dirs[2], "seed-3"));
  EXPECT_EQ(dirs[3], runs().handcoded.string());
}

TEST(Report, ScoreChartHoldsOneLinePerSeedWithMedianAndBand) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  const std::string fig3 = svg_with_id(html, "fig3-g1");
  ASSERT_FALSE(fig3.empty());
  EXPECT_EQ(count(fig3, "class=\"seed-line\""), kSeeds);
  EXPECT_EQ(count(fig3, "class=\"median-line\""), 1);
  EXPECT_EQ(count(fig3, "class=\"iqr-band\""), 1);
  const std::string tss = svg_with_id(html, "fig7-tss-g1");
  EXPECT_EQ(count(tss, "class=\"seed-line\""), kSeeds);
}

TEST(Report, AxesSpanTheData) {
  const std::vector<RunFolder> folders = read_all({runs().learner.string()});
  const std::string html = report_html(folders);
  double tss_lo = INFINITY, tss_hi = -INFINITY, score_lo = INFINITY, score_hi = -INFINITY;
  for (const RunFolder& f : folders) {
    for (const TrialRecord& t : f.trials) {
      tss_lo = std::min(tss_lo, t.tss);
      tss_hi = std::max(tss_hi, t.tss);
      score_lo = std::min(score_lo, t.score);
      score_hi = std::max(score_hi, t.score);
    }
  }
  for (const char* id : {"fig3-g1", "fig7-tss-g1"}) {
    const std::string chart = svg_with_id(html, id);
    const std::vector<double> x = ticks(chart, "tick-x"), y = ticks(chart, "tick-y");
    ASSERT_GE(x.size(), 2u) << id;
    ASSERT_GE(y.size(), 2u) << id;
    EXPECT_LE(x.front(), 1.0) << id;
    EXPECT_GE(x.back(), kTrials) << id;
    EXPECT_TRUE(std::is_sorted(x.begin(), x.end())) << id;
    EXPECT_TRUE(std::is_sorted(y.begin(), y.end())) << id;
    const bool is_tss = std::string(id).find("tss") != std::string::npos;
    EXPECT_LE(y.front(), is_tss ? tss_lo : score_lo) << id;
    EXPECT_GE(y.back(), is_tss ? tss_hi : score_hi) << id;
    // A tight axis: the data fill more than a third of it.
    EXPECT_GT((is_tss ? tss_hi - tss_lo : 1.0) / (y.back() - y.front()), 0.33) << id;
  }
}

TEST(Report, HandcodedLevelIsDrawnOnlyWhenAHandcodedRunIsGiven) {
  const std::string alone = report_html(read_all({runs().learner.string()}));
  EXPECT_EQ(count(svg_with_id(alone, "fig3-g1"), "class=\"level-line\""), 0);
  const std::string both = report_html(read_all({runs().learner.string(), runs().handcoded.string()}));
  EXPECT_EQ(count(svg_with_id(both, "fig3-g1"), "class=\"level-line\""), 1);
  EXPECT_TRUE(contains(both, "hand-coded tracker"));
}

TEST(Report, RunsAreGroupedByTheirConfigButForTheSeed) {
  const std::string html = report_html(read_all({runs().learner.string(), runs().handcoded.string()}));
  EXPECT_EQ(count(html, "<section class=\"experiment\""), 2);
  EXPECT_TRUE(contains(html, "id=\"exp-learner\""));
  EXPECT_TRUE(contains(html, "id=\"exp-hand\""));
  EXPECT_EQ(count(svg_with_id(html, "fig3-g2"), "class=\"seed-line\""), 1);  // the hand-coded run alone
}

TEST(Report, HasEveryFigureAndTheRecordedSteps) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  for (const char* id :
       {"fig3-g1", "fig7-tss-g1", "fig7-rmix-g1", "fig7-tau-g1", "fig2-g1", "overview-score"}) {
    EXPECT_TRUE(contains(html, "id=\"" + std::string(id) + "\"")) << id;
  }
  EXPECT_TRUE(contains(html, "class=\"decoy-path\""));
  EXPECT_TRUE(contains(html, "class=\"fov\""));
  // first, mid and last of 12 trials, each a strip of four steps with three images a row.
  for (int t : {1, 6, 12}) EXPECT_TRUE(contains(html, "id=\"strip-g1-t" + std::to_string(t) + "\"")) << t;
  EXPECT_EQ(count(html, "<img "), 3 * 4 * 3);
}

TEST(Report, IsSelfContained) {
  const std::string html = report_html(read_all({runs().learner.string(), runs().handcoded.string()}));
  EXPECT_FALSE(contains(html, "src=\"http"));
  EXPECT_FALSE(contains(html, "href=\"http"));
  EXPECT_FALSE(contains(html, "<script"));
  EXPECT_FALSE(contains(html, "@import"));
  EXPECT_EQ(count(html, "url("), count(html, "url(#"));  // only the page's own clip paths
  EXPECT_GT(count(html, "<img "), 0);
  EXPECT_EQ(count(html, "<img "), count(html, "src=\"data:image/png;base64,"));
}

TEST(Report, LongRunsAreAveragedDownToAFewHundredPointsPerLine) {
  RunFolder r;
  r.dir = "synthetic/seed-1";
  r.config.run.trials = 2000;
  r.config.record.trials.text = "";
  for (int t = 1; t <= 2000; ++t) {
    TrialRecord rec;
    rec.trial = t;
    rec.steps = 360;
    rec.score = 0.5 + 0.4 * std::sin(t * 0.01);
    rec.tss = 1.0 / t;
    rec.reward_pos = 100;
    rec.reward_neg = 200;
    rec.reward_zero = 60;
    r.trials.push_back(rec);
  }
  std::vector<RunFolder> two(2, r);
  two[1].config.run.seed = 2;
  const std::string fig5 = svg_with_id(report_html(two), "fig5-g1");
  ASSERT_EQ(count(fig5, "class=\"seed-line\""), 2);
  const std::size_t from = fig5.find("class=\"seed-line\"");
  const std::string first_line = fig5.substr(from, fig5.find("</path>", from) - from);
  EXPECT_LE(count(first_line, "L") + 1, 400);
  EXPECT_GE(count(first_line, "L") + 1, 200);
  EXPECT_GE(ticks(fig5, "tick-x").back(), 2000.0);
}

// A synthetic run of `trials` trials at `score`, seed `seed`, in folder `dir`.
RunFolder synthetic_run(const std::string& dir, std::uint64_t seed, int trials, double score) {
  RunFolder r;
  r.dir = dir;
  r.config.run.seed = seed;
  r.config.run.trials = trials;
  r.config.record.trials.text = "";
  for (int t = 1; t <= trials; ++t) {
    TrialRecord rec;
    rec.trial = t;
    rec.steps = 360;
    rec.score = score;
    rec.tss = 0.5;
    r.trials.push_back(rec);
  }
  return r;
}

// The text of every <td> of the row of the overview table that links to experiment `name`.
std::string overview_row(const std::string& html, const std::string& name) {
  const std::size_t table = html.find("<table class=\"overview\"");
  const std::size_t at = html.find("href=\"#exp-" + name + "\"", table);
  if (table == std::string::npos || at == std::string::npos) return "";
  const std::size_t from = html.rfind("<tr>", at);
  return html.substr(from, html.find("</tr>", at) - from);
}

TEST(Report, MA5IsSpelledOutBesideTheTablesThatUseIt) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  ASSERT_TRUE(contains(html, "MA5"));
  // Under the overview and under the experiment's table of runs.
  EXPECT_EQ(count(html, "MA5: the mean score over 5 consecutive trials"), 2);
}

TEST(Report, ALearnersScoreCaptionSaysThePapersScoreDeclinesToo) {
  const std::string html = report_html(read_all({runs().learner.string(), runs().handcoded.string()}));
  const std::string decline = "about 0.87 at trial 44, then declining over the 2000 trials";
  const std::size_t learner = html.find("id=\"exp-learner\""), hand = html.find("id=\"exp-hand\"");
  ASSERT_NE(learner, std::string::npos);
  ASSERT_NE(hand, std::string::npos);
  ASSERT_LT(learner, hand);
  EXPECT_EQ(count(html.substr(learner, hand - learner), decline), 1);
  EXPECT_EQ(count(html.substr(hand), decline), 0);  // the tracker does not learn: nothing declines
}

TEST(Report, OverviewNamesExperimentsByTheKeysInWhichTheyDiffer) {
  std::vector<RunFolder> folders = {synthetic_run("sweep/points/p000/seed-1", 1, 10, 0.6),
                                    synthetic_run("sweep/points/p001/seed-1", 1, 10, 0.6)};
  folders[0].config.signal.centroid.error_threshold = 0.2;
  folders[1].config.signal.centroid.error_threshold = 0.3;
  const std::string html = report_html(folders);
  const std::string p0 = overview_row(html, "p000"), p1 = overview_row(html, "p001");
  ASSERT_FALSE(p0.empty()) << html.substr(0, 4000);
  EXPECT_TRUE(contains(p0, "signal.error_threshold = 0.2")) << p0;
  EXPECT_TRUE(contains(p1, "signal.error_threshold = 0.3")) << p1;
  // Nothing else differs: the label names that key alone.
  EXPECT_EQ(count(p0, " = "), 1) << p0;
}

TEST(Report, OneExperimentAloneHasNoDifferingKeysColumn) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  EXPECT_FALSE(contains(html, "differs from the others in"));
}

TEST(Svg, LegendEntriesWrapInsideTheChart) {
  svg::Chart c;
  c.id = "many";
  for (int k = 0; k < 12; ++k)
    c.legend.push_back({"p00" + std::to_string(k) + " (2 seeds)", "#123", false, "", 2.0});
  const std::string out = svg::render(c);
  // Every entry's text starts and, at a generous 6.6 px a character, ends inside the <svg>.
  int entries = 0;
  const std::string mark = "class=\"legend\" x=\"";
  for (std::size_t at = out.find(mark); at != std::string::npos; at = out.find(mark, at + 1)) {
    const double x = std::stod(out.substr(at + mark.size()));
    const std::size_t from = out.find('>', at) + 1;
    const std::string text = out.substr(from, out.find('<', from) - from);
    EXPECT_LE(x + 6.6 * static_cast<double>(text.size()), c.width_px) << text;
    ++entries;
  }
  EXPECT_EQ(entries, 12);
  // The rows past the first make the chart taller, so the plot keeps its height.
  EXPECT_FALSE(contains(out, "height=\"300\""));
  svg::Chart one = c;
  one.legend.resize(2);
  EXPECT_TRUE(contains(svg::render(one), "height=\"300\""));
}

TEST(Svg, ALegendEntryLongerThanARowIsSqueezedNotCut) {
  svg::Chart c;
  c.id = "long";
  c.legend.push_back({std::string(200, 'x'), "#123", false, "", 2.0});
  const std::string out = svg::render(c);
  EXPECT_TRUE(contains(out, "lengthAdjust=\"spacingAndGlyphs\""));
  EXPECT_TRUE(contains(out, std::string(200, 'x')));
}

TEST(Svg, NiceTicksCoverTheirRangeAtAnEvenStep) {
  const std::pair<double, double> cases[] = {{1, 150},    {1, 2000}, {0, 1}, {0.013, 0.87},
                                             {-180, 180}, {5, 5},    {1, 2}};
  for (const auto& [lo, hi] : cases) {
    const std::vector<double> t = svg::nice_ticks(lo, hi, 6);
    ASSERT_GE(t.size(), 2u) << lo << " " << hi;
    EXPECT_LE(t.front(), lo);
    EXPECT_GE(t.back(), hi);
    EXPECT_LE(t.size(), 14u);
    for (std::size_t i = 2; i < t.size(); ++i)
      EXPECT_NEAR(t[i] - t[i - 1], t[1] - t[0], 1e-9 * (t[1] - t[0]));
  }
  EXPECT_EQ(svg::nice_ticks(1, 150, 6).back(), 150.0);
  EXPECT_EQ(svg::tick_label(0.25), "0.25");
  EXPECT_EQ(svg::tick_label(1500), "1500");
  EXPECT_EQ(svg::escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
}

TEST(ReportInput, TruncatedRowNamesFileLineAndFieldCount) {
  std::vector<TrialRecord> t;
  const std::string header = std::string(kTrialsCsvHeader) + "\n";
  const std::string e =
      parse_trials_csv(header + "1,360,0.5,0.5,0.5,1.0,1,2,3,50\n2,360,0.5\n", "x/trials.csv", t);
  EXPECT_TRUE(contains(e, "x/trials.csv:3:")) << e;
  EXPECT_TRUE(contains(e, "expected 10 fields, got 3")) << e;
}

TEST(ReportInput, NonNumericFieldNamesItsColumn) {
  std::vector<TrialRecord> t;
  const std::string header = std::string(kTrialsCsvHeader) + "\n";
  const std::string e = parse_trials_csv(header + "1,360,abc,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t);
  EXPECT_TRUE(contains(e, "trials.csv:2:")) << e;
  EXPECT_TRUE(contains(e, "score")) << e;
  EXPECT_TRUE(contains(e, "abc")) << e;
  EXPECT_NE(parse_trials_csv("trial,steps\n", "trials.csv", t), "");
  EXPECT_NE(parse_trials_csv(header + "2,360,0.5,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t),
            "");  // not trial 1
  EXPECT_EQ(parse_trials_csv(header + "1,360,0.5,0.5,0.5,,1,2,3,50\n", "trials.csv", t),
            "");  // tss may be empty
  EXPECT_TRUE(std::isnan(t.at(0).tss));
}

TEST(ReportInput, MalformedSummaryNamesItsLine) {
  std::vector<std::pair<std::string, std::string>> out;
  EXPECT_EQ(parse_summary_json("{\n  \"seed\": 3,\n  \"signal\": \"x\"\n}\n", "s.json", out), "");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].second, "3");
  const std::string e = parse_summary_json("{\n  \"seed\": 3,\n  \"signal\": \n", "s.json", out);
  EXPECT_TRUE(contains(e, "s.json:")) << e;
}

// Bad input to the command: exit 2, a message naming the file, and no report, whole or partial.
class ReportCli : public testing::Test {
 protected:
  fs::path work_ = scratch(testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path out_ = work_ / "out" / "report.html";

  fs::path copy_of_a_run() {
    const fs::path d = work_ / "run";
    fs::copy(runs().learner / "seed-1", d, fs::copy_options::recursive);
    return d;
  }
  void expect_refused(const std::string& args, const std::string& message) {
    const Outcome o = sh("report " + args + " --out " + out_.string());
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_TRUE(contains(o.output, message)) << o.output;
    EXPECT_FALSE(fs::exists(out_));
    if (fs::exists(out_.parent_path())) {
      EXPECT_TRUE(fs::is_empty(out_.parent_path()));
    }
  }
};

TEST_F(ReportCli, WritesOneFileForSeveralExperiments) {
  const Outcome o =
      sh("report " + runs().learner.string() + " " + runs().handcoded.string() + " --out " + out_.string());
  ASSERT_EQ(o.code, 0) << o.output;
  const std::string html = slurp(out_);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(contains(html, "</html>"));
  EXPECT_EQ(count(html, "<section class=\"experiment\""), 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(out_.parent_path()), fs::directory_iterator()), 1);
}

TEST_F(ReportCli, FolderThatIsNotARunIsRefused) {
  fs::create_directories(work_ / "empty");
  expect_refused((work_ / "empty").string(), "not a run folder");
  expect_refused((work_ / "nowhere").string(), "no such folder");
}

TEST_F(ReportCli, TruncatedTrialsCsvIsRefusedWithItsLine) {
  const fs::path run = copy_of_a_run();
  std::string csv = slurp(run / "trials.csv");
  csv.resize(csv.size() - 30);  // cuts the last row short
  spit(run / "trials.csv", csv);
  expect_refused(run.string(), (run / "trials.csv").string() + ":" + std::to_string(kTrials + 1) + ":");
}

TEST_F(ReportCli, MissingRowsAreRefused) {
  const fs::path run = copy_of_a_run();
  std::string csv = slurp(run / "trials.csv");
  csv.resize(csv.rfind('\n', csv.size() - 2) + 1);  // drops the last row whole
  spit(run / "trials.csv", csv);
  expect_refused(run.string(), "run.trials = " + std::to_string(kTrials));
}

TEST_F(ReportCli, NonNumericFieldIsRefusedWithItsColumn) {
  const fs::path run = copy_of_a_run();
  std::string csv = slurp(run / "trials.csv");
  const std::size_t row2 = csv.find("\n2,") + 1;
  const std::size_t score = csv.find(',', csv.find(',', row2) + 1) + 1;
  csv.replace(score, csv.find(',', score) - score, "oops");
  spit(run / "trials.csv", csv);
  expect_refused(run.string(), "trials.csv:3: column score: expected a number, got \"oops\"");
}

TEST_F(ReportCli, MissingRecordingIsRefusedNamingTheConfigLine) {
  const fs::path run = copy_of_a_run();
  fs::remove(run / "recording.bin");
  expect_refused(run.string(), (run / "recording.bin").string() + ": missing");
  expect_refused(run.string(), (run / "config.toml").string() + ":");
  expect_refused(run.string(), "record.trials");
}

TEST_F(ReportCli, CorruptRecordingIsRefused) {
  const fs::path run = copy_of_a_run();
  std::string bytes = slurp(run / "recording.bin");
  bytes[bytes.size() / 2] ^= 0x10;
  spit(run / "recording.bin", bytes);
  expect_refused(run.string(), "recording.bin: checksum mismatch");
}

TEST_F(ReportCli, ExistingReportIsLeftAloneOnBadInput) {
  fs::create_directories(out_.parent_path());
  spit(out_, "old report");
  fs::create_directories(work_ / "empty");
  const Outcome o = sh("report " + (work_ / "empty").string() + " --out " + out_.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(slurp(out_), "old report");
}

namespace {

// A learner run of tiny_learner.toml with the camera and the sonar ring (docs/how-to/senses.md) in `dir`.
void run_with_sonar(const fs::path& dir) {
  const Outcome o = sh("run " + data("tiny_learner.toml") + " --set 'senses=[\"camera\", \"sonar\"]' --out " +
                       dir.string());
  ASSERT_EQ(o.code, 0) << o.output;
}

}  // namespace

TEST(Report, StripsOfACameraAndSonarRunShowTheSonarRingBesideTheCamera) {
  const fs::path d = scratch("sonar-" + std::to_string(getpid()));
  run_with_sonar(d / "run");
  const std::string html = report_html(read_all({(d / "run").string()}));
  // S, P and E of every strip row hold both banks: 40 + 1 + 6 cells of 6 pixels across.
  EXPECT_TRUE(contains(html, "alt=\"senses (camera, sonar), trial 1 step"));
  EXPECT_TRUE(contains(html, "alt=\"prediction (camera, sonar), trial 1 step"));
  EXPECT_TRUE(contains(html, "alt=\"error map (camera, sonar), trial 1 step"));
  EXPECT_EQ(count(html, "<img class=\"px\" width=\"282\" height=\"60\""), count(html, "<img "));
  EXPECT_GT(count(html, "<img "), 0);
  EXPECT_TRUE(contains(html, "The sonar is a ring of its 16 cells around the robot"));
  fs::remove_all(d);
}

TEST(ReportInput, ARecordingOfOtherBanksThanTheConfigsIsRefusedNamingBoth) {
  const fs::path d = scratch("banks-" + std::to_string(getpid()));
  run_with_sonar(d / "sonar");
  const Outcome o = sh("run " + data("tiny_learner.toml") + " --out " + (d / "camera").string());
  ASSERT_EQ(o.code, 0) << o.output;
  fs::copy_file(d / "camera" / "recording.bin", d / "sonar" / "recording.bin",
                fs::copy_options::overwrite_existing);
  const ReportStatus st = write_report({(d / "sonar").string()}, (d / "report.html").string());
  EXPECT_TRUE(contains(st.error, (d / "sonar" / "recording.bin").string())) << st.error;
  EXPECT_TRUE(contains(st.error, "the recorded banks are the camera alone")) << st.error;
  EXPECT_TRUE(contains(st.error, "the config's are camera 40x10 (predicted), sonar 16x1 (predicted)"))
      << st.error;
  EXPECT_FALSE(fs::exists(d / "report.html"));
  fs::remove_all(d);
}

namespace {

// Two seeds of configs/homeostasis.toml (a mobile robot with drives and food, no leg body), short trials,
// in `dir`.
void run_homeostasis(const fs::path& dir) {
  const Outcome o =
      sh("run " + std::string(AUTOTELIC_CONFIGS) +
         "/homeostasis.toml --seeds 1-2 --trials 6 --set run.trial_steps=120 --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.output;
}

// The points of the first polyline of class `cls` in `svg`, as (x, y) pairs.
std::vector<std::pair<double, double>> polyline_points(const std::string& svg, const std::string& cls) {
  std::vector<std::pair<double, double>> out;
  const std::size_t at = svg.find("<polyline class=\"" + cls + "\"");
  if (at == std::string::npos) return out;
  const std::size_t from = svg.find("points=\"", at) + 8;
  std::istringstream in(svg.substr(from, svg.find('"', from) - from));
  double x = 0, y = 0;
  char comma = 0;
  while (in >> x >> comma >> y) out.emplace_back(x, y);
  return out;
}

}  // namespace

TEST(Report, AHomeostasisRunHasTheRobotsPathAndTheDrivesPerTrial) {
  const fs::path d = scratch("homeostasis-" + std::to_string(getpid()));
  run_homeostasis(d / "runs");
  const std::string html = report_html(read_all({(d / "runs").string()}));
  const std::string fig2 = svg_with_id(html, "fig2-g1");
  ASSERT_FALSE(fig2.empty());
  const auto path = polyline_points(fig2, "robot-path");
  ASSERT_GT(path.size(), 100u);
  // The robot drove: its path is not one point, and it is drawn where the path has it.
  bool moved = false;
  for (const auto& [x, y] : path) moved |= std::hypot(x - path[0].first, y - path[0].second) > 0.02;
  EXPECT_TRUE(moved);
  const std::string robot_mark = "<polygon class=\"robot\" data-x=\"";
  const std::size_t robot = fig2.find(robot_mark);
  ASSERT_NE(robot, std::string::npos);
  const double robot_x = std::stod(fig2.substr(robot + robot_mark.size()));
  EXPECT_NE(robot_x, 0.0);
  EXPECT_TRUE(std::any_of(path.begin(), path.end(), [&](const auto& p) { return p.first == robot_x; }))
      << robot_x;
  EXPECT_TRUE(contains(fig2, "class=\"food-place\""));
  EXPECT_FALSE(contains(fig2, "class=\"decoy-path\""));  // no leg body
  for (const char* id : {"drives-g1-energy-mean", "drives-g1-energy-min", "drives-g1-starving",
                         "drives-g1-meals", "drives-g1-bumps"}) {
    const std::string chart = svg_with_id(html, id);
    EXPECT_FALSE(chart.empty()) << id;
    // Two seeds: a line each and their median.
    EXPECT_EQ(count(chart, "class=\"seed-line\""), 2) << id;
    EXPECT_EQ(count(chart, "class=\"median-line\""), 1) << id;
  }
  for (const char* bad : {"\"nan", "nan\"", ">nan", "nan<", " nan "})
    EXPECT_FALSE(contains(html, bad)) << bad;
  fs::remove_all(d);
}

TEST(Report, APaperRunHasNeitherTheRobotsPathNorTheDrives) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  EXPECT_FALSE(contains(html, "class=\"robot-path\""));
  EXPECT_FALSE(contains(html, "class=\"food-place\""));
  EXPECT_FALSE(contains(html, "id=\"drives-g1"));
  EXPECT_FALSE(contains(html, "Drives per trial"));
}

TEST(Report, AWorldWithoutALegBodyHasNoScoreSection) {
  const fs::path d = scratch("no-legs-" + std::to_string(getpid()));
  run_homeostasis(d / "runs");
  const std::vector<RunFolder> folders = read_all({(d / "runs").string()});
  const std::string html = report_html(folders);
  EXPECT_TRUE(contains(html, "No score (Figures 3 and 5): this world has no leg body"));
  EXPECT_TRUE(svg_with_id(html, "fig3-g1").empty());
  EXPECT_FALSE(contains(html, "about 0.87 at trial 44"));  // the paper's peak and decline: not this world's
  EXPECT_FALSE(contains(html, "0 of 2</td>"));             // no "MA5 reaches 0.80: 0 of 2"
  EXPECT_TRUE(contains(html, "no leg body: no score"));
  EXPECT_TRUE(svg_with_id(html, "overview-score").empty());  // no line to draw
  EXPECT_FALSE(contains(html, "the run whose mean score is the median"));
  // No MA5 either: --ma5 gives no peak and no first pass.
  EXPECT_EQ(moving_average_csv(folders), "run,trials,peak_ma5,peak_trial,first_ma5_080\n" + folders[0].dir +
                                             ",6,,0,0\n" + folders[1].dir + ",6,,0,0\n");
  // Its summary.json has no score either: null, not 0.
  for (const RunFolder& r : folders) {
    for (const auto& [k, v] : r.summary) {
      if (k.find("score") != std::string::npos || k == "best_trial") {
        EXPECT_EQ(v, "null") << k;
      }
    }
  }
  fs::remove_all(d);
}

TEST(Report, OverviewChartNamesItsLinesByTheKeysInWhichTheyDiffer) {
  std::vector<RunFolder> folders = {synthetic_run("sweep/points/p000/seed-1", 1, 10, 0.6),
                                    synthetic_run("sweep/points/p001/seed-1", 1, 10, 0.6)};
  folders[0].config.signal.centroid.error_threshold = 0.2;
  folders[1].config.signal.centroid.error_threshold = 0.3;
  const std::string chart = svg_with_id(report_html(folders), "overview-score");
  ASSERT_FALSE(chart.empty());
  EXPECT_TRUE(contains(chart, "signal.error_threshold = 0.2 (1 seeds)")) << chart;
  EXPECT_TRUE(contains(chart, "signal.error_threshold = 0.3 (1 seeds)")) << chart;
  EXPECT_FALSE(contains(chart, "p000")) << chart;
}

TEST(Report, Ma5CsvGivesThePeakAndFirstPassOfFullWindows) {
  // Trial 1 alone is 0.9; no full window reaches 0.80 before trial 9 (trials 5-9 all 0.9).
  RunFolder r = synthetic_run("x/seed-1", 1, 10, 0.1);
  r.trials[0].score = 0.9;
  for (int i = 4; i < 10; ++i) r.trials[i].score = 0.9;
  EXPECT_EQ(moving_average_csv({r}), "run,trials,peak_ma5,peak_trial,first_ma5_080\nx/seed-1,10,0.9,9,9\n");
  RunFolder shorter = synthetic_run("a,b", 1, 3, 1.0);
  EXPECT_EQ(moving_average_csv({shorter}), "run,trials,peak_ma5,peak_trial,first_ma5_080\n\"a,b\",3,,0,0\n");
}

TEST_F(ReportCli, Ma5PrintsCsvAndWritesNoFile) {
  const fs::path d = scratch("ma5-" + std::to_string(getpid()));
  const Outcome o = sh("report " + runs().learner.string() + " --ma5");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.output.rfind("run,trials,peak_ma5,peak_trial,first_ma5_080\n", 0), 0u) << o.output;
  EXPECT_EQ(count(o.output, "\n"), 1 + kSeeds) << o.output;
  EXPECT_FALSE(fs::exists(runs().learner / "report.html"));
  const Outcome bad = sh("report " + runs().learner.string() + " --ma5 --out " + (d / "r.html").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.output, "--ma5 prints CSV and writes no file")) << bad.output;
  EXPECT_FALSE(fs::exists(d / "r.html"));
  const Outcome missing = sh("report " + (d / "nowhere").string() + " --ma5");
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.output, "no such folder")) << missing.output;
  fs::remove_all(d);
}

TEST(Report, ConfigTableNamesKeysAsAutotelicKeysDoes) {
  const std::vector<RunFolder> folders = read_all({runs().learner.string()});
  const std::string html = report_html(folders);
  const std::size_t table = html.find("<table class=\"config\">");
  ASSERT_NE(table, std::string::npos);
  const std::string config = html.substr(table, html.find("</table>", table) - table);
  for (const auto& [key, value] : autotelic::experiment::key_values(folders.front().config))
    EXPECT_TRUE(contains(config, "<td class=\"k\">" + key + "</td>")) << key;
  EXPECT_TRUE(contains(config, "<td class=\"k\">body.decoy.gray</td>"));
  EXPECT_TRUE(contains(config, "<td class=\"k\">senses</td>"));
  EXPECT_FALSE(contains(config, "[body]"));
  EXPECT_FALSE(contains(config, "<td class=\"k\">.senses</td>"));
  // The seeds of the experiment stand in run.seed's row, and each body key has its meaning.
  EXPECT_TRUE(contains(config, "<td class=\"k\">run.seed</td><td class=\"k\">1, 2, 3</td>"));
  const std::size_t gray = config.find("<td class=\"k\">body.decoy.gray</td>");
  const std::size_t doc = config.find("<td class=\"doc\">", gray);
  EXPECT_NE(config.substr(doc + 16, 5), "</td>");
}

namespace {

// Two seeds of a synthetic PPO run: an update ended in every third trial only.
std::vector<RunFolder> ppo_runs() {
  std::vector<RunFolder> runs = {synthetic_run("ppo/seed-1", 1, 12, 0.6),
                                 synthetic_run("ppo/seed-2", 2, 12, 0.6)};
  for (RunFolder& r : runs) {
    for (TrialRecord& t : r.trials) {
      t.has_ppo = true;
      t.ppo_value_mean = 0.1 * t.trial;
      if (t.trial % 3 != 0) continue;
      t.ppo_approx_kl = 0.01;
      t.ppo_clip_fraction = 0.2;
      t.ppo_entropy = 5.0 - 0.1 * t.trial;
    }
  }
  return runs;
}

}  // namespace

TEST(Report, APpoRunHasItsFourMeasuresPerTrial) {
  const std::string html = report_html(ppo_runs());
  EXPECT_TRUE(contains(html, "PPO per trial"));
  for (const char* id : {"ppo-g1-value", "ppo-g1-approx-kl", "ppo-g1-clip-fraction", "ppo-g1-entropy"}) {
    const std::string chart = svg_with_id(html, id);
    EXPECT_FALSE(chart.empty()) << id;
    EXPECT_EQ(count(chart, "class=\"seed-line\""), 2) << id;
    EXPECT_EQ(count(chart, "class=\"median-line\""), 1) << id;
  }
  // The trials without an update are skipped: the entropy's line runs through trials 3, 6, 9 and 12 unbroken.
  const std::string entropy = svg_with_id(html, "ppo-g1-entropy");
  const std::size_t line = entropy.find("class=\"median-line\"");
  const std::size_t d = entropy.find(" d=\"", line) + 4;
  const std::string path = entropy.substr(d, entropy.find('"', d) - d);
  EXPECT_EQ(count(path, "M"), 1) << path;
  EXPECT_EQ(count(path, "L"), 3) << path;
  for (const char* bad : {"\"nan", "nan\"", ">nan", "nan<", " nan "})
    EXPECT_FALSE(contains(html, bad)) << bad;
}

TEST(Report, ARunWithoutPpoColumnsHasNoPpoFigure) {
  const std::string html = report_html(read_all({runs().learner.string()}));
  EXPECT_FALSE(contains(html, "PPO per trial"));
  EXPECT_FALSE(contains(html, "id=\"ppo-g1"));
}

TEST(Report, AnAgentRunIsItsOwnExperimentBesideACppRunOfTheSameConfig) {
  // The learner's seed-1 rows as an agent's episodes, in a folder of an agent written elsewhere.
  RunFolder learner;
  ASSERT_EQ(read_run_folder((runs().learner / "seed-1").string(), learner), "");
  const fs::path dir = scratch("agent-" + std::to_string(getpid())) / "ppo";
  AgentRunWriter w;
  ASSERT_EQ(w.open(dir.string(), learner.config,
                   {"ppo_arena.py", "score", "none", 2, {"loss"}, {{"learning_rate", "0.0025"}}}),
            "");
  const double loss[] = {0.5};
  for (const TrialRecord& r : learner.trials) ASSERT_EQ(w.append(r, r.trial % 2, 100 * r.trial, loss), "");
  ASSERT_EQ(w.close(), "");
  const std::string html = report_html(read_all({runs().learner.string(), dir.string()}));
  EXPECT_EQ(count(html, "<section class=\"experiment\""), 2);
  EXPECT_TRUE(contains(html, "agent ppo_arena.py (written elsewhere; 2 envs per run), reward score"));
  EXPECT_TRUE(contains(html, "id=\"fig3-g2\""));
  EXPECT_TRUE(contains(html, "id=\"fig7-tss-g2\""));
  EXPECT_FALSE(contains(html, "id=\"fig7-rmix-g2\""));  // an agent has no r of the paper's
  EXPECT_TRUE(contains(html, "an agent run keeps none"));
  EXPECT_TRUE(contains(html, "Its settings: learning_rate = 0.0025."));
  EXPECT_EQ(count(svg_with_id(html, "fig3-g2"), "class=\"seed-line\""), 1);
}
