// A run in its folder (io/session.hpp), in process: what a finished folder holds, a stop at a trial
// boundary and its resume to the same bytes, and the caller's observer.

#include "autotelic/io/session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "autotelic/core/version.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/run_folder.hpp"
#include "checkpoint_support.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace autotelic;
namespace fs = std::filesystem;
using testing_support::slurp;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("session-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

experiment::Config small_run() {
  experiment::Config c = scenes::with(scenes::paper_internal(), 6, 3);
  c.run.checkpoint_every = 2;
  c.record.trials = {"2,5"};
  return c;
}

// small_run() in `dir`, stopped by a SIGTERM at its checkpoint after trial 3.
void run_stopped_after_three(const fs::path& dir) {
  std::atomic<int> stop{0};
  io::SessionOptions o;
  o.stop = &stop;
  o.on_trial = [&](int done, int) {
    if (done == 3) stop = SIGTERM;
  };
  ASSERT_EQ(io::run_new(dir.string(), small_run(), o).exit_code, 128 + SIGTERM);
  ASSERT_TRUE(fs::exists(dir / io::kCheckpointFile));
}

void overwrite(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST(Session, AFinishedFolderHoldsItsFilesAndNoCheckpoint) {
  const fs::path d = scratch("finished");
  const io::SessionResult r = io::run_new(d.string(), small_run(), {});
  ASSERT_EQ(r.exit_code, 0) << r.message;
  for (const char* f : {io::kConfigFile, io::kTrialsFile, io::kSummaryFile, io::kVersionFile,
                        io::kNetworkFile, io::kRecordingFile}) {
    EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
  }
  EXPECT_FALSE(fs::exists(d / io::kCheckpointFile));
  std::vector<experiment::TrialRecord> rows;
  ASSERT_EQ(io::parse_trials_csv(slurp(d / io::kTrialsFile), (d / io::kTrialsFile).string(), rows), "");
  EXPECT_EQ(rows.size(), 6u);
  fs::remove_all(d);
}

// A kill between a start's two steps leaves .starting-NAME-HOST-PID beside the folder; the next start of
// that folder removes it when its process is gone, and leaves a live process's alone.
TEST(Session, AStartRemovesTheTemporaryFolderOfADeadStartOnly) {
  const fs::path parent = scratch("dead-start");
  char host[256] = {};
  ASSERT_EQ(gethostname(host, sizeof host - 1), 0);
  const fs::path dead = parent / (std::string(".starting-run-") + host + "-999999999");  // above any pid_max
  const fs::path live = parent / (std::string(".starting-run-") + host + "-1");          // init never dies
  const fs::path other = parent / (std::string(".starting-other-") + host + "-999999999");
  for (const fs::path& p : {dead, live, other}) fs::create_directories(p);
  const io::SessionResult r = io::run_new((parent / "run").string(), scenes::with(small_run(), 1, 3), {});
  ASSERT_EQ(r.exit_code, 0) << r.message;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));  // another folder's start
  fs::remove_all(parent);
}

TEST(Session, AStopCheckpointsAtATrialBoundaryAndTheResumeGivesTheSameBytes) {
  const fs::path straight = scratch("straight"), stopped = scratch("stopped");
  ASSERT_EQ(io::run_new(straight.string(), small_run(), {}).exit_code, 0);

  std::atomic<int> stop{0};
  io::SessionOptions o;
  o.stop = &stop;
  o.on_trial = [&](int done, int) {
    if (done == 3) stop = SIGTERM;  // as the signal handler would, mid-run
  };
  const io::SessionResult r = io::run_new(stopped.string(), small_run(), o);
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.message;
  EXPECT_TRUE(fs::exists(stopped / io::kCheckpointFile));
  EXPECT_FALSE(fs::exists(stopped / io::kSummaryFile));

  const io::SessionResult resumed = io::resume(stopped.string(), 1, {});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.message;
  for (const char* f : {io::kTrialsFile, io::kSummaryFile, io::kNetworkFile, io::kRecordingFile}) {
    EXPECT_EQ(slurp(stopped / f), slurp(straight / f)) << f;
  }
  EXPECT_FALSE(fs::exists(stopped / io::kCheckpointFile));
  EXPECT_FALSE(fs::exists(stopped / io::kResumedLogFile));  // the same version: nothing to note
  const io::SessionResult again = io::resume(stopped.string(), 1, {});
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.message.find("already finished"), std::string::npos);
  fs::remove_all(straight);
  fs::remove_all(stopped);
}

