#include "autotelic/io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "autotelic/core/rng.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "checkpoint_support.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace autotelic;
using namespace autotelic::experiment;
using namespace autotelic::io;
using autotelic::learn::encode_network;
namespace fs = std::filesystem;
using autotelic::testing_support::as_format7;
using autotelic::testing_support::damaged;
using autotelic::testing_support::key_names_without;
using autotelic::testing_support::key_values_without;
using autotelic::testing_support::Outcome;
using autotelic::testing_support::sh;
using autotelic::testing_support::slurp;
using autotelic::testing_support::with_key_values;

namespace {

Config small_config(std::uint64_t seed = 1) {
  Config c;
  c.run.trials = 6;
  c.run.seed = seed;
  c.run.frames = 0;
  return c;
}

RunState after_trials(const Config& c, int n) {
  RunState s = start_run(c);
  for (int i = 0; i < n; ++i) run_trial(s);
  return s;
}

}  // namespace

TEST(Checkpoint, ResumedRunEqualsTheUninterruptedOne) {
  const Config c = small_config(3);
  RunState straight = after_trials(c, 6);
  RunState first = after_trials(c, 2);
  const std::string bytes = encode_checkpoint(first);
  RunState resumed = start_run(c);
  ASSERT_EQ(decode_checkpoint(bytes, resumed), "");
  while (!run_finished(resumed)) run_trial(resumed);
  EXPECT_EQ(trials_csv(resumed.trials), trials_csv(straight.trials));
  EXPECT_EQ(encode_network(*resumed.controller->network()), encode_network(*straight.controller->network()));
}

TEST(Checkpoint, HandcodedRunResumesToo) {
  Config c = small_config(4);
  c.run.controller = "handcoded";
  RunState straight = after_trials(c, 6);
  RunState first = after_trials(c, 3);
  RunState resumed = start_run(c);
  ASSERT_EQ(decode_checkpoint(encode_checkpoint(first), resumed), "");
  while (!run_finished(resumed)) run_trial(resumed);
  EXPECT_EQ(trials_csv(resumed.trials), trials_csv(straight.trials));
}

TEST(Checkpoint, KeepsTheWorldStreamAndTheSignalsState) {
  // The world stream is drawn by random behaviours; the checkpoint carries its state whatever the world.
  const Config c = small_config(8);
  RunState first = after_trials(c, 2);
  first.world_rng.next_u64();  // as a random behaviour would have
  RunState resumed = start_run(c);
  ASSERT_EQ(decode_checkpoint(encode_checkpoint(first), resumed), "");
  EXPECT_EQ(resumed.world_rng, first.world_rng);
  EXPECT_EQ(resumed.world.state.heading_rad, first.world.state.heading_rad);
  EXPECT_EQ(resumed.steps_done, first.steps_done);
}

// The u32 format version after the magic number.
std::uint32_t version_of(const std::string& bytes) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, sizeof v);
  return v;
}

TEST(Checkpoint, ItIsFormatEight) {
  EXPECT_EQ(version_of(encode_checkpoint(after_trials(small_config(1), 2))), kCheckpointFormatVersion);
  EXPECT_EQ(kCheckpointFormatVersion, 8u);
  EXPECT_EQ(kOldestCheckpointFormatVersion, 7u);
}

// Golden checkpoints: the FNV-1a hash of the bytes of a short seeded run's checkpoint, one per controller
// state the format carries, so that any change of the layout (or of what a trial leaves behind) fails here
// and asks for a new format version. Each also pins its format 7 bytes (as the builds before format 8 wrote
// them): format 8 changed only the config's tie, and the format 7 checkpoints the tests read are real ones.
// A checkpoint keeps every key's value, so a new key (the ppo.* and forager.* keys, the field's curiosity
// signals' signal.* keys, ppo.action_repeat) or a new default moves these hashes without any change of the
// layout.
struct GoldenHashes {
  std::uint64_t format8 = 0;
  std::uint64_t format7 = 0;
};

GoldenHashes checkpoint_hashes(const Config& c, int trials) {
  const RunState s = after_trials(c, trials);
  const std::string bytes = encode_checkpoint(s);
  return {core::fnv1a64(bytes), core::fnv1a64(as_format7(bytes, s, config_hash(c)))};
}

TEST(Checkpoint, GoldenBytesOfThePapersLearner) {
  const GoldenHashes h = checkpoint_hashes(scenes::with(scenes::paper_internal(), 3, 11), 2);
  EXPECT_EQ(h.format8, 8230885367243477363ULL);
  EXPECT_EQ(h.format7, 15477476512111766135ULL);
}

