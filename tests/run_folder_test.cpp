// The run folder's own files (io/run_folder.hpp): trials.csv and summary.json written and parsed back, the
// messages for bad ones, and a folder found and read whole.

#include "autotelic/io/run_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/core/version.hpp"

using namespace autotelic;
using experiment::TrialRecord;
namespace fs = std::filesystem;

namespace {

constexpr double kCsvTolerance = 0.5e-6;  // trials.csv keeps 6 decimals

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TrialRecord record(int trial, double score) {
  TrialRecord r;
  r.trial = trial;
  r.steps = 360;
  r.score = score;
  r.bearing_score = 0.75;
  r.visible = 0.25;
  r.tss = 1.5;
  r.reward_pos = 10;
  r.reward_neg = 20;
  r.reward_zero = 330;
  r.tau_mean = 50.0;
  return r;
}

// Random rows, as a run could write them: tss empty (NaN) in some.
std::vector<TrialRecord> random_trials(int n, core::Rng& rng) {
  std::vector<TrialRecord> out;
  for (int t = 1; t <= n; ++t) {
    TrialRecord r;
    r.trial = t;
    r.steps = 1 + static_cast<int>(rng.uniform() * 720);
    r.score = rng.uniform();
    r.bearing_score = rng.uniform();
    r.visible = rng.uniform();
    if (rng.uniform() < 0.8) r.tss = 40.0 * rng.uniform();
    r.reward_pos = static_cast<int>(rng.uniform() * 300);
    r.reward_neg = static_cast<int>(rng.uniform() * 300);
    r.reward_zero = static_cast<int>(rng.uniform() * 300);
    r.tau_mean = 100.0 * rng.uniform();
    out.push_back(r);
  }
  return out;
}

void expect_same_values(const TrialRecord& a, const TrialRecord& b, double tolerance) {
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.steps, b.steps) << a.trial;
  EXPECT_NEAR(a.score, b.score, tolerance) << a.trial;
  EXPECT_NEAR(a.bearing_score, b.bearing_score, tolerance) << a.trial;
  EXPECT_NEAR(a.visible, b.visible, tolerance) << a.trial;
  EXPECT_EQ(std::isnan(a.tss), std::isnan(b.tss)) << a.trial;
  if (!std::isnan(a.tss)) {
    EXPECT_NEAR(a.tss, b.tss, tolerance) << a.trial;
  }
  EXPECT_EQ(a.reward_pos, b.reward_pos) << a.trial;
  EXPECT_EQ(a.reward_neg, b.reward_neg) << a.trial;
  EXPECT_EQ(a.reward_zero, b.reward_zero) << a.trial;
  EXPECT_NEAR(a.tau_mean, b.tau_mean, tolerance) << a.trial;
}

// The column set of a run whose world holds `bodies`.
experiment::TrialColumnSet with_bodies(const std::vector<std::string>& bodies) {
  experiment::TrialColumnSet set;
  set.bodies = bodies;
  return set;
}

