// An agent run's folder (io/agent_run.hpp): the columns of a C++ run of the world then the agent's, rows
// appended whole, a folder read back by read_run_folder, appended to after a kill, and the refusals.

#include "autotelic/io/agent_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"

using namespace autotelic;
using experiment::TrialRecord;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("agent-run-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A config of `file` in configs/ (the paper's world for ""), `trials` trials.
experiment::Config config_of(const std::string& file, int trials) {
  const std::vector<std::string> overrides = {"run.trials=" + std::to_string(trials)};
  const experiment::ConfigResult r =
      file.empty() ? experiment::load_config_text("", "<defaults>", overrides)
                   : experiment::load_config(std::string(AUTOTELIC_CONFIGS) + "/" + file, overrides);
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.config;
}

// An episode's row of `config`'s world, as the env writes it (its bodies and, with drives, the drives').
TrialRecord episode(const experiment::Config& config, int steps, double score) {
  const experiment::TrialColumnSet set = io::agent_column_set(config);
  TrialRecord r;
  r.steps = steps;
  r.score = score;
  r.visible = 0.5;
  r.bodies = static_cast<int>(set.bodies.size());
  r.banks = static_cast<int>(set.tss_banks.size());
  r.has_drives = set.drives;
  return r;
}

io::AgentInfo agent_info(std::vector<std::string> columns = {"loss"}) {
  return {"test-agent", "drives=1,prediction-error=0.1", "none", 4, std::move(columns), {{"lr", "0.001"}}};
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST(AgentRun, HeaderIsACppRunsOfTheWorldThenEnvGlobalStepAndTheAgents) {
  for (const std::string file : {"", "homeostasis.toml", "sonar.toml"}) {
    experiment::Config config = config_of(file, 1);
    config.run.controller = "handcoded";  // a C++ run of the world with no learner's columns
    const std::string cpp = io::trials_csv_header(io::trial_column_set(config));
    EXPECT_EQ(io::agent_trials_header(io::agent_column_set(config), {"loss", "lr"}),
              cpp + ",env,global_step,loss,lr")
        << file;
  }
}

TEST(AgentRun, TheLearnersColumnsAreTheAgentsOwnNotTheWorlds) {
  experiment::Config config = config_of("", 1);
  config.learning.learner = "actor-critic";
  const experiment::TrialColumnSet set = io::agent_column_set(config);
  EXPECT_FALSE(set.value);
  EXPECT_FALSE(set.ppo);
  EXPECT_TRUE(set.mix_parts.empty());
}

TEST(AgentRun, BadColumnNamesAreRefusedByName) {
  const experiment::TrialColumnSet set = io::agent_column_set(config_of("homeostasis.toml", 1));
  for (const std::string bad : {"", "score", "energy_mean", "env", "global_step", "attention_x", "tss_camera",
                                "interest_loss", "in_view_a", "centred_b", "a b", "a,b", "1st", "quo\"te"}) {
    const std::string e = io::check_agent_column(bad, set);
    EXPECT_TRUE(contains(e, "agent column \"" + bad + "\"")) << bad << ": " << e;
  }
  for (const std::string good : {"loss", "episode_return", "_x", "pg_loss2", "trials"})
    EXPECT_EQ(io::check_agent_column(good, set), "") << good;
}

TEST(AgentRun, AFolderOfRowsIsReadBackAsARunFolderWithItsAgent) {
  const fs::path dir = scratch("read") / "run";
  const experiment::Config config = config_of("homeostasis.toml", 1000);
  io::AgentRunWriter w;
  ASSERT_EQ(w.open(dir.string(), config, agent_info()), "");
  const double loss[] = {0.25};
  for (int k = 0; k < 3; ++k) ASSERT_EQ(w.append(episode(config, 360, 0.0), k % 4, 1440 * (k + 1), loss), "");
  EXPECT_FALSE(fs::exists(dir / io::kSummaryFile));
  ASSERT_EQ(w.close(), "");
  io::RunFolder f;
  ASSERT_EQ(io::read_run_folder(dir.string(), f), "");
  EXPECT_EQ(f.trials.size(), 3u);
  EXPECT_EQ(f.config.run.trials, 3);
  EXPECT_EQ(f.bodies, (std::vector<std::string>{"decoy", "food1", "food2", "food3"}));
  ASSERT_TRUE(f.agent.has_value());
  EXPECT_EQ(*f.agent, agent_info());
  EXPECT_FALSE(f.recording.has_value());
  EXPECT_TRUE(f.trials[2].has_drives);
  EXPECT_EQ(f.trials[2].trial, 3);
  const std::string csv = slurp(dir / io::kTrialsFile);
  EXPECT_TRUE(contains(csv, ",2,4320,0.250000\n")) << csv;
  const std::string summary = slurp(dir / io::kSummaryFile);
  EXPECT_TRUE(contains(summary, "\"controller\": \"test-agent\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"signal\": \"drives=1,prediction-error=0.1\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"mean_score\": null")) << summary;  // no leg body
}

TEST(AgentRun, ANaNAgentValueIsAnEmptyField) {
  const fs::path dir = scratch("nan") / "run";
  const experiment::Config config = config_of("", 1);
  io::AgentRunWriter w;
  ASSERT_EQ(w.open(dir.string(), config, agent_info({"a", "b"})), "");
  const double values[] = {kNaN, 1.5};
  ASSERT_EQ(w.append(episode(config, 300, 0.5), 0, 4, values), "");
  const std::string csv = slurp(dir / io::kTrialsFile);
  EXPECT_TRUE(csv.ends_with(",0,4,,1.500000\n")) << csv;
  const double one[] = {1.0};
  EXPECT_TRUE(contains(w.append(episode(config, 300, 0.5), 0, 8, one), "1 agent values for 2"));
}

TEST(AgentRun, AnUnfinishedFolderIsAppendedToAfterItsLastWholeRowAndEndsAsAnUnbrokenOne) {
  const experiment::Config config = config_of("", 1);
  const double loss[] = {0.5};
  const fs::path base = scratch("append");
  const fs::path unbroken = base / "unbroken", broken = base / "broken";
  {
    io::AgentRunWriter w;
    ASSERT_EQ(w.open(unbroken.string(), config, agent_info()), "");
    for (int k = 0; k < 4; ++k)
      ASSERT_EQ(w.append(episode(config, 300, 0.1 * k + 1e-7), k, 10 * k, loss), "");
    ASSERT_EQ(w.close(), "");
  }
  {
    io::AgentRunWriter w;  // dropped without close: as a killed recorder leaves it
    ASSERT_EQ(w.open(broken.string(), config, agent_info()), "");
    for (int k = 0; k < 2; ++k)
      ASSERT_EQ(w.append(episode(config, 300, 0.1 * k + 1e-7), k, 10 * k, loss), "");
  }
  std::ofstream(broken / io::kTrialsFile, std::ios::app) << "3,300,0.2";  // a row cut in its write
  io::AgentRunWriter w;
  ASSERT_EQ(w.open(broken.string(), config, agent_info()), "");
  EXPECT_EQ(w.rows(), 2);
  EXPECT_EQ(w.last_global_step(), 10);
  for (int k = 2; k < 4; ++k) ASSERT_EQ(w.append(episode(config, 300, 0.1 * k + 1e-7), k, 10 * k, loss), "");
  ASSERT_EQ(w.close(), "");
  for (const char* f : {io::kTrialsFile, io::kSummaryFile, io::kConfigFile, io::kAgentFile})
    EXPECT_EQ(slurp(broken / f), slurp(unbroken / f)) << f;
}

TEST(AgentRun, AFinishedFolderIsRefusedByName) {
  const fs::path dir = scratch("finished") / "run";
  const experiment::Config config = config_of("", 1);
  const double loss[] = {0.5};
  {
    io::AgentRunWriter w;
    ASSERT_EQ(w.open(dir.string(), config, agent_info()), "");
    ASSERT_EQ(w.append(episode(config, 300, 0.5), 0, 4, loss), "");
    ASSERT_EQ(w.close(), "");
  }
  const std::string before = slurp(dir / io::kTrialsFile);
  io::AgentRunWriter again;
  const std::string e = again.open(dir.string(), config, agent_info());
  EXPECT_TRUE(contains(e, dir.string() + ": a finished run folder")) << e;
  EXPECT_EQ(slurp(dir / io::kTrialsFile), before);
}

TEST(AgentRun, AnotherConfigAgentOrFolderIsRefusedAndLeftAlone) {
  const fs::path base = scratch("other");
  const fs::path dir = base / "run";
  const experiment::Config config = config_of("", 1);
  {
    io::AgentRunWriter w;
    ASSERT_EQ(w.open(dir.string(), config, agent_info()), "");
  }
  const std::string before = slurp(dir / io::kTrialsFile);
  experiment::Config other = config;
  other.world.wall_radius_m = 2.5;
  io::AgentRunWriter w;
  EXPECT_TRUE(contains(w.open(dir.string(), other, agent_info()), "another config"))
      << w.open(dir.string(), other, agent_info());
  EXPECT_TRUE(contains(w.open(dir.string(), config, agent_info({"other"})), "another agent"));
  io::AgentInfo other_settings = agent_info();
  other_settings.settings[0].second = "0.01";
  EXPECT_TRUE(contains(w.open(dir.string(), config, other_settings), "another agent"));
  experiment::Config more_trials = config;
  more_trials.run.trials = 7;  // run.trials is the rows: not compared
  EXPECT_EQ(w.open(dir.string(), more_trials, agent_info()), "");
  EXPECT_EQ(slurp(dir / io::kTrialsFile), before);

  const fs::path cpp = base / "cpp";
  experiment::Config c = config_of("", 1);
  ASSERT_EQ(io::run_new(cpp.string(), c, {}).exit_code, 0);
  io::AgentRunWriter on_cpp;
  EXPECT_TRUE(contains(on_cpp.open(cpp.string(), config, agent_info()), "a finished run folder"));
  fs::remove(cpp / io::kSummaryFile);
  EXPECT_TRUE(contains(on_cpp.open(cpp.string(), config, agent_info()), "not an unfinished agent run"));
}

TEST(AgentRun, BadInputLeavesNoFolder) {
  const fs::path base = scratch("bad");
  const experiment::Config config = config_of("", 1);
  io::AgentRunWriter w;
  EXPECT_TRUE(
      contains(w.open((base / "a").string(), config, agent_info({"score"})), "agent column \"score\""));
  EXPECT_TRUE(contains(w.open((base / "b").string(), config, agent_info({"x", "x"})), "named twice"));
  std::ofstream(base / "file") << "x";
  EXPECT_TRUE(contains(w.open((base / "file" / "c").string(), config, agent_info()), "cannot create"));
  EXPECT_TRUE(contains(w.open("", config, agent_info()), "run_dir"));
  EXPECT_TRUE(contains(w.open((base / "file").string(), config, agent_info()), "not a folder"));
  EXPECT_FALSE(w.is_open());
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(base)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"file"});
}

