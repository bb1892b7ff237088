// Sweeps (io/sweep.hpp): planning (counts, ids, order, refusals), the claims that let several processes share
// a sweep, the packing of tasks into Slurm array elements, and a sweep run in process resuming to the same
// bytes.

#include "autotelic/io/sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace autotelic;
namespace fs = std::filesystem;
using testing_support::slurp;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("sweep-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

io::SweepSpec two_by_three(const std::string& seeds = "1-4") {
  io::SweepSpec s;
  s.base_toml = experiment::to_toml(scenes::tiny());
  s.grid = {{"learning.signal", {"\"error-centroid\"", "\"visual-centroid\""}},
            {"world.wall_radius_m", {"2.0", "2.25", "2.5"}}};
  s.sets = {"run.checkpoint_every=1"};
  s.seeds = seeds;
  s.trials = 2;
  return s;
}

bool mentions(const std::vector<std::string>& errors, const std::string& word) {
  for (const auto& e : errors) {
    if (e.find(word) != std::string::npos) return true;
  }
  return false;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(SweepOverride, SeedsTrialsAndSetsReplaceTheFilesAndSweepTomlKeepsThem) {
  io::SweepSpec s = two_by_three();
  ASSERT_TRUE(
      io::override_sweep(
          s, {"7-8", 5, {"run.checkpoint_every=3", "learning.eta_predict=0.25", "run.controller=handcoded"}})
          .empty());
  EXPECT_EQ(s.seeds, "7-8");
  EXPECT_EQ(s.trials, 5);
  EXPECT_EQ(s.sets, (std::vector<std::string>{"run.checkpoint_every=3", "learning.eta_predict=0.25",
                                              "run.controller=\"handcoded\""}));
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(s, "s.toml", plan).empty());
  ASSERT_EQ(plan.tasks.size(), 12u);
  EXPECT_EQ(plan.tasks[1].seed, 8u);
  const experiment::ConfigResult c = io::task_config(plan, plan.tasks[0]);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.config.run.trials, 5);
  EXPECT_EQ(c.config.run.checkpoint_every, 3);
  EXPECT_EQ(c.config.run.controller, "handcoded");
  const std::string toml = io::sweep_toml(s);
  EXPECT_NE(toml.find("seeds = \"7-8\"\ntrials = 5\n"), std::string::npos) << toml;
  EXPECT_NE(toml.find("\"run.checkpoint_every\" = 3\n"), std::string::npos) << toml;
  EXPECT_NE(toml.find("\"run.controller\" = \"handcoded\"\n"), std::string::npos) << toml;
}

// A --set string with a quote, a backslash and a control character is kept as the config writes it, so
// that sweep.toml stays valid TOML and each task's config gets the string back unchanged.
TEST(SweepOverride, AStringWithAQuoteABackslashAndAControlCharacterReachesTheTaskUnchanged) {
  io::SweepSpec s = two_by_three();
  const std::string path = "runs/a\"b\\c\x01.bin";
  ASSERT_TRUE(io::override_sweep(s, {"", 0, {"run.init_network=" + path}}).empty());
  EXPECT_EQ(s.sets.back(), "run.init_network=\"runs/a\\\"b\\\\c\\u0001.bin\"");
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(s, "s.toml", plan).empty());
  const experiment::ConfigResult c = io::task_config(plan, plan.tasks[0]);
  ASSERT_TRUE(c.ok()) << c.errors.front();
  EXPECT_EQ(c.config.run.init_network, path);
  const fs::path dir = scratch("quoted-set");
  write(dir / io::kSweepBaseFile, s.base_toml);
  write(dir / "sweep.toml", io::sweep_toml(s));
  io::SweepSpec back;
  const std::vector<std::string> errors = io::read_sweep_file((dir / "sweep.toml").string(), back);
  ASSERT_TRUE(errors.empty()) << errors.front();
  EXPECT_EQ(back.sets, s.sets);
}

TEST(SweepOverride, NothingGivenLeavesTheSpecAsItWas) {
  io::SweepSpec s = two_by_three();
  ASSERT_TRUE(io::override_sweep(s, {}).empty());
  EXPECT_EQ(io::sweep_toml(s), io::sweep_toml(two_by_three()));
}

