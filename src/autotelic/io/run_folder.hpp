#pragma once
// The run folder's own files, written and parsed here and nowhere else: config.toml (the resolved config),
// trials.csv, summary.json, VERSION; beside them network.bin (io/network_file.hpp), recording.bin
// (io/recording_file.hpp), checkpoint.bin (io/checkpoint.hpp) and frames/ (io/frames.hpp). io/session.hpp
// runs a folder's life from start to finish; read_run_folder reads a finished one back (the report's input).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/recording.hpp"

namespace autotelic::io {

inline constexpr const char* kConfigFile = "config.toml";
inline constexpr const char* kTrialsFile = "trials.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kVersionFile = "VERSION";
inline constexpr const char* kNetworkFile = "network.bin";
inline constexpr const char* kRecordingFile = "recording.bin";
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kSeedsFile = "seeds.txt";

/// The columns of trials.csv, in order. Others may be added at the end; none is renamed.
inline constexpr const char* kTrialsCsvHeader =
    "trial,steps,score,bearing_score,visible,tss,reward_pos,reward_neg,reward_zero,tau_mean";

/// The column after the per-body ones: the mean interest of the signal per trial (BEYOND.md, Signals).
inline constexpr const char* kInterestColumn = "interest_mean";

/// The actor-critic's columns after interest_mean: the mean V(S_t, C_t) and the mean TD error per trial.
inline constexpr const char* kValueColumn = "value_mean";
inline constexpr const char* kTdErrorColumn = "td_error_mean";

/// Whether a run's trials.csv has the actor-critic's columns (learning.learner = "actor-critic").
bool has_value_columns(const experiment::Config& config);

/// The prefix of the last columns: tss_BANK for each predicted bank when the senses are more than the
/// camera alone (BEYOND.md, Senses), the mean over the trial's predicted steps of that bank's squared error.
inline constexpr const char* kBankTssPrefix = "tss_";

/// The predicted banks whose tss_BANK columns a run's trials.csv has, in P's order (none for the camera
/// alone).
std::vector<std::string> tss_bank_names(const experiment::Config& config);

/// trials.csv's text: the header and one row per trial.
std::string trials_csv(const std::vector<experiment::TrialRecord>& trials);

/// Appends the trials.csv rows of trials[from..] to `out` (no header).
void append_trials_csv_rows(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                            std::string& out);

/// The names of the bodies `config`'s world holds, in camera order: the per-body columns of trials.csv.
std::vector<std::string> body_names(const experiment::Config& config);

/// trials.csv's header with the per-body columns after the paper's: in_view_NAME, centred_NAME,
/// attention_NAME for each body (BEYOND.md, Measures per body), then interest_mean, then with
/// `value_columns` value_mean and td_error_mean.
/// Then tss_BANK for each of `tss_banks`.
std::string trials_csv_header(const std::vector<std::string>& bodies, bool value_columns = false,
                              const std::vector<std::string>& tss_banks = {});

/// trials.csv as a run writes it: the header of trials_csv_header and every column of every row.
std::string trials_csv(const std::vector<experiment::TrialRecord>& trials,
                       const std::vector<std::string>& bodies, bool value_columns = false,
                       const std::vector<std::string>& tss_banks = {});

/// The same rows as append_trials_csv_rows, with the per-body columns (rows hold bodies.size() bodies).
void append_trials_csv_rows(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                            std::string& out, const std::vector<std::string>& bodies,
                            bool value_columns = false, const std::vector<std::string>& tss_banks = {});

/// Parses trials.csv's text (`path` for messages) into `out`, trial 1 first. Returns "" or an error naming
/// path:line and, for a bad field, its column.
std::string parse_trials_csv(std::string_view text, const std::string& path,
                             std::vector<experiment::TrialRecord>& out);

/// The same, also reading the per-body columns: `bodies` receives the body names the header names (in the
/// order of their first column), and each row's body measures. A file without them gives no bodies.
std::string parse_trials_csv(std::string_view text, const std::string& path,
                             std::vector<experiment::TrialRecord>& out, std::vector<std::string>& bodies);

/// summary.json's text, one JSON object whose keys are, in order: version, seed, controller, signal, trials,
/// mean_score, mean_score_last10, final_score, best_score, best_trial. Scores are rounded to 6 decimals.
std::string summary_json(const experiment::Config& config,
                         const std::vector<experiment::TrialRecord>& trials);

/// Parses summary.json's top-level object into its keys, in file order, and each value's JSON text (a string
/// keeps its quotes; a number is written the shortest way that reads back to it). Returns "" or an error
/// naming path:line:column.
std::string parse_summary_json(std::string_view text, const std::string& path,
                               std::vector<std::pair<std::string, std::string>>& out);

/// A finished run folder as read back.
struct RunFolder {
  std::string dir;
  experiment::Config config;                                 ///< config.toml, loaded
  std::vector<std::string> bodies;                           ///< the bodies of trials.csv's per-body columns
  std::string config_toml;                                   ///< config.toml's text
  std::vector<experiment::TrialRecord> trials;               ///< trials.csv, trial 1 first
  std::vector<std::pair<std::string, std::string>> summary;  ///< summary.json: keys and their JSON texts
  std::optional<experiment::Recording> recording;            ///< recording.bin, when the run recorded trials
};

/// The run folders `args` names, in order: each argument is a run folder (it holds trials.csv or
/// summary.json) or a folder of seed-K/ run folders (all of them, by K). Returns "" or an error naming the
/// argument.
std::string find_run_folders(const std::vector<std::string>& args, std::vector<std::string>& dirs);

/// Reads the finished run folder `dir`: config.toml, trials.csv (as many rows as run.trials), summary.json
/// and, when config.toml records trials, recording.bin (the trials record.trials names, each with the step
/// count of its trials.csv row). Returns "" or an error naming the file (and line).
std::string read_run_folder(const std::string& dir, RunFolder& out);

/// "" when `dir` may receive a run (it does not exist, is empty, or `force` is set); else the reason.
std::string check_out_dir(const std::string& dir, bool force);

}  // namespace autotelic::io
