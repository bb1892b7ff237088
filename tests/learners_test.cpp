// The learner registry (agent/learners.hpp): the built-in entries, and a learner defined in this file
// alone, registered from it, that a config names, the open step drives, a checkpoint carries and a resume
// continues bit for bit, as a new learner would be; and one with PPO's trials.csv columns.

#include "autotelic/agent/learners.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/sim/motor.hpp"
#include "test_support.hpp"

using namespace autotelic;
using namespace autotelic::agent;
using namespace autotelic::experiment;

namespace {

// A learner that learns nothing: it turns through the levels 0 to kCycle - 1 in order, one a step, legs
// and trials alike. Its counter is its own memory (a leg start keeps it), so only its checkpoint part lets
// a resumed run go on where the straight one is.
constexpr int kCycle = 7;  // prime to a trial's steps (the test below checks it)

class CycleState final : public LearnerState {
 public:
  int step(Learner& l, const Percept& in, StepInfo& info) override {
    compare_step(l, in, info);  // steps 2 and 3: the signal's r and tau, for the measures
    std::swap(l.c_prev, l.c);
    std::copy(l.c_prev.begin(), l.c_prev.end(), l.c.begin());  // C_t keeps C_(t-1)
    learn::motor_forward(l.net, in.s, l.c);
    const int level = static_cast<int>(turns_ % kCycle);
    for (int k = 0; k < sim::kMotorBits; ++k) l.m[static_cast<std::size_t>(k)] = k < level ? 1.0f : 0.0f;
    ++turns_;
    return predict_step(l, in.s, info);  // step 8
  }
  void save(core::ByteWriter& out) const override { out.put(turns_); }
  std::string restore(core::ByteReader& in) override {
    return in.get(turns_) ? "" : "truncated cycle counter";
  }

 private:
  std::uint64_t turns_ = 0;
};

LearnerEntry cycle_learner() {
  LearnerEntry e;
  e.name = "cycle";
  e.summary = "turns through the levels in order (a test's)";
  e.make = [](const Learner&) -> std::unique_ptr<LearnerState> { return std::make_unique<CycleState>(); };
  return e;
}

// Registers the cycle learner once per test process (each test runs in its own).
void register_cycle() {
  static const std::string registered = register_learner(cycle_learner());
  ASSERT_EQ(registered, "");
}

Config cycle_config(int trials) {
  register_cycle();
  const ConfigResult r =
      config_from_overrides({"learning.learner=cycle", "run.trials=" + std::to_string(trials)});
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.config;
}

// The levels step 9 performs, step by step.
struct Levels final : Observer {
  std::vector<int> levels;
  void on_step(const RunState&, const StepView& v) override { levels.push_back(v.level); }
};

}  // namespace

TEST(LearnerRegistry, HoldsCrbpAndTheActorCriticFirst) {
  const auto registry = learner_registry();
  ASSERT_GE(registry.size(), 2u);
  EXPECT_EQ(registry[0].name, "crbp");
  EXPECT_EQ(registry[1].name, "actor-critic");
  EXPECT_EQ(registry[0].value_units, 0);
  EXPECT_EQ(registry[1].value_units, 1);  // the critic's V
  EXPECT_FALSE(registry[0].value_columns);
  EXPECT_TRUE(registry[1].value_columns);
  EXPECT_EQ(registry[0].keys, nullptr);
  EXPECT_NE(registry[1].keys, nullptr);
  EXPECT_EQ(find_learner("sarsa"), nullptr);
  EXPECT_EQ(learner_value_units("sarsa"), 0);
}

TEST(LearnerRegistry, TheActorCriticsKeysAreItsEntrys) {
  const std::vector<KeyInfo> keys = list_keys();
  for (const char* name : {"ac.gamma", "ac.lambda", "ac.eta_actor", "ac.eta_critic", "ac.entropy",
                           "ac.reward_norm", "ac.reward_rate", "ac.sampling"}) {
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](const KeyInfo& k) { return k.name == name; }))
        << name;
  }
  const ConfigResult r = config_from_overrides({"learning.learner=actor-critic", "ac.gamma=0.5"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.config.learning.ac.gamma, 0.5);
  EXPECT_EQ(r.config.network.value, 1);  // the size its entry derives
}

TEST(LearnerRegistry, RefusesANameTakenOrEmptyAndAnEntryWithoutMake) {
  EXPECT_NE(register_learner(crbp_learner()), "");
  LearnerEntry no_name = cycle_learner();
  no_name.name = "";
  EXPECT_NE(register_learner(no_name), "");
  LearnerEntry no_make = cycle_learner();
  no_make.name = "no-make";
  no_make.make = nullptr;
  EXPECT_NE(register_learner(no_make), "");
  EXPECT_EQ(find_learner("no-make"), nullptr);
}