TEST(SweepOverride, BadOverridesAreRefusedNamingTheFlag) {
  const std::pair<io::SweepOverrides, std::string> cases[] = {
      {{"5-2", 0, {}}, "--seeds 5-2: expected A-B with A <= B (or one seed A)"},
      {{"one", 0, {}}, "--seeds one"},
      {{"", -1, {}}, "--trials -1: expected an integer from 1"},
      {{"", 0, {"nonsense"}}, "--set nonsense: expected key=value"},
      {{"", 0, {"=3"}}, "--set =3: expected key=value"},
      {{"", 0, {"run.seed=3"}}, "--set run.seed=3: run.seed is set by the sweep's `seeds` (use --seeds)"},
      {{"", 0, {"run.trials=3"}},
       "--set run.trials=3: run.trials is set by the sweep's `trials` (use --trials)"},
      {{"", 0, {"world.wall_radius_m=2.1"}},
       "--set world.wall_radius_m=2.1: world.wall_radius_m is a key of the sweep's [grid], which gives its "
       "values"},
  };
  for (const auto& [o, message] : cases) {
    io::SweepSpec s = two_by_three();
    const std::vector<std::string> errors = io::override_sweep(s, o);
    EXPECT_TRUE(mentions(errors, message)) << message << (errors.empty() ? "" : ": " + errors.front());
  }
}

TEST(SweepOverride, AnUnknownOrOutOfRangeSetIsRefusedWhenPlanned) {
  io::SweepSpec s = two_by_three();
  ASSERT_TRUE(io::override_sweep(s, {"", 0, {"learning.eta_predic=0.1"}}).empty());
  io::SweepPlan plan;
  const auto errors = io::plan_sweep(s, "s.toml", plan);
  EXPECT_TRUE(mentions(errors, "--set learning.eta_predic=0.1: unknown key")) << errors.front();
  EXPECT_TRUE(mentions(errors, "did you mean 'learning.eta_predict'?"));
  io::SweepSpec r = two_by_three();
  ASSERT_TRUE(io::override_sweep(r, {"", 0, {"learning.eta_predict=1e300"}}).empty());
  EXPECT_TRUE(mentions(io::plan_sweep(r, "s.toml", plan), "learning.eta_predict: 1e+300 is out of range"));
}

TEST(SweepPlan, PointsAreTheGridsProductAndTasksThePointsTimesSeeds) {
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", plan).empty());
  EXPECT_EQ(plan.points.size(), 6u);
  EXPECT_EQ(plan.tasks.size(), 24u);
}

TEST(SweepPlan, TheLastKeyVariesFastestAndSeedsFasterStill) {
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", plan).empty());
  EXPECT_EQ(plan.points[1].id, "p001");
  EXPECT_EQ(plan.points[1].overrides,
            (std::vector<std::string>{"learning.signal=\"error-centroid\"", "world.wall_radius_m=2.25"}));
  EXPECT_EQ(plan.points[3].overrides[0], "learning.signal=\"visual-centroid\"");
  for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
    EXPECT_EQ(plan.tasks[t].id, static_cast<int>(t));
    EXPECT_EQ(plan.tasks[t].point, static_cast<int>(t / 4));
    EXPECT_EQ(plan.tasks[t].seed, 1 + t % 4);
  }
}

TEST(SweepPlan, TheSameSpecGivesTheSameTasksBytes) {
  io::SweepPlan a, b;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", a).empty());
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", b).empty());
  EXPECT_EQ(io::tasks_tsv(a), io::tasks_tsv(b));
  EXPECT_EQ(io::sweep_toml(a.spec), io::sweep_toml(b.spec));
}

TEST(SweepPlan, ATasksConfigIsTheBaseThenSetThenThePointThenSeedAndTrials) {
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", plan).empty());
  const experiment::ConfigResult c = io::task_config(plan, plan.tasks[23]);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.config.learning.signal, "visual-centroid");
  EXPECT_DOUBLE_EQ(c.config.world.wall_radius_m, 2.5);
  EXPECT_EQ(c.config.run.seed, 4u);
  EXPECT_EQ(c.config.run.trials, 2);
  EXPECT_EQ(c.config.run.checkpoint_every, 1);
}

