// The command line as a user meets it: the autotelic binary run in a shell.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace

TEST(Cli, HelpDescribesEveryRunFlag) {
  const Outcome o = sh("run --help");
  EXPECT_EQ(o.code, 0);
  for (const char* flag : {"--set", "--seed", "--trials", "--out", "--frames", "--force"}) {
    EXPECT_NE(o.output.find(flag), std::string::npos) << flag;
  }
  EXPECT_EQ(sh("--help").code, 0);
}

TEST(Cli, BadConfigsExitTwoWithTheKeyAndLeaveNoFolder) {
  const std::pair<const char*, const char*> cases[] = {
      {"unknown_key.toml", "world.wall_radus_m"}, {"wrong_type.toml", "run.trials"},
      {"negative_radius.toml", "wall_radius_m"},  {"decoy_outside.toml", "decoy.path_radius_m"},
      {"zero_steps.toml", "world.max_leg_steps"}, {"malformed.toml", "malformed.toml:3"},
  };
  for (const auto& [file, key] : cases) {
    const fs::path out = fresh_dir(file);
    const Outcome o = sh("run " + data(file) + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << file << ": " << o.output;
    EXPECT_NE(o.output.find(key), std::string::npos) << file << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << file;
  }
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