// A folder of a build before drives.w_restless: its config.toml does not name the key and its checkpoint
// does not record it (format 8) or hashed the config without it (format 7). It resumes to the same bytes.
TEST(Session, AFolderWhoseConfigTomlLacksAKeyAtItsDefaultResumesToTheSameBytes) {
  const fs::path straight = scratch("lacks-straight");
  ASSERT_EQ(io::run_new(straight.string(), small_run(), {}).exit_code, 0);
  const std::string key = "drives.w_restless";
  const experiment::Config c = small_run();
  const experiment::RunState layout = experiment::start_run(c);
  for (int format : {7, 8}) {
    const fs::path d = scratch("lacks-" + std::to_string(format));
    run_stopped_after_three(d);
    const std::string toml = testing_support::without_key_line(slurp(d / io::kConfigFile), key);
    ASSERT_EQ(toml.find("w_restless"), std::string::npos);
    overwrite(d / io::kConfigFile, toml);
    const std::string bytes = slurp(d / io::kCheckpointFile);
    overwrite(d / io::kCheckpointFile,
              format == 7 ? testing_support::as_format7(
                                bytes, layout, io::config_hash(c, testing_support::key_names_without(c, key)))
                          : testing_support::with_key_values(bytes, layout,
                                                             testing_support::key_values_without(c, key)));
    const io::SessionResult r = io::resume(d.string(), 1, {});
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.message;
    for (const char* f : {io::kTrialsFile, io::kSummaryFile, io::kNetworkFile, io::kRecordingFile}) {
      EXPECT_EQ(slurp(d / f), slurp(straight / f)) << format << ": " << f;
    }
    fs::remove_all(d);
  }
  fs::remove_all(straight);
}

TEST(Session, AChangedKeyValueIsRefusedNamingTheKeyAndBothValuesAndWritesNothing) {
  const fs::path d = scratch("changed");
  run_stopped_after_three(d);
  std::string toml = slurp(d / io::kConfigFile);
  const std::string line = "\ncheckpoint_every = 2";
  ASSERT_NE(toml.find(line), std::string::npos);
  toml.replace(toml.find(line), line.size(), "\ncheckpoint_every = 3");
  overwrite(d / io::kConfigFile, toml);
  const std::string csv = slurp(d / io::kTrialsFile), checkpoint = slurp(d / io::kCheckpointFile);
  const io::SessionResult r = io::resume(d.string(), 1, {});
  EXPECT_EQ(r.exit_code, io::kExitBadInput);
  EXPECT_NE(r.message.find("checkpoint.bin: the checkpoint was made with another config than config.toml: "
                           "run.checkpoint_every: 2 in the checkpoint, 3 in config.toml"),
            std::string::npos)
      << r.message;
  EXPECT_EQ(slurp(d / io::kTrialsFile), csv);
  EXPECT_EQ(slurp(d / io::kCheckpointFile), checkpoint);
  EXPECT_FALSE(fs::exists(d / io::kSummaryFile));
  fs::remove_all(d);
}