TEST(SweepPlan, AnOutOfRangeValueIsRefusedNamingItsKey) {
  io::SweepSpec s = two_by_three();
  s.grid[1].values.push_back("-1.0");
  io::SweepPlan plan;
  EXPECT_TRUE(mentions(io::plan_sweep(s, "s.toml", plan), "world.wall_radius_m"));
}

TEST(SweepPlan, AnUnknownKeyIsRefusedNamingIt) {
  io::SweepSpec s = two_by_three();
  s.grid.push_back({"world.no_such_key", {"1"}});
  io::SweepPlan plan;
  EXPECT_TRUE(mentions(io::plan_sweep(s, "s.toml", plan), "world.no_such_key"));
}

TEST(SweepPlan, AnEmptyListIsRefused) {
  io::SweepSpec s = two_by_three();
  s.grid.push_back({"signal.error_threshold", {}});
  io::SweepPlan plan;
  EXPECT_TRUE(mentions(io::plan_sweep(s, "s.toml", plan), "grid.signal.error_threshold: empty list"));
}

TEST(SweepPlan, MalformedOrReversedSeedsAreRefused) {
  for (const char* seeds : {"", "4-1", "a-b", "1-", "-3", "1-2-3"}) {
    io::SweepPlan plan;
    EXPECT_TRUE(mentions(io::plan_sweep(two_by_three(seeds), "s.toml", plan), "seeds")) << seeds;
  }
}

TEST(SweepPlan, TheSweepsOwnKeysAreRefusedInTheGrid) {
  io::SweepSpec s = two_by_three();
  s.grid.push_back({"run.seed", {"1", "2"}});
  io::SweepPlan plan;
  EXPECT_TRUE(mentions(io::plan_sweep(s, "s.toml", plan), "run.seed"));
}

TEST(SweepFile, DottedNestedAndQuotedKeysAreOneKeyInFileOrder) {
  const fs::path d = scratch("file");
  write(d / "base.toml", experiment::to_toml(scenes::tiny()));
  write(d / "s.toml",
        "base = \"base.toml\"\nseeds = \"1-2\"\n[grid]\nworld.wall_radius_m = [2.0, 2.5]\n"
        "\"learning.signal\" = [\"visual-centroid\"]\n[grid.signal]\nerror_threshold = [0.1]\n");
  io::SweepSpec s;
  ASSERT_TRUE(io::read_sweep_file((d / "s.toml").string(), s).empty());
  ASSERT_EQ(s.grid.size(), 3u);
  EXPECT_EQ(s.grid[0].key, "world.wall_radius_m");
  EXPECT_EQ(s.grid[1].key, "learning.signal");
  EXPECT_EQ(s.grid[2].key, "signal.error_threshold");
  EXPECT_EQ(s.trials, scenes::tiny().run.trials);  // no `trials`: the base's
}

TEST(SweepFolder, ItIsWrittenWholeAndAPlanOfAnotherSweepIsRefused) {
  const fs::path d = scratch("folder");
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", plan).empty());
  bool already = false, bad = false;
  ASSERT_EQ(io::write_sweep_folder((d / "sw").string(), plan, already, bad), "");
  EXPECT_FALSE(already);
  ASSERT_EQ(io::write_sweep_folder((d / "sw").string(), plan, already, bad), "");
  EXPECT_TRUE(already);
  io::SweepPlan other;
  ASSERT_TRUE(io::plan_sweep(two_by_three("1-5"), "s.toml", other).empty());
  EXPECT_NE(io::write_sweep_folder((d / "sw").string(), other, already, bad), "");
  EXPECT_TRUE(bad);
  io::SweepPlan back;
  ASSERT_EQ(io::open_sweep((d / "sw").string(), back), "");
  EXPECT_EQ(io::tasks_tsv(back), io::tasks_tsv(plan));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) entries += e.path().filename() == "sw" ? 0 : 1;
  EXPECT_EQ(entries, 0) << "a temporary folder was left beside the sweep";
}