TEST(Checkpoint, GoldenBytesOfTheActorCritic) {
  const Config c = scenes::load_scene(std::string(AUTOTELIC_TEST_DATA) + "/ac_map.toml");
  const GoldenHashes h = checkpoint_hashes(scenes::with(c, 3, 11), 2);
  EXPECT_EQ(h.format8, 11742882162346976457ULL);
  EXPECT_EQ(h.format7, 2701506025837149552ULL);
}

TEST(Checkpoint, GoldenBytesOfAMobileRobotWithDrives) {
  const GoldenHashes h = checkpoint_hashes(scenes::with(scenes::homeostasis(), 3, 11), 1);
  EXPECT_EQ(h.format8, 3272071499096733550ULL);
  EXPECT_EQ(h.format7, 9941795085116239244ULL);
}

TEST(Checkpoint, AFormatSevenCheckpointResumesToTheUninterruptedRun) {
  const Config c = small_config(3);
  RunState straight = after_trials(c, 6);
  RunState first = after_trials(c, 2);
  const std::string bytes = as_format7(encode_checkpoint(first), first, config_hash(c));
  ASSERT_EQ(version_of(bytes), 7u);
  RunState resumed = start_run(c);
  ASSERT_EQ(decode_checkpoint(bytes, resumed), "");
  while (!run_finished(resumed)) run_trial(resumed);
  EXPECT_EQ(trials_csv(resumed.trials), trials_csv(straight.trials));
  EXPECT_EQ(encode_network(*resumed.controller->network()), encode_network(*straight.controller->network()));
}

// A build before drives.w_restless hashed the config without it; its config.toml does not name the key.
TEST(Checkpoint, AFormatSevenCheckpointOfABuildBeforeAKeyResumesWithTheKeysItsFileNames) {
  const Config c = small_config(3);
  const RunState first = after_trials(c, 2);
  const std::vector<std::string> written = key_names_without(c, "drives.w_restless");
  const std::string bytes = as_format7(encode_checkpoint(first), first, config_hash(c, written));
  RunState s = start_run(c);
  EXPECT_EQ(decode_checkpoint(bytes, s, &written), "");
  RunState all = start_run(c);  // without the file's keys every key counts: the hash is another config's
  EXPECT_NE(decode_checkpoint(bytes, all).find("another config than config.toml (format 7"),
            std::string::npos);
}

TEST(Checkpoint, FormatSevenHashOverEveryKeyIsTheOldHash) {
  const Config c = scenes::homeostasis();
  std::vector<std::string> every;
  for (const auto& kv : key_values(c)) every.push_back(kv.first);
  EXPECT_EQ(config_hash(c, every), config_hash(c));
}

TEST(Checkpoint, TomlValuesTextOfEveryKeyIsToTomlValues) {
  for (const char* scene : {"/../tests/data/busy_world.toml", "/../tests/data/homeostasis_ac_mix.toml",
                            "/../tests/data/signal_mix.toml", "/paper-internal.toml", "/homeostasis.toml",
                            "/sonar.toml", "/ghost.toml"}) {
    const Config c = scenes::load_scene(std::string(AUTOTELIC_CONFIGS) + scene);
    EXPECT_EQ(toml_values_text(key_values(c)), to_toml_values(c)) << scene;
  }
}

TEST(Checkpoint, AKeyTheCheckpointLacksIsNoDifferenceAtItsDefault) {
  const Config c = small_config(3);
  const RunState first = after_trials(c, 2);
  const std::string bytes =
      with_key_values(encode_checkpoint(first), first, key_values_without(c, "drives.w_restless"));
  RunState s = start_run(c);
  EXPECT_EQ(decode_checkpoint(bytes, s), "");
  EXPECT_EQ(s.trials.size(), 2u);
}

TEST(Checkpoint, AKeyTheCheckpointLacksAwayFromItsDefaultIsRefusedNamingIt) {
  Config c = small_config(3);
  const RunState first = after_trials(c, 2);
  const std::string bytes =
      with_key_values(encode_checkpoint(first), first, key_values_without(c, "drives.w_restless"));
  c.world.drives.w_restless = 2.0;
  RunState s = start_run(c);
  EXPECT_EQ(decode_checkpoint(bytes, s),
            "the checkpoint was made with another config than config.toml: drives.w_restless: absent in the "
            "checkpoint, 2.0 in config.toml");
  // The same when config.toml names the key (as one that sets it to 2.0 does).
  RunState named = start_run(c);
  const std::vector<std::string> every = key_names_without(c, "");
  EXPECT_NE(decode_checkpoint(bytes, named, &every).find("drives.w_restless"), std::string::npos);
}

