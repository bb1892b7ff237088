// The command line as a user meets it: the autotelic binary run in a shell.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "autotelic/core/version.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/run_folder.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

using autotelic::testing_support::data;
using autotelic::testing_support::Outcome;
using autotelic::testing_support::sh;
using autotelic::testing_support::slurp;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("cli-" + name);
  fs::remove_all(d);
  return d;
}

// A run folder of tests/data/tiny_learner.toml as a stop after trial 1 leaves it: `config` in config.toml,
// `version` in VERSION and the checkpoint of a run of `checkpointed` (config when empty).
fs::path stopped_folder(const std::string& name, const std::string& version, const std::string& config = "",
                        const std::string& checkpointed = "") {
  const fs::path d = fresh_dir(name);
  fs::create_directories(d);
  const autotelic::experiment::Config c =
      autotelic::experiment::load_config(data("tiny_learner.toml"), {}).config;
  const auto with = [&](const std::string& set) {
    return set.empty() ? c : autotelic::experiment::load_config(data("tiny_learner.toml"), {set}).config;
  };
  autotelic::experiment::RunState s =
      autotelic::experiment::start_run(with(checkpointed.empty() ? config : checkpointed));
  autotelic::experiment::run_trial(s);
  std::ofstream(d / autotelic::io::kConfigFile) << autotelic::experiment::to_toml(with(config));
  std::ofstream(d / autotelic::io::kVersionFile) << version << "\n";
  std::ofstream(d / autotelic::io::kCheckpointFile, std::ios::binary) << autotelic::io::encode_checkpoint(s);
  return d;
}

}  // namespace

TEST(Cli, HelpDescribesEveryRunFlag) {
  const Outcome o = sh("run --help");
  EXPECT_EQ(o.code, 0);
  for (const char* flag : {"--set", "--seed", "--trials", "--out", "--frames", "--force", "--live-rate"}) {
    EXPECT_NE(o.output.find(flag), std::string::npos) << flag;
  }
  EXPECT_EQ(sh("--help").code, 0);
}

TEST(Cli, BadConfigsExitTwoWithTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"unknown_key.toml", "world.wall_radus_m"},
      {"wrong_type.toml", "run.trials"},
      {"negative_radius.toml", "wall_radius_m"},
      {"decoy_outside.toml", "decoy.path_radius_m"},
      {"zero_steps.toml", "world.max_leg_steps"},
      {"malformed.toml", "malformed.toml:3"},
      {"binary_garbage.toml", "binary_garbage.toml:1: malformed TOML"},
      {"huge_eta.toml", "huge_eta.toml:2: learning.eta_predict: 1e+300 is out of range [0, 10]"},
      {"unknown_sense.toml", "senses: unknown sense \"nose\""},
      {"sense_twice.toml", "senses: \"camera\" is listed twice"},
      {"predicted_error.toml", "sense.error.predict: error is input only"},
      {"bearing_without_bank.toml", "signal.fusion: \"bearing\" needs a predicted bank"},
  };
  for (const auto& [file, key] : cases) {
    const fs::path out = fresh_dir(file);
    const Outcome o = sh("run " + data(file) + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << file << ": " << o.output;
    EXPECT_NE(o.output.find(key), std::string::npos) << file << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << file;
  }
}