TEST(SweepFolder, AnEditedTasksFileIsRefused) {
  const fs::path d = scratch("edited");
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(two_by_three(), "s.toml", plan).empty());
  bool already = false, bad = false;
  ASSERT_EQ(io::write_sweep_folder((d / "sw").string(), plan, already, bad), "");
  write(d / "sw" / io::kTasksFile, "task\tpoint\tseed\toverrides\n");
  io::SweepPlan back;
  EXPECT_NE(io::open_sweep((d / "sw").string(), back).find("tasks.tsv"), std::string::npos);
}

TEST(SweepClaim, AFreeTaskIsTakenAndThenHeld) {
  const fs::path d = scratch("claim");
  const std::string path = io::take_claim(d.string(), 7, {});
  ASSERT_NE(path, "");
  EXPECT_EQ(io::take_claim(d.string(), 7, {}), "");
  const io::ClaimInfo c = io::read_claim(d.string(), 7);
  EXPECT_EQ(c.generation, 0);
  EXPECT_EQ(c.pid, getpid());
  EXPECT_EQ(c.state, "running");
}

TEST(SweepClaim, AClaimWhoseProcessDiedIsTakenOver) {
  const fs::path d = scratch("dead");
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  // A pid above the kernel's pid_max holds no process.
  write(d / "3.0", std::string("host=") + host + "\npid=2147483000\nlease_until=9999999999\nstate=running\n");
  const std::string path = io::take_claim(d.string(), 3, {});
  EXPECT_EQ(path, (d / "3.1").string());
}

TEST(SweepClaim, AClaimWhoseLeaseRanOutIsTakenOver) {
  const fs::path d = scratch("lease");
  write(d / "3.0", "host=some-other-node\npid=1\nlease_until=1000\nstate=running\n");
  EXPECT_EQ(io::take_claim(d.string(), 3, {}), (d / "3.1").string());
}

TEST(SweepClaim, ALiveClaimOnAnotherNodeIsNotTakenOver) {
  const fs::path d = scratch("other");
  write(d / "3.0", "host=some-other-node\npid=1\nlease_until=" + std::to_string(std::time(nullptr) + 60) +
                       "\nstate=running\n");
  EXPECT_EQ(io::take_claim(d.string(), 3, {}), "");
}

TEST(SweepClaim, AFailedTaskIsNotClaimedAgain) {
  const fs::path d = scratch("failed");
  const std::string path = io::take_claim(d.string(), 0, {});
  ASSERT_EQ(io::renew_claim(path, "failed", {}, "exit 3: non-finite"), "");
  EXPECT_EQ(io::take_claim(d.string(), 0, {}), "");
  EXPECT_EQ(io::read_claim(d.string(), 0).note, "exit 3: non-finite");
}

TEST(SweepClaim, OfManyThreadsTakingOverOneStaleClaimOneWins) {
  for (int round = 0; round < 20; ++round) {
    const fs::path d = scratch("race");
    write(d / "0.0", "host=some-other-node\npid=1\nlease_until=1000\nstate=running\n");
    std::atomic<int> winners{0};
    std::vector<std::thread> pool;
    for (int k = 0; k < 8; ++k) {
      pool.emplace_back([&] { winners += io::take_claim(d.string(), 0, {}).empty() ? 0 : 1; });
    }
    for (auto& t : pool) t.join();
    EXPECT_EQ(winners.load(), 1) << "round " << round;
  }
}

TEST(SweepArray, TenThousandTasksFitTheDefaultMaxArraySize) {
  const io::ArrayPacking p = io::pack_array(10000, io::kDefaultMaxArraySize, 1);
  EXPECT_LE(p.elements, io::kDefaultMaxArraySize);
  EXPECT_EQ(p.tasks_per_element, 10);
  EXPECT_EQ(p.elements, 1000);
}