TEST(AgentRun, AFolderWithoutRowsIsNotFinished) {
  const fs::path dir = scratch("empty") / "run";
  io::AgentRunWriter w;
  ASSERT_EQ(w.open(dir.string(), config_of("", 1), agent_info()), "");
  EXPECT_TRUE(contains(w.close(), "no finished episode"));
  EXPECT_FALSE(fs::exists(dir / io::kSummaryFile));
  EXPECT_EQ(first_line(slurp(dir / io::kTrialsFile)) + "\n", slurp(dir / io::kTrialsFile));
}

TEST(AgentJson, IsReadBackAsWrittenAndABadOneIsRefusedByName) {
  io::AgentInfo info = agent_info({"a", "b"});
  info.settings.push_back({"hidden", "64"});
  io::AgentInfo back;
  ASSERT_EQ(io::parse_agent_json(io::agent_json(info), "agent.json", back), "");
  EXPECT_EQ(back, info);
  const std::string fields = R"("agent": "x", "reward": "score", "reward_scale": "none", )";
  for (const std::string& bad :
       {std::string(R"({"agent": 1})"), std::string("[]"), std::string("{"),
        "{" + fields + R"("num_envs": 0, "columns": []})", "{" + fields + R"("num_envs": 2, "columns": [1]})",
        "{" + fields + R"("num_envs": 2, "columns": [], "settings": {"a": 1}})"}) {
    const std::string e = io::parse_agent_json(bad, "dir/agent.json", back);
    EXPECT_TRUE(e.starts_with("dir/agent.json:")) << bad << ": " << e;
  }
}

TEST(AgentRun, ABadAgentJsonIsNamedWhenTheFolderIsRead) {
  const fs::path dir = scratch("bad-json") / "run";
  const experiment::Config config = config_of("", 1);
  io::AgentRunWriter w;
  ASSERT_EQ(w.open(dir.string(), config, agent_info()), "");
  const double loss[] = {0.5};
  ASSERT_EQ(w.append(episode(config, 300, 0.5), 0, 4, loss), "");
  ASSERT_EQ(w.close(), "");
  std::ofstream(dir / io::kAgentFile) << "{\"agent\": ";
  io::RunFolder f;
  const std::string e = io::read_run_folder(dir.string(), f);
  EXPECT_TRUE(contains(e, (dir / io::kAgentFile).string() + ":")) << e;
}