TEST(LearnerRegistry, AnUnknownLearnerIsRefusedNamingTheRegisteredOnes) {
  register_cycle();
  const ConfigResult r = config_from_overrides({"learning.learner=sarsa"});
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("learning.learner"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[0].find("crbp, actor-critic, ppo, cycle"), std::string::npos) << r.errors[0];
  EXPECT_EQ(r.config.learning.learner, "crbp");  // left as it was
}

TEST(LearnerRegistry, ValidateRefusesAnUnknownLearnerInACodeBuiltConfig) {
  Config c;
  c.learning.learner = "sarsa";
  const std::vector<std::string> problems = validate(c);
  EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
    return p.find("learning.learner") != std::string::npos;
  }));
}

TEST(RegisteredLearner, TheOpenStepDrivesIt) {
  RunState s = start_run(cycle_config(1));
  Levels levels;
  s.observers.push_back(&levels);
  while (step(s) != Boundary::kTrialEnd) {
  }
  ASSERT_GT(levels.levels.size(), 20u);
  for (std::size_t t = 0; t < 20; ++t) EXPECT_EQ(levels.levels[t], static_cast<int>(t % kCycle)) << t;
  EXPECT_FALSE(io::has_value_columns(s.config));  // no value_mean, td_error_mean: its entry has none
}

TEST(RegisteredLearner, AResumedRunIsTheUnbrokenOne) {
  const Config c = cycle_config(4);
  RunState straight = start_run(c);
  run_to_end(straight);
  RunState first = start_run(c);
  run_trial(first);
  run_trial(first);
  // The counter is not the step count modulo kCycle here, so a resume that lost it would turn otherwise.
  ASSERT_NE((first.trials[0].steps + first.trials[1].steps) % kCycle, 0) << first.trials[0].steps;
  const std::string bytes = io::encode_checkpoint(first);
  RunState resumed = start_run(c);
  ASSERT_EQ(io::decode_checkpoint(bytes, resumed), "");
  run_to_end(resumed);
  EXPECT_EQ(io::trials_csv(resumed.trials), io::trials_csv(straight.trials));
  EXPECT_EQ(io::encode_checkpoint(resumed), io::encode_checkpoint(straight));
}

namespace {

// A learner with PPO's columns: the cycle learner's turns, a value V on every step and, at two steps of every
// kRolloutSteps (kFirstUpdate and kSecondUpdate), an update's statistics, so that a trial has two updates,
// one or none.
constexpr std::uint64_t kRolloutSteps = 1000, kFirstUpdate = 50, kSecondUpdate = 60;

class RolloutState final : public LearnerState {
 public:
  int step(Learner& l, const Percept& in, StepInfo& info) override {
    compare_step(l, in, info);
    std::swap(l.c_prev, l.c);
    std::copy(l.c_prev.begin(), l.c_prev.end(), l.c.begin());
    learn::motor_forward(l.net, in.s, l.c);
    const int level = static_cast<int>(turns_ % kCycle);
    for (int k = 0; k < sim::kMotorBits; ++k) l.m[static_cast<std::size_t>(k)] = k < level ? 1.0f : 0.0f;
    info.has_value = true;
    info.value = 0.25 * static_cast<double>(turns_ % 5);
    const std::uint64_t at = turns_ % kRolloutSteps;
    if (at == kFirstUpdate || at == kSecondUpdate) {
      const double k = static_cast<double>(2 * (turns_ / kRolloutSteps) + (at == kSecondUpdate ? 1 : 0));
      info.has_update = true;
      info.approx_kl = 0.001 * (k + 1);
      info.clip_fraction = 0.125 * (k + 1);
      info.entropy = 5.0 - 0.5 * k;
    }
    ++turns_;
    return predict_step(l, in.s, info);
  }
  void save(core::ByteWriter& out) const override { out.put(turns_); }
  std::string restore(core::ByteReader& in) override {
    return in.get(turns_) ? "" : "truncated rollout counter";
  }