TEST(SweepArray, EveryTaskIsInExactlyOneElementForManySizes) {
  for (const int max_array : {1, 7, 300, 1000, 1001, 40001}) {
    for (const int tasks : {1, 999, 1000, 1001, 10000}) {
      const io::ArrayPacking p = io::pack_array(tasks, max_array, 1);
      ASSERT_LE(p.elements, max_array) << tasks << " tasks, MaxArraySize " << max_array;
      std::vector<int> seen(tasks, 0);
      for (int e = 0; e < p.elements; ++e) {
        const std::vector<int> mine = io::element_tasks(e, p.tasks_per_element, tasks);
        ASSERT_FALSE(mine.empty());
        for (const int t : mine) ++seen[t];
      }
      for (int t = 0; t < tasks; ++t) ASSERT_EQ(seen[t], 1) << "task " << t;
    }
  }
}

TEST(SweepArray, ARequestedPackingIsKeptWhenItFits) {
  EXPECT_EQ(io::pack_array(100, 1001, 4).tasks_per_element, 4);
  EXPECT_EQ(io::pack_array(100, 1001, 4).elements, 25);
}

TEST(SweepArray, MaxArraySizeIsReadFromScontrolOrDefaults) {
  EXPECT_EQ(
      io::parse_max_array_size("MailProg = /bin/mail\nMaxArraySize            = 40001\nMaxJobCount = 1\n"),
      40001);
  EXPECT_EQ(io::parse_max_array_size("no such line\n"), io::kDefaultMaxArraySize);
}

TEST(SweepSbatch, TheScriptAsksForAWarningSignalAndRequeues) {
  const std::string s = io::sweep_sbatch("/sw", "/bin/autotelic", {"short", "01:00:00", 2, 5, 90}, {3, 40});
  EXPECT_NE(s.find("#SBATCH --array=0-39%5\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --signal=B:USR1@90\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(s.find("--array-task --tasks-per-element 3 --jobs 2"), std::string::npos);
  EXPECT_NE(s.find("scontrol requeue"), std::string::npos);
}

TEST(SweepRun, AStoppedSweepRunAgainEndsInTheBytesOfAnUnbrokenOne) {
  const fs::path d = scratch("run");
  io::SweepSpec spec = two_by_three("1-2");
  spec.grid[1].values.resize(1);
  spec.trials = 3;
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(spec, "s.toml", plan).empty());
  bool already = false, bad = false;
  for (const char* name : {"ref", "stopped"}) {
    ASSERT_EQ(io::write_sweep_folder((d / name).string(), plan, already, bad), "");
  }
  io::SweepRunOptions o;
  const io::SweepRunResult ref = io::run_sweep((d / "ref").string(), plan, o);
  ASSERT_EQ(ref.session.exit_code, 0) << ref.session.message;
  EXPECT_EQ(ref.ran, 4);
  // A stop after the first trial of the first task: it checkpoints and the sweep ends there.
  std::atomic<int> stop{0};
  io::SweepRunOptions first = o;
  first.session.stop = &stop;
  first.session.on_trial = [&](int done, int) {
    if (done == 1) stop.store(SIGTERM);
  };
  const io::SweepRunResult cut = io::run_sweep((d / "stopped").string(), plan, first);
  EXPECT_EQ(cut.session.exit_code, 128 + SIGTERM);
  EXPECT_TRUE(
      fs::exists(fs::path(io::task_dir((d / "stopped").string(), plan, plan.tasks[0])) / "checkpoint.bin"));
  EXPECT_EQ(io::sweep_status((d / "stopped").string(), plan).done, 0);
  const io::SweepRunResult rest = io::run_sweep((d / "stopped").string(), plan, o);
  ASSERT_EQ(rest.session.exit_code, 0) << rest.session.message;
  for (const io::SweepTask& t : plan.tasks) {
    const fs::path a = io::task_dir((d / "ref").string(), plan, t),
                   b = io::task_dir((d / "stopped").string(), plan, t);
    for (const char* f : {"config.toml", "trials.csv", "summary.json", "network.bin", "VERSION"}) {
      EXPECT_EQ(slurp(a / f), slurp(b / f)) << a << " " << f;
    }
  }
  const io::SweepRunResult again = io::run_sweep((d / "ref").string(), plan, o);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped_done, 4);
}
