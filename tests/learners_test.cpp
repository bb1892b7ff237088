// The learner registry (agent/learners.hpp): the built-in entries, and a learner defined in this file
// alone, registered from it, that a config names, the open step drives, a checkpoint carries and a resume
// continues bit for bit, as a new learner would be.

#include "autotelic/agent/learners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/network_codec.hpp"
#include "autotelic/sim/motor.hpp"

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