TEST(Checkpoint, AKeyThisBuildDoesNotKnowIsRefusedNamingIt) {
  const Config c = small_config(3);
  const RunState first = after_trials(c, 2);
  auto values = key_values(c);
  values.emplace_back("run.retired", "4");
  const std::string bytes = with_key_values(encode_checkpoint(first), first, values);
  RunState s = start_run(c);
  EXPECT_EQ(decode_checkpoint(bytes, s),
            "the checkpoint was made with another config than config.toml: run.retired: 4 in the checkpoint, "
            "no such key in config.toml");
}

TEST(Checkpoint, DrivesAndMixPartsRoundTrip) {
  const Config c = small_config(6);
  RunState first = after_trials(c, 2);
  TrialRecord& r = first.trials[1];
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
  const std::string bytes = encode_checkpoint(first);
  EXPECT_EQ(version_of(bytes), kCheckpointFormatVersion);
  RunState resumed = start_run(c);
  ASSERT_EQ(decode_checkpoint(bytes, resumed), "");
  ASSERT_EQ(resumed.trials.size(), 2u);
  EXPECT_FALSE(resumed.trials[0].has_drives);
  EXPECT_EQ(resumed.trials[0].parts, 0);
  const TrialRecord& got = resumed.trials[1];
  EXPECT_TRUE(got.has_drives);
  EXPECT_EQ(got.energy_mean, 0.625);
  EXPECT_EQ(got.energy_min, 0.0625);
  EXPECT_EQ(got.starving, 0.25);
  EXPECT_EQ(got.bumps, 7);
  EXPECT_EQ(got.meals, 3);
  EXPECT_EQ(got.distance_m, 1.875);
  EXPECT_EQ(got.restless_mean, 0.375);
  EXPECT_EQ(got.parts, 2);
  EXPECT_EQ(got.part_interest[0], 0.5);
  EXPECT_EQ(got.part_interest[1], -0.25);
  EXPECT_EQ(got.score, r.score);
  EXPECT_EQ(encode_checkpoint(resumed), bytes);
}

TEST(Checkpoint, AnotherFormatVersionIsRefusedNamingBoth) {
  std::string bytes = encode_checkpoint(after_trials(small_config(1), 1));
  for (std::uint32_t v : {6u, 9u}) {
    std::memcpy(bytes.data() + 8, &v, sizeof v);
    const std::uint64_t sum = core::checksum64(std::string_view(bytes).substr(0, bytes.size() - 8));
    std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof sum);
    RunState s = start_run(small_config(1));
    EXPECT_EQ(decode_checkpoint(bytes, s),
              "checkpoint format version " + std::to_string(v) + ", this build reads versions 7 to 8");
  }
}

TEST(Checkpoint, AnotherConfigIsRefusedNamingEachKeyAndBothValues) {
  const std::string bytes = encode_checkpoint(after_trials(small_config(1), 1));
  Config c = small_config(2);
  c.run.checkpoint_every = 7;
  RunState other = start_run(c);
  EXPECT_EQ(
      decode_checkpoint(bytes, other),
      "the checkpoint was made with another config than config.toml: run.seed: 1 in the checkpoint, 2 in "
      "config.toml; run.checkpoint_every: 100 in the checkpoint, 7 in config.toml");
}

TEST(Checkpoint, HundredsOfDamagedCheckpointsAreRefusedWithAMessage) {
  const Config c = small_config(5);
  const std::string good = encode_checkpoint(after_trials(c, 2));
  core::Rng rng(17);
  RunState s = start_run(c);  // a refused checkpoint may leave it unusable: only refusals are asked of it
  for (int i = 0; i < 300; ++i) EXPECT_NE(decode_checkpoint(damaged(good, i, rng), s), "") << "case " << i;
  EXPECT_NE(decode_checkpoint("", s), "");
  EXPECT_NE(decode_checkpoint(encode_network(*after_trials(c, 1).controller->network()), s), "");
}

// Through the command line: a resume from a damaged checkpoint and an eval of a damaged network exit 2
// with a message naming the file, and change nothing.
TEST(Checkpoint, CommandLineRefusesDamagedFilesWithExitTwo) {
  const fs::path base = fs::path(testing::TempDir()) / "ckpt-cli";
  fs::remove_all(base);
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  const fs::path done = base / "done";
  ASSERT_EQ(sh("run " + cfg + " --trials 2 --out " + done.string()).code, 0);
  // A run stopped at a checkpoint: its folder as SIGINT leaves it.
  const fs::path stopped = base / "stopped";
  RunState s = after_trials(small_config(1), 1);
  fs::create_directories(stopped);
  Config c = load_config(cfg, {"run.trials=2"}).config;
  std::ofstream(stopped / "config.toml") << to_toml(c);
  RunState real = start_run(c);
  run_trial(real);
  const std::string good = encode_checkpoint(real);
  core::Rng rng(31);
  for (int i = 0; i < 12; ++i) {
    std::ofstream(stopped / "checkpoint.bin", std::ios::binary) << damaged(good, i, rng);
    const Outcome o = sh("run --resume " + stopped.string());
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_NE(o.output.find("checkpoint.bin"), std::string::npos) << o.output;
    EXPECT_FALSE(fs::exists(stopped / "summary.json"));
  }
  const std::string net = slurp(done / "network.bin");
  for (int i = 0; i < 12; ++i) {
    const fs::path bad = base / ("bad-" + std::to_string(i) + ".bin");
    std::ofstream(bad, std::ios::binary) << damaged(net, i, rng);
    const Outcome o = sh("eval " + bad.string() + " " + cfg + " --trials 1");
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_NE(o.output.find(bad.string()), std::string::npos) << o.output;
  }
}