std::string header() { return std::string(io::kTrialsCsvHeader) + "\n"; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("run-folder-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A finished folder of `trials` trials, with no recording, written by the run folder's own writers.
void write_folder(const fs::path& dir, std::uint64_t seed, const std::vector<TrialRecord>& trials) {
  experiment::Config c;
  c.run.seed = seed;
  c.run.trials = static_cast<int>(trials.size());
  c.record.trials.text = "";
  fs::create_directories(dir);
  spit(dir / io::kConfigFile, experiment::to_toml(c));
  spit(dir / io::kTrialsFile, io::trials_csv(trials));
  spit(dir / io::kSummaryFile, io::summary_json(c, trials));
}

}  // namespace

TEST(TrialsCsv, RowsKeepTheirColumnsAndSixDecimals) {
  TrialRecord a = record(1, 0.5);
  TrialRecord b = record(2, 1.0 / 3.0);
  b.tss = std::nan("");
  EXPECT_EQ(io::trials_csv({a, b}),
            "trial,steps,score,bearing_score,visible,tss,reward_pos,reward_neg,reward_zero,tau_mean\n"
            "1,360,0.500000,0.750000,0.250000,1.500000,10,20,330,50.000000\n"
            "2,360,0.333333,0.750000,0.250000,,10,20,330,50.000000\n");
}

TEST(TrialsCsv, AppendedRowsAreTheWholeFilesRows) {
  core::Rng rng(3);
  const std::vector<TrialRecord> t = random_trials(20, rng);
  std::string out = header();
  io::append_trials_csv_rows(t, 0, out);
  EXPECT_EQ(out, io::trials_csv(t));
  std::string tail;
  io::append_trials_csv_rows(t, 15, tail);
  EXPECT_EQ(io::trials_csv(t).substr(io::trials_csv({t.begin(), t.begin() + 15}).size()), tail);
}

TEST(TrialsCsv, ParsesBackToTheSameRecords) {
  core::Rng rng(11);
  for (int n : {1, 2, 17, 300}) {
    const std::vector<TrialRecord> written = random_trials(n, rng);
    std::vector<TrialRecord> read;
    ASSERT_EQ(io::parse_trials_csv(io::trials_csv(written), "trials.csv", read), "") << n;
    ASSERT_EQ(read.size(), written.size());
    for (std::size_t i = 0; i < read.size(); ++i) expect_same_values(read[i], written[i], kCsvTolerance);
    // What was read back writes the same bytes again.
    EXPECT_EQ(io::trials_csv(read), io::trials_csv(written)) << n;
  }
}

TEST(TrialsCsv, LaterColumnsAndCrlfAreAccepted) {
  std::vector<TrialRecord> t;
  const std::string text =
      std::string(io::kTrialsCsvHeader) + ",extra\r\n1,360,0.5,0.5,0.5,1.0,1,2,3,50,9\r\n";
  ASSERT_EQ(io::parse_trials_csv(text, "trials.csv", t), "");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].reward_zero, 3);
  EXPECT_EQ(t[0].tau_mean, 50.0);
}

TEST(TrialsCsv, ShortRowNamesFileLineAndFieldCount) {
  std::vector<TrialRecord> t;
  const std::string e =
      io::parse_trials_csv(header() + "1,360,0.5,0.5,0.5,1.0,1,2,3,50\n2,360,0.5\n", "x/trials.csv", t);
  EXPECT_EQ(e, "x/trials.csv:3: expected 10 fields, got 3 (is the file truncated?)");
}