// A sweep resumed after an upgrade must not fail: the folder goes on, the user is told and resumed.log keeps
// it, since its files may then differ from an unbroken run's (here, one build: they do not).
TEST(Session, AFolderStartedByAnotherVersionResumesWithAWarningAndALineInResumedLog) {
  const fs::path straight = scratch("version-straight"), d = scratch("version");
  ASSERT_EQ(io::run_new(straight.string(), small_run(), {}).exit_code, 0);
  run_stopped_after_three(d);
  const std::string old_version = "0.0.1+000000000000";
  overwrite(d / io::kVersionFile, old_version + "\n");
  std::vector<std::string> warnings;
  io::SessionOptions o;
  o.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  const io::SessionResult r = io::resume(d.string(), 1, o);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("started by autotelic " + old_version), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(std::string("resumed by autotelic ") + kVersion), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find((d / io::kResumedLogFile).string()), std::string::npos) << warnings[0];
  EXPECT_EQ(slurp(d / io::kResumedLogFile), io::resumed_log_line(3, kVersion, old_version) + "\n");
  EXPECT_EQ(slurp(d / io::kVersionFile), old_version + "\n");  // the folder's start, as it was
  for (const char* f : {io::kTrialsFile, io::kNetworkFile, io::kRecordingFile}) {
    EXPECT_EQ(slurp(d / f), slurp(straight / f)) << f;
  }
  fs::remove_all(straight);
  fs::remove_all(d);
}

TEST(Session, EachResumeByAnotherVersionAddsItsLine) {
  const fs::path d = scratch("version-twice");
  run_stopped_after_three(d);
  overwrite(d / io::kVersionFile, "0.0.1+000000000000\n");
  overwrite(d / io::kResumedLogFile, "after trial 1: an earlier line\n");
  ASSERT_EQ(io::resume(d.string(), 1, {}).exit_code, 0);
  EXPECT_EQ(
      slurp(d / io::kResumedLogFile),
      "after trial 1: an earlier line\n" + io::resumed_log_line(3, kVersion, "0.0.1+000000000000") + "\n");
  fs::remove_all(d);
}

TEST(Session, TheCallersObserverSeesEveryStepAndChangesNothing) {
  struct Count final : experiment::Observer {
    long long steps = 0;
    int trials = 0;
    void on_step(const experiment::RunState&, const experiment::StepView&) override { ++steps; }
    void on_trial_done(const experiment::RunState&) override { ++trials; }
  } count;
  const fs::path plain = scratch("plain"), watched = scratch("watched");
  ASSERT_EQ(io::run_new(plain.string(), small_run(), {}).exit_code, 0);
  io::SessionOptions o;
  o.watch = &count;
  ASSERT_EQ(io::run_new(watched.string(), small_run(), o).exit_code, 0);
  std::vector<experiment::TrialRecord> rows;
  ASSERT_EQ(io::parse_trials_csv(slurp(plain / io::kTrialsFile), "trials.csv", rows), "");
  long long steps = 0;
  for (const auto& t : rows) steps += t.steps;
  EXPECT_EQ(count.steps, steps);
  EXPECT_EQ(count.trials, 6);
  EXPECT_EQ(slurp(watched / io::kTrialsFile), slurp(plain / io::kTrialsFile));
  fs::remove_all(plain);
  fs::remove_all(watched);
}

TEST(Session, AnUnreadableInitialNetworkIsBadInputAndMakesNoFolder) {
  const fs::path d = scratch("badnet");
  experiment::Config c = small_run();
  c.run.init_network = "/no/such/network.bin";
  const io::SessionResult r = io::run_new(d.string(), c, {});
  EXPECT_EQ(r.exit_code, io::kExitBadInput);
  EXPECT_NE(r.message.find("run.init_network"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(d));
}

TEST(Session, SeedRangesParse) {
  std::vector<std::uint64_t> seeds;
  ASSERT_TRUE(io::parse_seed_range("3-5", seeds));
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{3, 4, 5}));
  seeds.clear();
  ASSERT_TRUE(io::parse_seed_range("7", seeds));
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{7}));
  for (const char* bad : {"", "5-3", "a-b", "1-2-3", "-4", "1-"}) {
    std::vector<std::uint64_t> none;
    EXPECT_FALSE(io::parse_seed_range(bad, none)) << bad;
  }
}