// std::ifstream opens a directory and reads nothing from it: `run DIR` used to run the defaults and exit 0.
TEST(Cli, ConfigThatIsNotATomlFileExitsTwoNamingItAndLeavesNoFolder) {
  const fs::path dir = fresh_dir("config-dir");
  fs::create_directories(dir);
  const std::pair<std::string, std::string> cases[] = {
      {dir.string(), dir.string() + ": is a directory, not a TOML config file"},
      {data("no_such_file.toml"), data("no_such_file.toml") + ": no such config file"},
      {"/dev/null", "/dev/null: not a regular file, not a TOML config file"},
      {data("binary_garbage.toml"), data("binary_garbage.toml") + ":1: malformed TOML"},
  };
  for (const auto& [config, message] : cases) {
    const fs::path out = fresh_dir("not-toml");
    const Outcome o = sh("run " + config + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << config << ": " << o.output;
    EXPECT_NE(o.output.find("autotelic: " + message), std::string::npos) << config << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << config;
    const Outcome e = sh("eval no_such_network.bin " + config + " --out " + out.string());
    EXPECT_EQ(e.code, 2) << config << ": " << e.output;
    EXPECT_NE(e.output.find("autotelic: " + message), std::string::npos) << config << ": " << e.output;
    EXPECT_FALSE(fs::exists(out)) << config;
  }
}

// These used to be accepted; the run then died at its first non-finite weight with exit 3.
TEST(Cli, HugeLearningRatesWeightRangeAndFlatSpotExitTwoBeforeAnyFolder) {
  for (const std::string key : {"learning.eta_reward", "learning.eta_punish", "learning.eta_predict",
                                "network.init_range", "network.flat_spot"}) {
    const fs::path out = fresh_dir("huge-" + key);
    const Outcome o =
        sh("run " + data("tiny_learner.toml") + " --set " + key + "=1e300 --out " + out.string());
    EXPECT_EQ(o.code, 2) << key << ": " << o.output;
    EXPECT_NE(o.output.find("autotelic: --set " + key + "=1e300: " + key + ": 1e+300 is out of range ["),
              std::string::npos)
        << o.output;
    EXPECT_FALSE(fs::exists(out)) << key;
  }
}

TEST(Cli, TheForagerOnAFixedRobotExitsTwoNamingTheKeyWithNoFolder) {
  const fs::path out = fresh_dir("forager-fixed");
  const Outcome o =
      sh("run " + data("tiny_handcoded.toml") + " --set run.controller=forager --out " + out.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("run.controller: \"forager\" drives the robot: it needs robot.mobile = true"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadFlagsExitTwo) {
  const fs::path out = fresh_dir("badflags");
  const std::string cfg = data("tiny_handcoded.toml");
  EXPECT_EQ(sh("run " + cfg + " --out " + out.string() + " --trials abc").code, 2);
  EXPECT_EQ(sh("run " + cfg + " --out " + out.string() + " --no-such-flag").code, 2);
  EXPECT_EQ(sh("run " + cfg + " --out " + out.string() + " --set world.wall_radius_m=-3").code, 2);
  EXPECT_EQ(sh("run " + cfg + " --out " + out.string() + " --set nonsense").code, 2);
  EXPECT_EQ(sh("run " + cfg).code, 2);  // --out is required
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ABadNumberNamesTheFlagTheValueAndTheRangeInWordsAndExitsTwoWithNoFolder) {
  const fs::path out = fresh_dir("bad-number");
  const std::string cfg = data("tiny_handcoded.toml"), o = " --out " + out.string();
  const std::pair<std::string, std::string> cases[] = {
      {"run " + cfg + " --seed 1-3" + o,
       "autotelic: run: --seed: '1-3' is not a whole number of 0 or more; for several seeds, --seeds 1-3\n"},
      {"run " + cfg + " --seed abc" + o,
       "autotelic: run: --seed: 'abc' is not a whole number of 0 or more; for several seeds, --seeds abc\n"},
      {"run " + cfg + " --trials -5" + o,
       "autotelic: run: --trials: '-5' is not a whole number of 1 or more\n"},
      {"run " + cfg + " --trials 99999999999999999999" + o,
       "autotelic: run: --trials: '99999999999999999999' is not a whole number of 1 or more\n"},
      {"run " + cfg + " --frames 2.5" + o,
       "autotelic: run: --frames: '2.5' is not a whole number of 0 or more\n"},
      {"eval net.bin " + cfg + " --trials 0" + o,
       "autotelic: eval: --trials: '0' is not a whole number of 1 or more\n"},
      {"sweep run " + out.string() + " --jobs x",
       "autotelic: sweep run: --jobs: 'x' is not a whole number of 1 or more\n"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = sh(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_EQ(r.output, message) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(Cli, AMistypedCommandNamesTheNearestCommandAndExitsTwo) {
  const std::string cfg = data("tiny_handcoded.toml");
  const std::pair<std::string, std::string> cases[] = {
      {"runs " + cfg, "autotelic: unknown command 'runs' (did you mean run?)\n"},
      {"reprot x", "autotelic: unknown command 'reprot' (did you mean report?)\n"},
      {"zzzzzz", "autotelic: unknown command 'zzzzzz' (autotelic --help lists them)\n"},
      {"sweep plann s.toml", "autotelic: sweep: unknown command 'plann' (did you mean plan?)\n"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = sh(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_EQ(r.output, message) << args;
  }
}

TEST(Cli, AnUnknownFlagNamesTheNearestFlagOfItsSubcommandAndExitsTwoWithNoFolder) {
  const fs::path out = fresh_dir("unknown-flag");
  const std::string cfg = data("tiny_handcoded.toml"), o = " --out " + out.string();
  const std::pair<std::string, std::string> cases[] = {
      {"run " + cfg + " --trial 5" + o, "autotelic: run: unknown flag --trial (did you mean --trials?)\n"},
      {"run " + cfg + " --trial=5" + o, "autotelic: run: unknown flag --trial (did you mean --trials?)\n"},
      {"run " + cfg + " --seeed 5" + o, "autotelic: run: unknown flag --seeed (did you mean --seed?)\n"},
      {"run " + cfg + " --init 5" + o,
       "autotelic: run: unknown flag --init (did you mean --init-network?)\n"},
      {"run " + cfg + " --xyz" + o, "autotelic: run: unknown flag --xyz (autotelic run --help lists them)\n"},
      {"run --trial 5 " + cfg + o, "autotelic: run: unknown flag --trial (did you mean --trials?)\n"},
      {"run " + cfg + " extra" + o,
       "autotelic: run: unexpected argument 'extra' (autotelic run --help lists what it takes)\n"},
      {"eval net.bin " + cfg + " --seeds 3" + o,
       "autotelic: eval: unknown flag --seeds (did you mean --seed?)\n"},
      {"keys --markdwn", "autotelic: keys: unknown flag --markdwn (did you mean --markdown?)\n"},
      {"keys extra",
       "autotelic: keys: unexpected argument 'extra' (autotelic keys --help lists what it takes)\n"},
      {"report " + out.string() + " --tabels t.md",
       "autotelic: report: unknown flag --tabels (did you mean --tables?)\n"},
      {"sweep plan s.toml" + o + " --seed 1-2",
       "autotelic: sweep plan: unknown flag --seed (did you mean --seeds?)\n"},
      {"sweep plan s.toml --ot " + out.string(),
       "autotelic: sweep plan: unknown flag --ot (did you mean --out?)\n"},
      {"sweep run " + out.string() + " --job 2",
       "autotelic: sweep run: unknown flag --job (did you mean --jobs?)\n"},
      {"sweep slurm " + out.string() + " --partiton x",
       "autotelic: sweep slurm: unknown flag --partiton (did you mean --partition?)\n"},
      {"sweep status " + out.string() + " --verbose",
       "autotelic: sweep status: unknown flag --verbose (autotelic sweep status --help lists them)\n"},
      {"sweep aggregate " + out.string() + " --hlep",
       "autotelic: sweep aggregate: unknown flag --hlep (did you mean --help?)\n"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = sh(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_EQ(r.output, message) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(Cli, AMistypedConfigKeyNamesTheNearestKey) {
  const fs::path out = fresh_dir("mistyped-key");
  const Outcome o =
      sh("run " + data("tiny_handcoded.toml") + " --set learning.sigal=x --out " + out.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("autotelic: --set learning.sigal=x: unknown key 'learning.sigal' (`autotelic keys` "
                          "lists them all); did you mean 'learning.signal'?\n"),
            std::string::npos)
      << o.output;
  const Outcome f = sh("run " + data("unknown_key.toml") + " --out " + out.string());
  EXPECT_EQ(f.code, 2) << f.output;
  EXPECT_NE(f.output.find("unknown_key.toml:"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("did you mean 'world.wall_radius_m'?"), std::string::npos) << f.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, KeysMarkdownPrintsTheSameKeysAsKeysAsMarkdownTables) {
  const Outcome plain = sh("keys");
  const Outcome md = sh("keys --markdown");
  ASSERT_EQ(plain.code, 0);
  ASSERT_EQ(md.code, 0);
  EXPECT_EQ(plain.output, autotelic::experiment::describe_keys());
  EXPECT_EQ(md.output, autotelic::experiment::describe_keys_markdown());
  EXPECT_EQ(md.output, sh("keys --markdown").output);
  EXPECT_EQ(md.output.rfind("# Config keys\n", 0), 0u);
  std::istringstream lines(plain.output);
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const std::string name = line.substr(0, line.find(' '));
    EXPECT_NE(md.output.find("\n| `" + name + "` | "), std::string::npos) << name;
  }
  EXPECT_GT(n, 100u);
  EXPECT_NE(sh("keys --help").output.find("--markdown"), std::string::npos);
}

TEST(Cli, NonEmptyOutFolderIsRefusedAndLeftAlone) {
  const fs::path out = fresh_dir("occupied");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  const Outcome o = sh("run " + data("tiny_handcoded.toml") + " --out " + out.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_EQ(slurp(out / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
}

TEST(Cli, RunWritesConfigAndOneRowPerTrial) {
  const fs::path out = fresh_dir("rows");
  const Outcome o = sh("run " + data("tiny_handcoded.toml") + " --trials 3 --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.output;
  const std::string csv = slurp(out / "trials.csv");
  EXPECT_EQ(csv.rfind("trial,steps,score,bearing_score,visible", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\n3,"), std::string::npos);
  const std::string cfg = slurp(out / "config.toml");
  EXPECT_NE(cfg.find("trials = 3"), std::string::npos);
  EXPECT_NE(cfg.find("wall_radius_m = 2.0"), std::string::npos);
}

TEST(Cli, SameSeedTwiceGivesByteIdenticalTrialsCsv) {
  const fs::path a = fresh_dir("seed-a"), b = fresh_dir("seed-b"), c = fresh_dir("seed-c");
  const std::string cfg = data("tiny_handcoded.toml");
  ASSERT_EQ(sh("run " + cfg + " --seed 11 --out " + a.string()).code, 0);
  ASSERT_EQ(sh("run " + cfg + " --seed 11 --out " + b.string()).code, 0);
  ASSERT_EQ(sh("run " + cfg + " --seed 12 --out " + c.string()).code, 0);
  EXPECT_EQ(slurp(a / "trials.csv"), slurp(b / "trials.csv"));
  EXPECT_NE(slurp(a / "trials.csv"), slurp(c / "trials.csv"));
}

TEST(Cli, FramesAreWrittenAsPngs) {
  const fs::path out = fresh_dir("frames");
  ASSERT_EQ(sh("run " + data("tiny_handcoded.toml") + " --frames 5 --out " + out.string()).code, 0);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    pngs += e.path().extension() == ".png";
    EXPECT_EQ(slurp(e.path()).substr(1, 3), "PNG");
  }
  EXPECT_EQ(pngs, 5);
}

TEST(Cli, KeysListsEveryKeyOfTheResolvedConfig) {
  const Outcome o = sh("keys");
  EXPECT_EQ(o.code, 0);
  EXPECT_NE(o.output.find("world.wall_radius_m"), std::string::npos);
  EXPECT_NE(o.output.find("learning.context_on_skip"), std::string::npos);
}

TEST(Cli, KeysShowsTheRangeOfEveryNumericKey) {
  const Outcome o = sh("keys");
  ASSERT_EQ(o.code, 0);
  EXPECT_NE(o.output.find("learning.eta_predict (number, default 0.1, range [0, 10]): "), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("world.wall_radius_m (number, default 2.0, range (0, 1000]): "), std::string::npos)
      << o.output;
  std::istringstream lines(o.output);
  int numeric = 0;
  for (std::string line; std::getline(lines, line);) {
    const bool is_numeric =
        line.find(" (number, ") != std::string::npos || line.find(" (integer, ") != std::string::npos;
    numeric += is_numeric;
    EXPECT_EQ(line.find(", range ") != std::string::npos, is_numeric) << line;
  }
  EXPECT_GE(numeric, 40);
}

TEST(Cli, LearnerRunWithSameSeedTwiceGivesIdenticalFolders) {
  const fs::path a = fresh_dir("learn-a"), b = fresh_dir("learn-b");
  const std::string args = "run " + data("tiny_learner.toml") + " --seed 5 --out ";
  ASSERT_EQ(sh(args + a.string()).code, 0);
  ASSERT_EQ(sh(args + b.string()).code, 0);
  for (const char* f : {"trials.csv", "config.toml", "summary.json", "network.bin"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  EXPECT_FALSE(slurp(a / "network.bin").empty());
}

TEST(Cli, JobsOneAndJobsTwoGiveIdenticalSeedFolders) {
  const fs::path one = fresh_dir("jobs-1"), two = fresh_dir("jobs-2"), single = fresh_dir("jobs-single");
  const std::string args = "run " + data("tiny_learner.toml") + " --seeds 3-6 ";
  ASSERT_EQ(sh(args + "--jobs 1 --out " + one.string()).code, 0);
  ASSERT_EQ(sh(args + "--jobs 2 --out " + two.string()).code, 0);
  ASSERT_EQ(sh("run " + data("tiny_learner.toml") + " --seed 4 --out " + single.string()).code, 0);
  for (int seed = 3; seed <= 6; ++seed) {
    const fs::path d = "seed-" + std::to_string(seed);
    for (const char* f : {"trials.csv", "config.toml", "summary.json", "network.bin"}) {
      ASSERT_TRUE(fs::exists(one / d / f)) << d / f;
      EXPECT_EQ(slurp(one / d / f), slurp(two / d / f)) << d / f;
    }
  }
  EXPECT_EQ(slurp(one / "seed-4" / "trials.csv"), slurp(single / "trials.csv"));
  EXPECT_NE(slurp(one / "seed-3" / "trials.csv"), slurp(one / "seed-4" / "trials.csv"));
}

TEST(Cli, MalformedSeedRangeExitsTwo) {
  const fs::path out = fresh_dir("bad-seeds");
  EXPECT_EQ(sh("run " + data("tiny_learner.toml") + " --seeds 5-2 --out " + out.string()).code, 2);
  EXPECT_EQ(sh("run " + data("tiny_learner.toml") + " --seeds x --out " + out.string()).code, 2);
  EXPECT_EQ(sh("run " + data("tiny_learner.toml") + " --seeds 1-2 --seed 3 --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ABadBodyExitsTwoNamingTheBodyAndKeyAndLeavesNoFolder) {
  const fs::path dir = fresh_dir("bad-body");
  const fs::path cfg = dir.string() + ".toml";
  std::ofstream(cfg) << "[[body]]\nname = \"tv\"\nbehaviour = \"flickr\"\nx_m = 1.8\n";
  const Outcome o = sh("run " + cfg.string() + " --out " + dir.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("body.tv.behaviour"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(cfg);
}

TEST(Cli, RandomWorldsGiveTheSameBytesWhateverJobsIs) {
  const fs::path one = fresh_dir("busy-1"), two = fresh_dir("busy-2");
  const std::string args = "run " + data("busy_world.toml") + " --trials 4 --seeds 1-3 ";
  ASSERT_EQ(sh(args + "--jobs 1 --out " + one.string()).code, 0);
  ASSERT_EQ(sh(args + "--jobs 2 --out " + two.string()).code, 0);
  for (int seed = 1; seed <= 3; ++seed) {
    const fs::path d = "seed-" + std::to_string(seed);
    for (const char* f : {"trials.csv", "network.bin", "recording.bin"}) {
      ASSERT_TRUE(fs::exists(one / d / f)) << d / f;
      EXPECT_EQ(slurp(one / d / f), slurp(two / d / f)) << d / f;
    }
  }
  EXPECT_NE(slurp(one / "seed-1" / "trials.csv"), slurp(one / "seed-2" / "trials.csv"));
}

TEST(Cli, BadSignalSettingsExitTwoNamingTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"learning.signal=novelty", "learning.signal"},
      {"signal.progress_window=0", "signal.progress_window"},
      {"signal.comparison_rate=2", "signal.comparison_rate"},
      {"signal.lp_regions=pixels", "signal.lp_regions"},
      {"signal.comparison_tau_rule=warm", "signal.comparison_tau_rule"},
      // The field's curiosity signals, one bad value of each one's keys.
      {"signal.icm_rate=-1", "signal.icm_rate"},
      {"signal.icm_beta=1.5", "signal.icm_beta"},
      {"signal.e3b_ridge=0", "signal.e3b_ridge"},
      {"signal.ride_bits=25", "signal.ride_bits"},
      {"signal.episodic_k=0", "signal.episodic_k"},
      {"signal.episodic_eps=0", "signal.episodic_eps"},
      {"signal.count_bits=0", "signal.count_bits"},
      {"signal.re3_memory=0", "signal.re3_memory"},
      {"signal.disagreement_models=1", "signal.disagreement_models"},
  };
  for (const auto& [set, key] : cases) {
    const fs::path out = fresh_dir(std::string("signal-") + key);
    const Outcome o = sh("run " + data("tiny_learner.toml") + " --set " + set + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << set << ": " << o.output;
    EXPECT_NE(o.output.find(key + std::string(": ")), std::string::npos) << set << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  const Outcome o = sh("run " + data("tiny_learner.toml") + " --set learning.signal=novelty --out " +
                       fresh_dir("signal-names").string());
  EXPECT_NE(o.output.find("learning-progress, rnd"), std::string::npos) << o.output;
}

TEST(Cli, BadMixesExitTwoNamingTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"--set learning.signal=mix", "learning.signal"},
      {"--set learning.signal=mix --set signal.mix.novelty=1", "signal.mix.novelty"},
      {"--set learning.signal=mix --set signal.mix.mix=1", "signal.mix.mix"},
      {"--set learning.signal=mix --set signal.mix.drives=-1", "signal.mix.drives"},
      {"--set drives.reward=mood", "drives.reward"},
  };
  for (const auto& [sets, key] : cases) {
    const fs::path out = fresh_dir(std::string("mix-") + key);
    const Outcome o = sh("run " + data("tiny_learner.toml") + " " + sets + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << sets << ": " << o.output;
    EXPECT_NE(o.output.find(key + std::string(": ")), std::string::npos) << sets << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << sets;
  }
}

// The mobile robot, food and drives (docs/how-to/drives.md): a negative rate, a mobile robot whose world
// still has the paper's legs, and food that walks.
TEST(Cli, BadDrivesAndMobileSettingsExitTwoNamingTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"--set drives.energy_decay=-0.1", "drives.energy_decay"},
      {"--set robot.mobile=true", "robot.mobile"},  // the paper's decoy still carries the legs
      {"--set robot.mobile=true --set body.decoy.carries_legs=false --set world.wall_radius_m=0.2",
       "world.wall_radius_m"},  // the robot does not fit inside the wall
  };
  for (const auto& [sets, key] : cases) {
    const fs::path out = fresh_dir(std::string("drives-") + key);
    const Outcome o = sh("run " + data("tiny_learner.toml") + " " + sets + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << sets << ": " << o.output;
    EXPECT_NE(o.output.find(key + std::string(": ")), std::string::npos) << sets << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << sets;
  }
  const fs::path dir = fresh_dir("walking-food");
  const fs::path cfg = dir.string() + ".toml";
  std::ofstream(cfg)
      << "[[body]]\nname = \"apple\"\nshape = \"food\"\nbehaviour = \"random-walk\"\nx_m = 1.0\n";
  const Outcome o = sh("run " + cfg.string() + " --out " + dir.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("body.apple.behaviour: "), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir));
  // A reach that leaves eaten food no place to come back to.
  std::ofstream(cfg) << "[[body]]\nname = \"apple\"\nshape = \"food\"\nx_m = 1.0\n";
  const Outcome far = sh("run " + cfg.string() + " --set food.reach_m=4 --out " + dir.string());
  EXPECT_EQ(far.code, 2) << far.output;
  EXPECT_NE(far.output.find("food.reach_m: "), std::string::npos) << far.output;
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(cfg);
}

// Food a fixed robot cannot reach is allowed (the run is the paper's with a bright cylinder in view) but
// likely not meant: the run goes ahead and stderr says so, naming the body's key.
TEST(Cli, FoodOutOfAFixedRobotsReachRunsButWarnsOnStderrNamingTheBody) {
  const fs::path dir = fresh_dir("far-food");
  const fs::path cfg = dir.string() + ".toml", err = dir.string() + ".err";
  std::ofstream(cfg) << "[run]\ntrials = 1\n\n[[body]]\nname = \"apple\"\nshape = \"food\"\nx_m = 1.0\n";
  const int status = std::system((std::string(AUTOTELIC_BIN) + " run " + cfg.string() + " --out " +
                                  dir.string() + " >/dev/null 2>" + err.string())
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string stderr_text = slurp(err);
  EXPECT_NE(stderr_text.find("autotelic: warning: body.apple.shape: "), std::string::npos) << stderr_text;
  EXPECT_NE(stderr_text.find("food apple"), std::string::npos) << stderr_text;
  EXPECT_TRUE(fs::exists(dir / "trials.csv"));
  // The drives signal with the drives off: W is 0, it never reinforces; the run goes ahead, warned.
  const fs::path off = fresh_dir("drives-off");
  const int off_status =
      std::system((std::string(AUTOTELIC_BIN) + " run " + data("tiny_learner.toml") +
                   " --set learning.signal=drives --out " + off.string() + " >/dev/null 2>" + err.string())
                      .c_str());
  ASSERT_TRUE(WIFEXITED(off_status));
  EXPECT_EQ(WEXITSTATUS(off_status), 0);
  EXPECT_NE(slurp(err).find("autotelic: warning: drives.enabled: "), std::string::npos) << slurp(err);
  // Within its reach, no warning.
  const fs::path near = fresh_dir("near-food");
  const Outcome o = sh("run " + cfg.string() + " --set food.reach_m=1.5 --out " + near.string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  fs::remove(cfg);
  fs::remove(err);
}

TEST(Cli, BadLearnerSettingsExitTwoNamingTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"learning.learner=bogus", "learning.learner"},
      {"ac.gamma=2", "ac.gamma"},
      {"ac.lambda=-1", "ac.lambda"},
      {"ac.eta_actor=100", "ac.eta_actor"},
      {"ac.eta_critic=-0.5", "ac.eta_critic"},
      {"ac.entropy=1000", "ac.entropy"},
      {"ac.reward_rate=0", "ac.reward_rate"},
      {"ac.reward_norm=max", "ac.reward_norm"},
      {"ac.sampling=coin", "ac.sampling"},
  };
  for (const auto& [set, key] : cases) {
    const fs::path out = fresh_dir(std::string("learner-") + key);
    const Outcome o = sh("run " + data("tiny_learner.toml") + " --set learning.learner=actor-critic --set " +
                         set + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << set << ": " << o.output;
    EXPECT_NE(o.output.find(key + std::string(": ")), std::string::npos) << set << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  const Outcome o = sh("run " + data("tiny_learner.toml") + " --set learning.learner=bogus --out " +
                       fresh_dir("learner-names").string());
  EXPECT_NE(o.output.find("crbp, actor-critic"), std::string::npos) << o.output;
}

TEST(Cli, AnActorCriticRunWritesItsColumnsAndReruns) {
  const fs::path a = fresh_dir("ac-a"), b = fresh_dir("ac-b");
  for (const fs::path& out : {a, b}) {
    const Outcome o =
        sh("run " + data("tiny_learner.toml") +
           " --set learning.learner=actor-critic --set learning.signal=external-score --out " + out.string());
    ASSERT_EQ(o.code, 0) << o.output;
  }
  const std::string csv = slurp(a / "trials.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",interest_mean,value_mean,td_error_mean"), std::string::npos)
      << csv.substr(0, csv.find('\n'));
  EXPECT_EQ(csv, slurp(b / "trials.csv"));
  EXPECT_EQ(slurp(a / "network.bin"), slurp(b / "network.bin"));
  // A crbp run keeps the paper's columns and ends with interest_mean.
  const fs::path c = fresh_dir("ac-crbp");
  ASSERT_EQ(sh("run " + data("tiny_learner.toml") + " --out " + c.string()).code, 0);
  const std::string crbp = slurp(c / "trials.csv");
  EXPECT_EQ(crbp.find("value_mean"), std::string::npos);
}

TEST(Cli, ResumeRefusesAChangedKeyNamingItAndBothValuesWithExitTwo) {
  const fs::path d = stopped_folder("resume-changed", autotelic::kVersion, "run.checkpoint_every=5",
                                    "run.checkpoint_every=4");
  const Outcome o = sh("run --resume " + d.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("run.checkpoint_every: 4 in the checkpoint, 5 in config.toml"), std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(d / "trials.csv"));
  EXPECT_FALSE(fs::exists(d / "summary.json"));
}

TEST(Cli, ResumeOfAFolderOfAnotherVersionWarnsOnStderrNamingBothAndFinishes) {
  const fs::path d = stopped_folder("resume-version", "0.0.1+000000000000");
  const Outcome o = sh("run --resume " + d.string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("autotelic: warning: " + d.string() +
                          ": started by autotelic 0.0.1+000000000000, "
                          "resumed by autotelic " +
                          autotelic::kVersion),
            std::string::npos)
      << o.output;
  EXPECT_EQ(slurp(d / "resumed.log"),
            autotelic::io::resumed_log_line(1, autotelic::kVersion, "0.0.1+000000000000") + "\n");
  EXPECT_TRUE(fs::exists(d / "summary.json"));
}

TEST(Cli, ResumeOfAFolderOfThisVersionSaysNothingOfVersions) {
  const fs::path d = stopped_folder("resume-same", autotelic::kVersion);
  const Outcome o = sh("run --resume " + d.string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(d / "resumed.log"));
  EXPECT_TRUE(fs::exists(d / "summary.json"));
}

// --init-network's path goes into the config as a TOML string: a quote or a backslash in it must neither
// break the config nor change the path, and config.toml must keep it readable.
TEST(Cli, AnInitNetworkPathWithAQuoteAndABackslashRunsAndItsConfigTomlReadsBack) {
  const fs::path first = fresh_dir("init-source");
  ASSERT_EQ(sh("run " + data("tiny_learner.toml") + " --trials 1 --out " + first.string()).code, 0);
  const fs::path odd = fresh_dir("init-odd") / "a \"quoted\" \\ dir";
  fs::create_directories(odd);
  fs::copy_file(first / "network.bin", odd / "network.bin");
  const fs::path out = fresh_dir("init-quoted");
  // Single quotes keep the shell off the double quotes and the backslash.
  const Outcome o = sh("run " + data("tiny_learner.toml") + " --trials 1 --init-network '" +
                       (odd / "network.bin").string() + "' --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.output;
  const autotelic::experiment::ConfigResult back =
      autotelic::experiment::load_config((out / "config.toml").string(), {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(back.config.run.init_network, (odd / "network.bin").string());
}

// Every ppo.* key refuses a bad value, and the minibatches must divide the rollout, before a folder is made.
TEST(Cli, BadPpoSettingsExitTwoNamingTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"ppo.policy=transformer", "ppo.policy"},
      {"ppo.rollout_steps=1", "ppo.rollout_steps"},
      {"ppo.rollout_steps=12.5", "ppo.rollout_steps"},
      {"ppo.epochs=0", "ppo.epochs"},
      {"ppo.minibatches=0", "ppo.minibatches"},
      {"ppo.minibatches=5", "ppo.minibatches"},  // does not divide 512
      {"ppo.minibatches=1024", "ppo.minibatches"},
      {"ppo.lr=-0.1", "ppo.lr"},
      {"ppo.lr=2", "ppo.lr"},
      {"ppo.clip=0", "ppo.clip"},
      {"ppo.gamma=1", "ppo.gamma"},
      {"ppo.lambda=1.5", "ppo.lambda"},
      {"ppo.vf_coef=-1", "ppo.vf_coef"},
      {"ppo.ent_coef=-0.01", "ppo.ent_coef"},
      {"ppo.max_grad_norm=0", "ppo.max_grad_norm"},
      {"ppo.hidden=0", "ppo.hidden"},
      {"ppo.action_repeat=0", "ppo.action_repeat"},
      {"ppo.action_repeat=1.5", "ppo.action_repeat"},
      {"ppo.action_repeat=1001", "ppo.action_repeat"},
      {"ppo.reward_rate=0", "ppo.reward_rate"},
      {"ppo.gamma=fast", "ppo.gamma"},
  };
  for (const auto& [set, key] : cases) {
    const fs::path out = fresh_dir(std::string("ppo-") + key);
    const Outcome o = sh("run " + data("ppo_srn.toml") + " --set ppo.rollout_steps=512 --set " + set +
                         " --out " + out.string());
    EXPECT_EQ(o.code, 2) << set << ": " << o.output;
    EXPECT_NE(o.output.find(key + std::string(": ")), std::string::npos) << set << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  const Outcome ok = sh("run " + data("ppo_srn.toml") + " --set ppo.minibatches=8 --trials 1 --out " +
                        fresh_dir("ppo-ok").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
}
