#pragma once
// The run folder's own files, written and parsed here and nowhere else: config.toml (the resolved config),
// trials.csv, summary.json, VERSION; beside them network.bin (io/network_file.hpp), recording.bin
// (io/recording_file.hpp), checkpoint.bin (io/checkpoint.hpp) and frames/ (io/frames.hpp). io/session.hpp
// runs a folder's life from start to finish.

#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"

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

/// trials.csv's text: the header and one row per trial.
std::string trials_csv(const std::vector<experiment::TrialRecord>& trials);

/// Appends the trials.csv rows of trials[from..] to `out` (no header).
void append_trials_csv_rows(const std::vector<experiment::TrialRecord>& trials, std::size_t from,
                            std::string& out);

/// summary.json's text: seed, version, the trial count and the run's final figures.
std::string summary_json(const experiment::Config& config, const std::vector<experiment::TrialRecord>& trials);

/// "" when `dir` may receive a run (it does not exist, is empty, or `force` is set); else the reason.
std::string check_out_dir(const std::string& dir, bool force);

}  // namespace autotelic::io
