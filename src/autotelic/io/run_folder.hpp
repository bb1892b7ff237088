#pragma once
// The run folder's own files, written and parsed here and nowhere else: config.toml (the resolved config),
// trials.csv, summary.json, VERSION; beside them network.bin (io/network_file.hpp), recording.bin
// (io/recording_file.hpp), checkpoint.bin (io/checkpoint.hpp) and frames/ (io/frames.hpp). io/session.hpp
// runs a folder's life from start to finish; read_run_folder reads a finished one back (the report's input).
// An agent written elsewhere (Python's RunRecorder, io/agent_run.hpp) writes a run folder too: config.toml,
// VERSION, trials.csv with its own columns at the end, agent.json (who it is) and summary.json.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/recording.hpp"
#include "autotelic/experiment/trial_columns.hpp"

namespace autotelic::io {

inline constexpr const char* kConfigFile = "config.toml";
inline constexpr const char* kTrialsFile = "trials.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kVersionFile = "VERSION";
inline constexpr const char* kNetworkFile = "network.bin";
inline constexpr const char* kRecordingFile = "recording.bin";
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kSeedsFile = "seeds.txt";
/// One line per resume by a build of another version than VERSION's (docs/reference/files.md).
inline constexpr const char* kResumedLogFile = "resumed.log";
/// An agent run's own file (io/agent_run.hpp): the agent, its reward and its columns.
inline constexpr const char* kAgentFile = "agent.json";

/// The paper's columns of trials.csv, every file's first (experiment::kCsvGroups' first kPaperGroups groups).
/// Others follow (experiment/trial_columns.hpp); more may be added at the end; none is renamed.
inline constexpr const char* kTrialsCsvHeader =
    "trial,steps,score,bearing_score,visible,tss,reward_pos,reward_neg,reward_zero,tau_mean";

/// Whether a run's trials.csv has value_mean and td_error_mean: its learner's entry has them (the
/// actor-critic's; agent/learners.hpp).
bool has_value_columns(const experiment::Config& config);

/// Whether a run's trials.csv has ppo_value_mean, ppo_approx_kl, ppo_clip_fraction and ppo_entropy: its
/// controller learns and its learner's entry has ppo_columns (experiment::has_ppo_measures).
bool has_ppo_columns(const experiment::Config& config);

/// The predicted banks whose tss_BANK columns a run's trials.csv has, in P's order (none for the camera
/// alone).
std::vector<std::string> tss_bank_names(const experiment::Config& config);

/// The names of the bodies `config`'s world holds, in camera order: the per-body columns of trials.csv.
std::vector<std::string> body_names(const experiment::Config& config);

/// The columns an agent run (io/agent_run.hpp) has of trials.csv for `config`'s world: those of
/// trial_column_set(config) but the learner's (value_mean, td_error_mean, PPO's, a mixed signal's parts),
/// which an agent written elsewhere has none of: the paper's, the bodies', interest_mean, tss_BANK and,
/// with drives, the drives'.
experiment::TrialColumnSet agent_column_set(const experiment::Config& config);

/// The columns of `config`'s run's trials.csv: its bodies, interest_mean, the actor-critic's when it has
/// them, its predicted banks; the drives' columns when `drives`; interest_NAME for each of `mix_parts` (the
/// parts of a mixed signal, in the mix's order); PPO's when its learner has them (has_ppo_columns).
experiment::TrialColumnSet trial_column_set(const experiment::Config& config, bool drives,
                                            const std::vector<std::string>& mix_parts);

/// The same with what `config` says of them: the drives' columns for a mobile robot or drives on
/// (experiment::has_drive_measures), interest_NAME for each part of learning.signal = "mix".
experiment::TrialColumnSet trial_column_set(const experiment::Config& config);

/// The parts of `config`'s mixed signal, in the mix's order (none unless learning.signal is "mix").
std::vector<std::string> mix_part_names(const experiment::Config& config);

/// trials.csv's header for column set `columns`: the paper's columns, then in_view_NAME, centred_NAME,
/// attention_NAME for each body (docs/how-to/run-folder.md), interest_mean, value_mean and
/// td_error_mean, tss_BANK for each bank, the drives' energy_mean, energy_min, starving, bumps, meals,
/// distance_m, restless_mean, interest_NAME for each part of a mixed signal, and ppo_value_mean,
/// ppo_approx_kl, ppo_clip_fraction, ppo_entropy, as far as `columns` has them (experiment::kCsvGroups).
std::string trials_csv_header(const experiment::TrialColumnSet& columns);

/// trials.csv as a run writes it: the header of trials_csv_header and every column of every row. A row
/// with fewer bodies than the header writes 0 for the others; fewer banks or parts, empty fields.
std::string trials_csv(const std::vector<experiment::TrialRecord>& trials,
                       const experiment::TrialColumnSet& columns);

/// The same rows from trials[from..] appended to `out` (no header).
void append_trials_csv_rows(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                            std::string& out, const experiment::TrialColumnSet& columns);

/// trials.csv with the paper's columns only (kTrialsCsvHeader): the golden runs' hashes.
std::string trials_csv(const std::vector<experiment::TrialRecord>& trials);

/// The rows of that from trials[from..], appended to `out`.
void append_trials_csv_rows(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                            std::string& out);

/// Parses trials.csv's text (`path` for messages) into `out`, trial 1 first, and `columns` as its header
/// names them (unknown columns are ignored). Returns "" or an error naming path:line and, for a bad field,
/// its column. A file without a group's columns leaves that group unset in every row.
std::string parse_trials_csv(std::string_view text, const std::string& path,
                             std::vector<experiment::TrialRecord>& out, experiment::TrialColumnSet& columns);

/// The same, keeping of the header only the body names (in the order of their first column).
std::string parse_trials_csv(std::string_view text, const std::string& path,
                             std::vector<experiment::TrialRecord>& out, std::vector<std::string>& bodies);

/// The same without the header's names.
std::string parse_trials_csv(std::string_view text, const std::string& path,
                             std::vector<experiment::TrialRecord>& out);

/// summary.json's text, one JSON object whose keys are, in order: version, seed, controller, signal, trials,
/// mean_score, mean_score_last10, final_score, best_score, best_trial. Scores are rounded to 6 decimals. A
/// world without a leg body (sim::has_leg_body) has no score: those five are null.
std::string summary_json(const experiment::Config& config,
                         const std::vector<experiment::TrialRecord>& trials);

/// Parses summary.json's top-level object into its keys, in file order, and each value's JSON text (a string
/// keeps its quotes; a number is written the shortest way that reads back to it). Returns "" or an error
/// naming path:line:column.
std::string parse_summary_json(std::string_view text, const std::string& path,
                               std::vector<std::pair<std::string, std::string>>& out);

/// The keys config.toml's `text` (`path` for messages) names, as experiment::key_values names them:
/// "table.key" (a dotted key in a table, "signal.mix.drives", joined the same way), a body's "body.NAME.key",
/// a key outside every table by itself. Returns "" or the parse error naming path:line.
std::string config_toml_keys(std::string_view text, const std::string& path, std::vector<std::string>& out);

/// The line `dir`'s resumed.log gains when this build (`version`) resumes a folder that VERSION says was
/// started by `started_by`, after `trials_done` trials: "after trial N: resumed by autotelic VERSION, the
/// folder was started by autotelic STARTED_BY; its files may differ from an unbroken run's".
std::string resumed_log_line(int trials_done, const std::string& version, const std::string& started_by);

/// agent.json: an agent written elsewhere that wrote a run folder (io/agent_run.hpp).
struct AgentInfo {
  std::string name;                   ///< the agent as its author names it ("ppo_arena.py")
  std::string reward;                 ///< the env's reward as text ("score", "drives=1,prediction-error=0.1")
  std::string reward_scale = "none";  ///< the env's reward scaling (learn/reward.hpp)
  int num_envs = 1;                   ///< the envs of one agent run (one seed; not independent replicates)
  std::vector<std::string> columns;   ///< the agent's own columns of trials.csv, after env and global_step
  /// The agent's own settings (its hyperparameters), name and value as text, in the agent's order: runs of
  /// one experiment share them (the report groups by them as by the config).
  std::vector<std::pair<std::string, std::string>> settings;
  bool operator==(const AgentInfo&) const = default;
};

/// The columns of trials.csv that every agent run has after the world's, before the agent's own: the env
/// whose episode the row is and the env steps taken so far (all envs together) when it ended.
inline constexpr const char* kAgentRunColumns[] = {"env", "global_step"};

/// agent.json's text: one JSON object whose keys are, in order: agent, reward, reward_scale, num_envs,
/// columns (an array of names), settings (an object of names to strings).
std::string agent_json(const AgentInfo& info);

/// Parses agent.json's text (`path` for messages) into `out`. Returns "" or an error naming path (and
/// line:column, or the key).
std::string parse_agent_json(std::string_view text, const std::string& path, AgentInfo& out);

/// A finished run folder as read back.
struct RunFolder {
  std::string dir;
  experiment::Config config;                                 ///< config.toml, loaded
  std::vector<std::string> bodies;                           ///< the bodies of trials.csv's per-body columns
  std::vector<std::string> mix_parts;                        ///< the parts of its interest_NAME columns
  std::string config_toml;                                   ///< config.toml's text
  std::vector<experiment::TrialRecord> trials;               ///< trials.csv, trial 1 first
  std::vector<std::pair<std::string, std::string>> summary;  ///< summary.json: keys and their JSON texts
  std::optional<experiment::Recording> recording;            ///< recording.bin, when the run recorded trials
  std::optional<AgentInfo>
      agent;  ///< agent.json: an agent written elsewhere ran it (no recording, no network)
};

/// The run folders `args` names, in order: each argument is a run folder (it holds trials.csv or
/// summary.json) or a folder of seed-K/ run folders (all of them, by K). Returns "" or an error naming the
/// argument.
std::string find_run_folders(const std::vector<std::string>& args, std::vector<std::string>& dirs);

/// Reads the finished run folder `dir`: config.toml, trials.csv (as many rows as run.trials), summary.json,
/// agent.json when there is one (an agent run) and, when config.toml records trials, recording.bin (the trials record.trials names, each with the step
/// count of its trials.csv row). Returns "" or an error naming the file (and line).
std::string read_run_folder(const std::string& dir, RunFolder& out);

/// "" when `dir` may receive a run (it does not exist, is empty, or `force` is set); else the reason.
std::string check_out_dir(const std::string& dir, bool force);

}  // namespace autotelic::io
