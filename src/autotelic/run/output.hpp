#pragma once
// The run folder: config.toml (the resolved config), trials.csv, summary.json, VERSION, network.bin (the
// trained network, learner runs) and frames/*.png.
// A folder is written whole or not at all: everything goes to a sibling temporary folder first, which is
// renamed into place at the end.

#include <string>
#include <vector>

#include "autotelic/core/image.hpp"
#include "autotelic/run/config.hpp"
#include "autotelic/run/experiment.hpp"
#include "autotelic/run/measures.hpp"

namespace autotelic::run {

/// The columns of trials.csv, in order. Others may be added at the end; none is renamed.
inline constexpr const char* kTrialsCsvHeader =
    "trial,steps,score,bearing_score,visible,tss,reward_pos,reward_neg,reward_zero,tau_mean";

/// trials.csv's text: the header and one row per trial.
std::string trials_csv(const std::vector<TrialRecord>& trials);

/// Appends the trials.csv rows of trials[from..] to `out` (no header).
void append_trials_csv_rows(const std::vector<TrialRecord>& trials, std::size_t from, std::string& out);

/// summary.json's text: seed, version, the trial count and the run's final figures.
std::string summary_json(const Config& config, const std::vector<TrialRecord>& trials);

/// Writes `image` (values 0..1) as an 8-bit gray PNG, each cell `scale` x `scale` pixels. Returns "" or an
/// error.
std::string write_png(const std::string& path, const core::Image& image, int scale);

/// "" when `dir` may receive a run (it does not exist, is empty, or `force` is set); else the reason.
std::string check_out_dir(const std::string& dir, bool force);

/// Writes the whole run folder `dir` (replacing it when it exists). Returns "" or an error.
std::string write_run_folder(const std::string& dir, const Config& config, const RunResult& result);

}  // namespace autotelic::run