TEST(TrialsCsv, BadFieldNamesLineAndColumn) {
  std::vector<TrialRecord> t;
  EXPECT_EQ(io::parse_trials_csv(header() + "1,3.5,0.5,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t),
            "trials.csv:2: column steps: expected an integer, got \"3.5\"");
  EXPECT_EQ(io::parse_trials_csv(header() + "1,360,0.5,0.5,0.5,1.0,1,2,3,nan\n", "trials.csv", t),
            "trials.csv:2: column tau_mean: expected a number, got \"nan\"");
  EXPECT_EQ(io::parse_trials_csv(header() + "1,360,0.5,0.5,,1.0,1,2,3,50\n", "trials.csv", t),
            "trials.csv:2: column visible: expected a number, got \"\"");
}

TEST(TrialsCsv, TrialsOutOfOrderOrNegativeCountsNameTheirLine) {
  std::vector<TrialRecord> t;
  const std::string row1 = "1,360,0.5,0.5,0.5,1.0,1,2,3,50\n";
  EXPECT_EQ(io::parse_trials_csv(header() + row1 + "3,360,0.5,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t),
            "trials.csv:3: trial 3 where trial 2 was expected");
  EXPECT_TRUE(contains(io::parse_trials_csv(header() + "1,360,0.5,0.5,0.5,1.0,-1,2,3,50\n", "trials.csv", t),
                       "trials.csv:2: steps and reward counts must be non-negative"));
}

TEST(TrialsCsv, WrongHeaderOrEmptyFileIsLineOne) {
  std::vector<TrialRecord> t;
  EXPECT_TRUE(
      contains(io::parse_trials_csv("trial,steps\n", "trials.csv", t), "trials.csv:1: expected the header"));
  EXPECT_TRUE(contains(io::parse_trials_csv("", "trials.csv", t), "trials.csv:1: empty file"));
}

TEST(SummaryJson, ParsesBackToItsKeysInOrderAndItsValues) {
  experiment::Config c;
  c.run.seed = 42;
  std::vector<TrialRecord> t;
  for (int i = 1; i <= 12; ++i) t.push_back(record(i, i == 5 ? 0.9 : 0.1 * (i % 5)));
  std::vector<std::pair<std::string, std::string>> out;
  ASSERT_EQ(io::parse_summary_json(io::summary_json(c, t), "summary.json", out), "");
  const std::vector<std::string> keys = {"version",    "seed",       "controller",        "signal",
                                         "trials",     "mean_score", "mean_score_last10", "final_score",
                                         "best_score", "best_trial"};
  ASSERT_EQ(out.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(out[i].first, keys[i]);
  EXPECT_EQ(out[0].second, "\"" + std::string(kVersion) + "\"");
  EXPECT_EQ(out[1].second, "42");
  EXPECT_EQ(out[2].second, "\"" + c.run.controller + "\"");
  EXPECT_EQ(out[3].second, "\"" + c.learning.signal + "\"");
  EXPECT_EQ(out[4].second, "12");
  double all = 0.0, last10 = 0.0;
  for (int i = 0; i < 12; ++i) all += t[i].score;
  for (int i = 2; i < 12; ++i) last10 += t[i].score;
  EXPECT_NEAR(std::stod(out[5].second), all / 12, kCsvTolerance);
  EXPECT_NEAR(std::stod(out[6].second), last10 / 10, kCsvTolerance);
  EXPECT_NEAR(std::stod(out[7].second), t.back().score, kCsvTolerance);
  EXPECT_EQ(std::stod(out[8].second), 0.9);
  EXPECT_EQ(out[9].second, "5");
}

TEST(SummaryJson, AWorldWithoutALegBodyHasNullScores) {
  experiment::Config c;
  for (sim::BodyParams& b : c.world.bodies) b.carries_legs = false;
  std::vector<TrialRecord> t = {record(1, 0.0), record(2, 0.0)};
  std::vector<std::pair<std::string, std::string>> out;
  ASSERT_EQ(io::parse_summary_json(io::summary_json(c, t), "summary.json", out), "");
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out[4].second, "2");
  for (std::size_t i = 5; i < out.size(); ++i) EXPECT_EQ(out[i].second, "null") << out[i].first;
  // The same trials in the paper's world, with its decoy, are scored.
  c = experiment::Config{};
  ASSERT_EQ(io::parse_summary_json(io::summary_json(c, t), "summary.json", out), "");
  EXPECT_EQ(out[5].second, "0.0");
}

TEST(SummaryJson, ScoresAreRoundedToSixDecimals) {
  experiment::Config c;
  const std::string text = io::summary_json(c, {record(1, 1.0 / 3.0)});
  EXPECT_TRUE(contains(text, "\"mean_score\": 0.333333,\n")) << text;
  EXPECT_TRUE(contains(text, "{\n  \"version\": ")) << text;  // one key a line, indented by two
  EXPECT_EQ(text.back(), '\n');
}

TEST(SummaryJson, BrokenJsonNamesFileLineAndColumn) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::string truncated = io::parse_summary_json("{\n  \"seed\": 3,\n  \"signal\": ", "s.json", out);
  EXPECT_EQ(truncated.rfind("s.json:3:13: ", 0), 0u) << truncated;
  const std::string no_comma =
      io::parse_summary_json("{\n  \"seed\": 3\n  \"signal\": \"x\"\n}\n", "s.json", out);
  // The position is nlohmann's: the last byte it read, here the end of the unexpected "signal".
  EXPECT_EQ(no_comma.rfind("s.json:3:10: ", 0), 0u) << no_comma;
  EXPECT_EQ(io::parse_summary_json("\n[1, 2]\n", "s.json", out), "s.json:2:1: expected a JSON object");
}

TEST(RunFolder, SeedFoldersAreFoundInTheOrderOfTheirNumber) {
  const fs::path root = scratch("seeds");
  for (int seed : {10, 2, 1}) write_folder(root / ("seed-" + std::to_string(seed)), seed, {record(1, 0.5)});
  fs::create_directories(root / "seed-x");  // not a seed folder
  std::vector<std::string> dirs;
  ASSERT_EQ(io::find_run_folders({root.string()}, dirs), "");
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(fs::path(dirs[0]).filename(), "seed-1");
  EXPECT_EQ(fs::path(dirs[1]).filename(), "seed-2");
  EXPECT_EQ(fs::path(dirs[2]).filename(), "seed-10");
  fs::create_directories(root / "empty");
  EXPECT_TRUE(contains(io::find_run_folders({(root / "empty").string()}, dirs), "not a run folder"));
  EXPECT_TRUE(contains(io::find_run_folders({(root / "nowhere").string()}, dirs), "no such folder"));
}

TEST(RunFolder, ReadsBackWhatItsWritersWrote) {
  const fs::path dir = scratch("whole");
  core::Rng rng(5);
  const std::vector<TrialRecord> trials = random_trials(25, rng);
  write_folder(dir, 7, trials);
  io::RunFolder f;
  ASSERT_EQ(io::read_run_folder(dir.string(), f), "");
  EXPECT_EQ(f.dir, dir.string());
  EXPECT_EQ(f.config.run.seed, 7u);
  ASSERT_EQ(f.trials.size(), trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) expect_same_values(f.trials[i], trials[i], kCsvTolerance);
  ASSERT_FALSE(f.summary.empty());
  EXPECT_EQ(f.summary[1], (std::pair<std::string, std::string>{"seed", "7"}));
  EXPECT_FALSE(f.recording.has_value());
}

TEST(RunFolder, FewerRowsThanRunTrialsNamesTheLastLine) {
  const fs::path dir = scratch("short");
  write_folder(dir, 1, {record(1, 0.5), record(2, 0.5), record(3, 0.5)});
  spit(dir / io::kTrialsFile, io::trials_csv({record(1, 0.5), record(2, 0.5)}));
  io::RunFolder f;
  const std::string e = io::read_run_folder(dir.string(), f);
  EXPECT_TRUE(
      contains(e, (dir / io::kTrialsFile).string() + ":3: 2 trials, but config.toml says run.trials = 3"))
      << e;
}

TEST(RunFolder, BrokenSummaryNamesItsFile) {
  const fs::path dir = scratch("summary");
  write_folder(dir, 1, {record(1, 0.5)});
  spit(dir / io::kSummaryFile, "{\n  \"seed\": \n");
  io::RunFolder f;
  const std::string e = io::read_run_folder(dir.string(), f);
  EXPECT_EQ(e.rfind((dir / io::kSummaryFile).string() + ":", 0), 0u) << e;
}

TEST(TrialsCsv, InterestMeanIsTheLastColumn) {
  TrialRecord a = record(1, 0.5);
  a.interest_mean = 2.25;
  a.bodies = 1;
  a.body[0] = {0.5, 0.25, 0.125};
  const std::string csv = io::trials_csv({a}, with_bodies({"decoy"}));
  const std::string head = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(head,
            std::string(io::kTrialsCsvHeader) + ",in_view_decoy,centred_decoy,attention_decoy,interest_mean");
  EXPECT_EQ(
      csv.substr(head.size() + 1),
      "1,360,0.500000,0.750000,0.250000,1.500000,10,20,330,50.000000,0.500000,0.250000,0.125000,2.250000\n");
}

TEST(TrialsCsv, InterestMeanParsesBack) {
  core::Rng rng(13);
  std::vector<TrialRecord> written = random_trials(40, rng);
  for (TrialRecord& r : written) {
    r.interest_mean = rng.uniform(-1.0, 500.0);
    r.bodies = 2;
    r.body[1].attention = rng.uniform();
  }
  for (const std::vector<std::string>& bodies :
       {std::vector<std::string>{}, std::vector<std::string>{"a", "b"}}) {
    std::vector<TrialRecord> read;
    std::vector<std::string> read_bodies;
    ASSERT_EQ(
        io::parse_trials_csv(io::trials_csv(written, with_bodies(bodies)), "trials.csv", read, read_bodies),
        "");
    ASSERT_EQ(read.size(), written.size());
    EXPECT_EQ(read_bodies, bodies);
    for (std::size_t i = 0; i < read.size(); ++i) {
      expect_same_values(read[i], written[i], kCsvTolerance);
      EXPECT_NEAR(read[i].interest_mean, written[i].interest_mean, kCsvTolerance) << i;
    }
    EXPECT_EQ(io::trials_csv(read, with_bodies(bodies)), io::trials_csv(written, with_bodies(bodies)));
  }
}

TEST(TrialsCsv, AFileWithoutInterestMeanReadsZeroAndABadOneNamesTheColumn) {
  std::vector<TrialRecord> t;
  ASSERT_EQ(io::parse_trials_csv(header() + "1,360,0.5,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t), "");
  EXPECT_EQ(t[0].interest_mean, 0.0);
  const std::string with = std::string(io::kTrialsCsvHeader) + ",interest_mean\n";
  ASSERT_EQ(io::parse_trials_csv(with + "1,360,0.5,0.5,0.5,1.0,1,2,3,50,7.5\n", "trials.csv", t), "");
  EXPECT_EQ(t[0].interest_mean, 7.5);
  EXPECT_EQ(io::parse_trials_csv(with + "1,360,0.5,0.5,0.5,1.0,1,2,3,50,x\n", "trials.csv", t),
            "trials.csv:2: column interest_mean: expected a number");
  EXPECT_EQ(io::parse_trials_csv(with + "1,360,0.5,0.5,0.5,1.0,1,2,3,50\n", "trials.csv", t),
            "trials.csv:2: column interest_mean: expected a number");
}

namespace {

// A trial of a robot with drives under a mixed signal of two parts.
TrialRecord drives_record(int trial) {
  TrialRecord r = record(trial, 0.5);
  r.interest_mean = 0.125;
  r.has_drives = true;
  r.energy_mean = 0.625;
  r.energy_min = 0.0625;
  r.starving = 0.25;
  r.bumps = 7;
  r.meals = 3;
  r.distance_m = 1.875;
  r.restless_mean = 0.375;
  r.parts = 2;
  r.part_interest = {0.5, -0.25};
  return r;
}

// Every conditional group there: two bodies, the actor-critic's, two banks, the drives, two parts, PPO's.
experiment::TrialColumnSet every_group() {
  experiment::TrialColumnSet set = with_bodies({"decoy", "walker"});
  set.value = true;
  set.tss_banks = {"camera", "sonar"};
  set.drives = true;
  set.mix_parts = {"curiosity", "drives"};
  set.ppo = true;
  return set;
}

// A trial of a PPO run; `updated`: an update ended in it (else its statistics are empty).
TrialRecord ppo_record(int trial, bool updated) {
  TrialRecord r = record(trial, 0.5);
  r.has_ppo = true;
  r.ppo_value_mean = -0.375;
  if (updated) {
    r.ppo_approx_kl = 0.015625;
    r.ppo_clip_fraction = 0.25;
    r.ppo_entropy = 5.5;
  }
  return r;
}

std::vector<std::string> header_fields(const std::string& header) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t end = header.find(',', at);
    out.push_back(header.substr(at, end - at));
    if (end == std::string::npos) return out;
    at = end + 1;
  }
}

}  // namespace

TEST(TrialsCsv, DrivesAndMixPartsFollowTheBanks) {
  experiment::TrialColumnSet set;
  set.tss_banks = {"camera"};
  set.drives = true;
  set.mix_parts = {"curiosity", "drives"};
  TrialRecord r = drives_record(1);
  r.banks = 1;
  r.bank_tss[0] = 2.5;
  const std::string csv = io::trials_csv({r}, set);
  EXPECT_EQ(csv, std::string(io::kTrialsCsvHeader) +
                     ",interest_mean,tss_camera,energy_mean,energy_min,starving,bumps,meals,distance_m,"
                     "restless_mean,interest_curiosity,interest_drives\n"
                     "1,360,0.500000,0.750000,0.250000,1.500000,10,20,330,50.000000,0.125000,2.500000,"
                     "0.625000,0.062500,0.250000,7,3,1.875000,0.375000,0.500000,-0.250000\n");
}

TEST(TrialsCsv, DrivesAndMixPartsParseBack) {
  experiment::TrialColumnSet set;
  set.drives = true;
  set.mix_parts = {"curiosity", "drives"};
  std::vector<TrialRecord> written = {drives_record(1), drives_record(2)};
  written[1].parts = 1;  // a row with fewer parts than the header: the other's field is empty
  written[1].bumps = 0;
  std::vector<TrialRecord> read;
  experiment::TrialColumnSet read_set;
  ASSERT_EQ(io::parse_trials_csv(io::trials_csv(written, set), "trials.csv", read, read_set), "");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_TRUE(read_set.drives);
  EXPECT_TRUE(read_set.interest);
  EXPECT_FALSE(read_set.value);
  EXPECT_EQ(read_set.mix_parts, set.mix_parts);
  for (std::size_t i = 0; i < read.size(); ++i) {
    const TrialRecord &a = read[i], &b = written[i];
    expect_same_values(a, b, kCsvTolerance);
    EXPECT_TRUE(a.has_drives);
    EXPECT_NEAR(a.energy_mean, b.energy_mean, kCsvTolerance);
    EXPECT_NEAR(a.energy_min, b.energy_min, kCsvTolerance);
    EXPECT_NEAR(a.starving, b.starving, kCsvTolerance);
    EXPECT_EQ(a.bumps, b.bumps);
    EXPECT_EQ(a.meals, b.meals);
    EXPECT_NEAR(a.distance_m, b.distance_m, kCsvTolerance);
    EXPECT_NEAR(a.restless_mean, b.restless_mean, kCsvTolerance);
    EXPECT_EQ(a.parts, 2);
    EXPECT_NEAR(a.part_interest[0], b.part_interest[0], kCsvTolerance);
  }
  EXPECT_NEAR(read[0].part_interest[1], -0.25, kCsvTolerance);
  EXPECT_TRUE(std::isnan(read[1].part_interest[1]));
  EXPECT_EQ(io::trials_csv(read, set), io::trials_csv(written, set));
}

TEST(TrialsCsv, ABadDrivesFieldNamesItsColumn) {
  experiment::TrialColumnSet set;
  set.drives = true;
  const std::string csv = io::trials_csv({drives_record(1)}, set);
  std::vector<TrialRecord> t;
  std::string bad = csv;
  bad.replace(bad.find(",7,3,"), 5, ",7.5,3,");
  EXPECT_EQ(io::parse_trials_csv(bad, "trials.csv", t), "trials.csv:2: column bumps: expected an integer");
}

TEST(TrialsCsv, EveryTableColumnIsInTheHeaderExactlyOnce) {
  const experiment::TrialColumnSet set = every_group();
  const std::vector<std::string> fields = header_fields(io::trials_csv_header(set));
  std::size_t columns = 0;
  for (const experiment::TrialColumnGroup* g : experiment::kCsvGroups) {
    ASSERT_GT(g->repeats(set), 0);
    for (int item = 0; item < g->repeats(set); ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        const std::string name = g->column_name(c, set, item);
        EXPECT_EQ(std::count(fields.begin(), fields.end(), name), 1) << name;
        ++columns;
      }
    }
  }
  EXPECT_EQ(fields.size(), columns);
  EXPECT_EQ(io::trials_csv_header(experiment::paper_columns_only()), io::kTrialsCsvHeader);
}