 private:
  std::uint64_t turns_ = 0;
};

void register_rollout() {
  static const std::string registered = [] {
    LearnerEntry e;
    e.name = "rollout";
    e.summary = "the cycle learner with PPO's columns (a test's)";
    e.make = [](const Learner&) -> std::unique_ptr<LearnerState> { return std::make_unique<RolloutState>(); };
    e.ppo_columns = true;
    return register_learner(e);
  }();
  ASSERT_EQ(registered, "");
}

Config rollout_config(int trials) {
  register_rollout();
  const ConfigResult r =
      config_from_overrides({"learning.learner=rollout", "run.trials=" + std::to_string(trials)});
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.config;
}

// Per trial, by hand from the steps' infos: the sum of V and the steps, and the updates' sums and count.
struct PpoSums final : Observer {
  struct Trial {
    double value = 0.0, kl = 0.0, clip = 0.0, entropy = 0.0;
    int steps = 0, updates = 0;
  };
  std::vector<Trial> trials{Trial{}};
  void on_step(const RunState&, const StepView& v) override {
    Trial& t = trials.back();
    t.value += v.info->value;
    ++t.steps;
    if (!v.info->has_update) return;
    t.kl += v.info->approx_kl;
    t.clip += v.info->clip_fraction;
    t.entropy += v.info->entropy;
    ++t.updates;
  }
  void on_trial_end(const RunState&, TrialRecord&) override { trials.emplace_back(); }
};

// The fields of trials.csv's line `line` (0: the header).
std::vector<std::string> csv_fields(const std::string& csv, int line) {
  std::size_t at = 0;
  for (int i = 0; i < line; ++i) at = csv.find('\n', at) + 1;
  const std::string text = csv.substr(at, csv.find('\n', at) - at);
  std::vector<std::string> out;
  for (std::size_t from = 0;;) {
    const std::size_t comma = text.find(',', from);
    out.push_back(text.substr(from, comma - from));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

constexpr double kCsvTolerance = 1e-6;  // trials.csv's 6 decimals

}  // namespace

TEST(RegisteredLearner, PpoColumnsComeLastWithTheMeansOfTheTrialsUpdates) {
  RunState s = start_run(rollout_config(4));
  PpoSums sums;
  s.observers.push_back(&sums);
  run_to_end(s);
  ASSERT_TRUE(io::has_ppo_columns(s.config));
  const std::string csv = io::trials_csv(s.trials, io::trial_column_set(s.config));
  const std::vector<std::string> header = csv_fields(csv, 0);
  ASSERT_GE(header.size(), 4u);
  EXPECT_EQ(
      std::vector<std::string>(header.end() - 4, header.end()),
      (std::vector<std::string>{"ppo_value_mean", "ppo_approx_kl", "ppo_clip_fraction", "ppo_entropy"}));
  int none = 0, two = 0;
  for (int t = 0; t < 4; ++t) {
    const PpoSums::Trial& h = sums.trials[static_cast<std::size_t>(t)];
    const std::vector<std::string> f = csv_fields(csv, t + 1);
    ASSERT_EQ(f.size(), header.size()) << t;
    const std::string* ppo = &f[f.size() - 4];
    EXPECT_NEAR(std::stod(ppo[0]), h.value / h.steps, kCsvTolerance) << t;
    if (h.updates == 0) {
      ++none;
      for (int k = 1; k < 4; ++k) EXPECT_EQ(ppo[k], "") << t;
      continue;
    }
    two += h.updates == 2;
    EXPECT_NEAR(std::stod(ppo[1]), h.kl / h.updates, kCsvTolerance) << t;
    EXPECT_NEAR(std::stod(ppo[2]), h.clip / h.updates, kCsvTolerance) << t;
    EXPECT_NEAR(std::stod(ppo[3]), h.entropy / h.updates, kCsvTolerance) << t;
  }
  // The run has a trial in which no update ended and one in which two did (kFirstUpdate, kSecondUpdate).
  EXPECT_GT(none, 0);
  EXPECT_GT(two, 0);
}

TEST(RegisteredLearner, PpoColumnsParseBackToTheSameRows) {
  RunState s = start_run(rollout_config(4));
  run_to_end(s);
  const experiment::TrialColumnSet set = io::trial_column_set(s.config);
  const std::string csv = io::trials_csv(s.trials, set);
  std::vector<TrialRecord> read;
  experiment::TrialColumnSet read_set;
  ASSERT_EQ(io::parse_trials_csv(csv, "trials.csv", read, read_set), "");
  EXPECT_TRUE(read_set.ppo);
  ASSERT_EQ(read.size(), 4u);
  for (const TrialRecord& r : read) EXPECT_TRUE(r.has_ppo) << r.trial;
  EXPECT_EQ(std::count_if(read.begin(), read.end(),
                          [](const TrialRecord& r) { return std::isnan(r.ppo_approx_kl); }),
            std::count_if(s.trials.begin(), s.trials.end(),
                          [](const TrialRecord& r) { return std::isnan(r.ppo_approx_kl); }));
  EXPECT_EQ(io::trials_csv(read, read_set), csv);
}

TEST(RegisteredLearner, APpoRunsCheckpointKeepsItsColumnsAndResumesToTheSameBytes) {
  const Config c = rollout_config(4);
  const experiment::TrialColumnSet set = io::trial_column_set(c);
  RunState straight = start_run(c);
  run_to_end(straight);
  RunState first = start_run(c);
  run_trial(first);
  run_trial(first);
  const std::string bytes = io::encode_checkpoint(first);
  RunState resumed = start_run(c);
  ASSERT_EQ(io::decode_checkpoint(bytes, resumed), "");
  // The records as they were, PPO's fields and the empty ones included.
  EXPECT_EQ(io::trials_csv(resumed.trials, set), io::trials_csv(first.trials, set));
  run_to_end(resumed);
  EXPECT_EQ(io::trials_csv(resumed.trials, set), io::trials_csv(straight.trials, set));
  EXPECT_EQ(io::encode_checkpoint(resumed), io::encode_checkpoint(straight));
}

TEST(RegisteredLearner, ACrbpRunsHeaderHasNoPpoColumns) {
  register_rollout();
  const ConfigResult r = config_from_overrides({});
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(io::has_ppo_columns(r.config));
  const std::string header = io::trials_csv_header(io::trial_column_set(r.config));
  EXPECT_EQ(header.find("ppo_"), std::string::npos) << header;
  EXPECT_EQ(header,
            std::string(io::kTrialsCsvHeader) + ",in_view_decoy,centred_decoy,attention_decoy,interest_mean");
  // A PPO learner under the hand-coded controller learns nothing: no PPO columns either.
  Config handcoded = rollout_config(1);
  handcoded.run.controller = "handcoded";
  EXPECT_FALSE(io::has_ppo_columns(handcoded));
}

TEST(RegisteredLearner, APpoRunsFolderStoppedAndResumedHasTheUnbrokenOnesBytes) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / ("learners-ppo-" + std::to_string(getpid()));
  fs::remove_all(root);
  Config c = rollout_config(4);
  c.run.checkpoint_every = 1;
  ASSERT_EQ(io::run_new((root / "straight").string(), c, {}).exit_code, 0);
  std::atomic<int> stop{0};
  io::SessionOptions o;
  o.stop = &stop;
  o.on_trial = [&](int done, int) {
    if (done == 2) stop = SIGTERM;
  };
  ASSERT_EQ(io::run_new((root / "stopped").string(), c, o).exit_code, 128 + SIGTERM);
  ASSERT_TRUE(fs::exists(root / "stopped" / io::kCheckpointFile));
  const io::SessionResult resumed = io::resume((root / "stopped").string(), 1, {});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.message;
  for (const char* f : {io::kTrialsFile, io::kSummaryFile, io::kNetworkFile}) {
    EXPECT_EQ(testing_support::slurp(root / "stopped" / f), testing_support::slurp(root / "straight" / f))
        << f;
  }
  io::RunFolder folder;
  ASSERT_EQ(io::read_run_folder((root / "stopped").string(), folder), "");
  ASSERT_EQ(folder.trials.size(), 4u);
  for (const TrialRecord& r : folder.trials) EXPECT_TRUE(r.has_ppo) << r.trial;
  const std::string csv = testing_support::slurp(root / "stopped" / io::kTrialsFile);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(header.ends_with(",ppo_value_mean,ppo_approx_kl,ppo_clip_fraction,ppo_entropy")) << header;
  fs::remove_all(root);
}

TEST(LearnerRegistry, OfTheBuiltInLearnersPpoAloneHasPpoColumnsAndItsRunsEndWithThem) {
  for (const char* name : {"crbp", "actor-critic", "ppo"}) {
    ASSERT_NE(find_learner(name), nullptr) << name;
    EXPECT_EQ(find_learner(name)->ppo_columns, std::string(name) == "ppo") << name;
  }
  const ConfigResult r = config_from_overrides({"learning.learner=ppo"});
  ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  ASSERT_TRUE(io::has_ppo_columns(r.config));
  EXPECT_FALSE(io::has_value_columns(r.config));  // its V is ppo_value_mean
  EXPECT_TRUE(io::trials_csv_header(io::trial_column_set(r.config))
                  .ends_with(",interest_mean,ppo_value_mean,ppo_approx_kl,ppo_clip_fraction,ppo_entropy"));
}