TEST(Checkpoint, ResumeOfAFinishedRunChangesNothing) {
  const fs::path dir = fs::path(testing::TempDir()) / "ckpt-finished";
  fs::remove_all(dir);
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  ASSERT_EQ(sh("run " + cfg + " --trials 2 --out " + dir.string()).code, 0);
  const std::string before = slurp(dir / "trials.csv");
  const auto stamp = fs::last_write_time(dir / "trials.csv");
  const Outcome o = sh("run --resume " + dir.string());
  EXPECT_EQ(o.code, 0);
  EXPECT_NE(o.output.find("already finished"), std::string::npos) << o.output;
  EXPECT_EQ(slurp(dir / "trials.csv"), before);
  EXPECT_EQ(fs::last_write_time(dir / "trials.csv"), stamp);
}

TEST(Checkpoint, NotARunFolderIsBadInput) {
  const fs::path dir = fs::path(testing::TempDir()) / "ckpt-empty";
  fs::create_directories(dir);
  EXPECT_EQ(sh("run --resume " + dir.string()).code, 2);
}

TEST(SavedNetwork, InitNetworkStartsFromTheSavedWeights) {
  const fs::path base = fs::path(testing::TempDir()) / "init-net";
  fs::remove_all(base);
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  ASSERT_EQ(sh("run " + cfg + " --trials 2 --out " + (base / "a").string()).code, 0);
  const std::string net = (base / "a" / "network.bin").string();
  const Outcome zero = sh("run " + cfg + " --trials 1 --set learning.enabled=false --init-network " + net +
                          " --out " + (base / "b").string());
  ASSERT_EQ(zero.code, 0) << zero.output;
  // With learning off the network comes out as it went in.
  EXPECT_EQ(slurp(base / "b" / "network.bin"), slurp(net));
  const Outcome eval = sh("eval " + net + " " + cfg + " --trials 2");
  EXPECT_EQ(eval.code, 0) << eval.output;
  EXPECT_NE(eval.output.find("\"mean_score\""), std::string::npos) << eval.output;
  EXPECT_NE(eval.output.find("\"trials\": 2"), std::string::npos) << eval.output;
  // With --out it prints the figures of the folder it wrote, not an empty summary.
  const Outcome kept = sh("eval " + net + " " + cfg + " --trials 2 --out " + (base / "c").string());
  EXPECT_EQ(kept.code, 0) << kept.output;
  EXPECT_NE(kept.output.find("\"trials\": 2"), std::string::npos) << kept.output;
  EXPECT_NE(kept.output.find(slurp(base / "c" / "summary.json")), std::string::npos) << kept.output;
  const Outcome wrong = sh("eval " + net + " " + cfg + " --trials 1 --set network.hidden=12");
  EXPECT_EQ(wrong.code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("sizes"), std::string::npos) << wrong.output;
}

TEST(NumericGuard, NonFiniteWeightsStopTheRunNamingTensorTrialAndStep) {
  // Every key's range keeps a valid config finite, so the weights come poisoned from a saved network.
  const fs::path dir = fs::path(testing::TempDir()) / "numeric";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Config c = small_config(2);
  RunState s = start_run(c);
  learn::Srn poisoned = *s.controller->network();
  poisoned.w.w_h_p[5] = std::numeric_limits<float>::infinity();
  const fs::path net = dir / "poisoned.bin";
  ASSERT_EQ(save_network(net.string(), poisoned), "");
  const std::string cfg = std::string(AUTOTELIC_TEST_DATA) + "/tiny_learner.toml";
  const Outcome o = sh("run " + cfg + " --trials 5 --init-network " + net.string() +
                       " --set run.checkpoint_every=1 --out " + (dir / "run").string());
  EXPECT_EQ(o.code, 3) << o.output;
  EXPECT_NE(o.output.find("non-finite value in"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("trial 1, step 1"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}