TEST(TrialsCsv, EveryGroupParsesBackToItsColumnSet) {
  const experiment::TrialColumnSet set = every_group();
  TrialRecord r = drives_record(1);
  r.bodies = 2;
  r.has_value = true;
  r.banks = 2;
  r.has_ppo = true;
  r.ppo_approx_kl = 0.5;
  std::vector<TrialRecord> read;
  experiment::TrialColumnSet read_set;
  ASSERT_EQ(io::parse_trials_csv(io::trials_csv({r}, set), "trials.csv", read, read_set), "");
  EXPECT_EQ(io::trials_csv_header(read_set), io::trials_csv_header(set));
  EXPECT_EQ(io::trials_csv(read, read_set), io::trials_csv({r}, set));
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(ConfigToml, ItsKeysAreTheKeyValuesOfItsConfig) {
  for (const char* scene : {"/paper-internal.toml", "/homeostasis.toml", "/../tests/data/busy_world.toml",
                            "/../tests/data/signal_mix.toml"}) {
    const experiment::ConfigResult r = experiment::load_config(std::string(AUTOTELIC_CONFIGS) + scene, {});
    ASSERT_TRUE(r.ok()) << scene;
    std::vector<std::string> names, keys;
    for (const auto& kv : experiment::key_values(r.config)) names.push_back(kv.first);
    ASSERT_EQ(io::config_toml_keys(experiment::to_toml(r.config), "config.toml", keys), "") << scene;
    EXPECT_EQ(sorted(keys), sorted(names)) << scene;
  }
}

TEST(ConfigToml, KeysAreNamedAsKeyValuesNamesThem) {
  const std::string text =
      "senses = [\"camera\"]\n[run]\nseed = 3\n[signal]\nmix.drives = 1.0\n"
      "[[body]]\nname = \"ghost\"\nx_m = 1.0\n";
  std::vector<std::string> keys;
  ASSERT_EQ(io::config_toml_keys(text, "config.toml", keys), "");
  EXPECT_EQ(sorted(keys), sorted({"senses", "run.seed", "signal.mix.drives", "body.ghost.x_m"}));
}

TEST(ConfigToml, ABrokenFileNamesItsLine) {
  std::vector<std::string> keys;
  const std::string e = io::config_toml_keys("[run]\nseed = 3\nseed = = 4\n", "dir/config.toml", keys);
  EXPECT_TRUE(contains(e, "dir/config.toml:3: ")) << e;
}

TEST(ResumedLog, ALineNamesTheTrialAndBothVersions) {
  EXPECT_EQ(
      io::resumed_log_line(3, "0.2.0+abc", "0.1.0+def"),
      "after trial 3: resumed by autotelic 0.2.0+abc, the folder was started by autotelic 0.1.0+def; its "
      "files may differ from an unbroken run's");
}

TEST(TrialsCsv, PpoColumnsComeLastAndAreEmptyWithoutAnUpdate) {
  experiment::TrialColumnSet set;
  set.drives = true;
  set.mix_parts = {"curiosity"};
  set.ppo = true;
  TrialRecord updated = ppo_record(1, true);
  updated.has_drives = true;
  updated.parts = 1;
  updated.part_interest[0] = 0.5;
  TrialRecord idle = ppo_record(2, false);
  idle.has_drives = true;
  const std::string csv = io::trials_csv({updated, idle}, set);
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string ppo = ",ppo_value_mean,ppo_approx_kl,ppo_clip_fraction,ppo_entropy";
  EXPECT_EQ(header.substr(header.size() - ppo.size()), ppo);
  EXPECT_NE(header.find("interest_curiosity" + ppo), std::string::npos) << header;  // after every group
  EXPECT_NE(csv.find(",0.500000,-0.375000,0.015625,0.250000,5.500000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",-0.375000,,,\n"), std::string::npos) << csv;  // trial 2: no update ended
}

TEST(TrialsCsv, PpoColumnsParseBackWithTheirEmptyFields) {
  experiment::TrialColumnSet set;
  set.ppo = true;
  const std::vector<TrialRecord> written = {ppo_record(1, true), ppo_record(2, false)};
  const std::string csv = io::trials_csv(written, set);
  std::vector<TrialRecord> read;
  experiment::TrialColumnSet read_set;
  ASSERT_EQ(io::parse_trials_csv(csv, "trials.csv", read, read_set), "");
  EXPECT_TRUE(read_set.ppo);
  EXPECT_FALSE(read_set.value);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_TRUE(read[0].has_ppo);
  EXPECT_NEAR(read[0].ppo_value_mean, -0.375, kCsvTolerance);
  EXPECT_NEAR(read[0].ppo_approx_kl, 0.015625, kCsvTolerance);
  EXPECT_NEAR(read[0].ppo_clip_fraction, 0.25, kCsvTolerance);
  EXPECT_NEAR(read[0].ppo_entropy, 5.5, kCsvTolerance);
  EXPECT_TRUE(read[1].has_ppo);
  EXPECT_TRUE(std::isnan(read[1].ppo_approx_kl));
  EXPECT_TRUE(std::isnan(read[1].ppo_clip_fraction));
  EXPECT_TRUE(std::isnan(read[1].ppo_entropy));
  EXPECT_EQ(io::trials_csv(read, read_set), csv);
  // ppo_value_mean is never empty: a field left so is refused, naming its column.
  std::string bad = csv;
  bad.replace(bad.find(",-0.375000,,,"), 13, ",,,,");
  EXPECT_EQ(io::parse_trials_csv(bad, "trials.csv", read),
            "trials.csv:3: column ppo_value_mean: expected a number");
}

TEST(TrialsCsv, AFileWithoutPpoColumnsLeavesTheRowsWithoutPpo) {
  std::vector<TrialRecord> read;
  experiment::TrialColumnSet read_set;
  ASSERT_EQ(io::parse_trials_csv(io::trials_csv({record(1, 0.5)}, with_bodies({"decoy"})), "trials.csv", read,
                                 read_set),
            "");
  EXPECT_FALSE(read_set.ppo);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_FALSE(read[0].has_ppo);
}
