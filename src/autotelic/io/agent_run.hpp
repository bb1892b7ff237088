#pragma once
// The run folder of an agent written elsewhere (Python's RunRecorder over VectorArenaEnv): one folder per
// agent run (one agent seed, all its envs), readable by `autotelic report` and `sweep aggregate` beside the
// C++ runs. It holds config.toml (the env's world; record.trials none), VERSION, agent.json (the agent, its
// reward, its columns) and trials.csv: the world's columns as a C++ run of that world has them
// (io::agent_column_set), then env, global_step and the agent's own columns, one row per finished episode in
// the order the episodes end. Each row is appended by one write: a kill leaves whole rows (a row cut by a
// kill inside its write is dropped when the folder is opened again). Closing writes config.toml with
// run.trials = the rows, then summary.json, which marks the folder finished.

#include <span>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/trial_columns.hpp"
#include "autotelic/io/run_folder.hpp"

namespace autotelic::io {

/// "" when `name` may be an agent's own column of trials.csv: letters, digits and _ (starting with a letter
/// or _), not a column of `columns`, not env or global_step, and not read by the trials.csv parser as a
/// column of its own (no in_view_, centred_, attention_, tss_ or interest_ prefix); else why not, naming it.
std::string check_agent_column(const std::string& name, const experiment::TrialColumnSet& columns);

/// trials.csv's header of an agent run: trials_csv_header(columns), env, global_step, then `agent_columns`.
std::string agent_trials_header(const experiment::TrialColumnSet& columns,
                                const std::vector<std::string>& agent_columns);

/// An agent run's folder, open for rows. A class: it holds the file it appends to, and the rows so far for
/// summary.json.
class AgentRunWriter {
 public:
  AgentRunWriter() = default;
  ~AgentRunWriter();
  AgentRunWriter(const AgentRunWriter&) = delete;
  AgentRunWriter& operator=(const AgentRunWriter&) = delete;

  /// Opens `dir` for `info`'s agent in `config`'s world (its run.seed the agent's seed). A folder that does
  /// not exist or is empty is made whole (config.toml, VERSION, agent.json, trials.csv's header) or not at
  /// all; an unfinished agent run of the same config (run.trials aside) and the same agent.json goes on
  /// after its last whole row. Returns "" or an error naming `dir` (or the file and line) and why: a
  /// finished run folder, another config or agent, a folder that is not an agent run, a bad column name.
  /// Nothing is written then.
  std::string open(const std::string& dir, const experiment::Config& config, const AgentInfo& info);

  /// Appends one finished episode's row: `row`'s world columns (its trial set to the row's number, from 1),
  /// `env`, `global_step` and one value per agent column (NaN: an empty field; 6 decimals), in one write.
  /// Returns "" or an error naming the file; after a failed write the writer is closed (open the folder
  /// again to go on: it drops a row cut in its write).
  std::string append(const experiment::TrialRecord& row, int env, long long global_step,
                     std::span<const double> agent_values);

  /// config.toml with run.trials = rows() (at least 1), then summary.json: the folder is finished. Returns
  /// "" or an error naming the file; a folder without rows is refused (a run folder has trials).
  std::string close();

  bool is_open() const { return fd_ >= 0; }
  int rows() const { return static_cast<int>(trials_.size()); }
  /// The global_step of the last row (0 without rows): where an agent that goes on counts from.
  long long last_global_step() const { return last_global_step_; }
  const experiment::TrialColumnSet& columns() const { return columns_; }
  const std::string& dir() const { return dir_; }

 private:
  int fd_ = -1;
  std::string dir_;
  experiment::Config config_;
  AgentInfo info_;
  experiment::TrialColumnSet columns_;
  std::vector<experiment::TrialRecord> trials_;
  long long last_global_step_ = 0;
  std::string line_;  ///< the row being written (reused)
};

}  // namespace autotelic::io
