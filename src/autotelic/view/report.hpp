#pragma once
// `autotelic report`: run folders in, one self-contained HTML file out (inline SVG charts and base64 PNG
// images, no script, no network), with the paper's figures for these runs:
//   Figure 3  score per trial, trials 1-150        each seed a thin line, median and interquartile band
//   Figure 5  score per trial, all trials          across seeds, the hand-coded tracker's level
//   Figure 7  TSS per trial, beside it the mix of r (+, -, 0) and the mean temperature per trial
//   Figure 2  the arena from above: wall, developing robot and its field of view, decoys, the decoy's path
//   Figures 4 and 6  recorded steps: camera image, prediction and error map with its centroid
// and a table of every run's summary and of the experiment's config.
//
// Runs are grouped into experiments: two runs belong to one experiment when their resolved configs are the
// same but for run.seed (so the seeds of `autotelic run --seeds` form one, and two experiments that differ in
// any key stay apart). An experiment is named after its folder (the parent of seed-K/).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/recording.hpp"

namespace autotelic::view {

/// One run folder as the report reads it.
struct RunFolder {
  std::string dir;
  experiment::Config config;
  std::string config_toml;                                   ///< config.toml's text
  std::vector<experiment::TrialRecord> trials;                           ///< trials.csv, trial 1 first
  std::vector<std::pair<std::string, std::string>> summary;  ///< summary.json: top-level keys, raw values
  std::optional<experiment::Recording> recording;                        ///< recording.bin, when the run recorded trials
};

/// The run folders `args` name, in order: each argument is a run folder (it holds trials.csv) or a folder of
/// seed-K/ run folders (all of them, by K). Returns "" or an error naming the argument.
std::string find_run_folders(const std::vector<std::string>& args, std::vector<std::string>& dirs);

/// Parses trials.csv's text (`path` for messages). Returns "" or an error naming path:line and the column.
std::string parse_trials_csv(std::string_view text, const std::string& path, std::vector<experiment::TrialRecord>& out);

/// Parses summary.json's top-level object into keys and raw value texts. Returns "" or path:line: error.
std::string parse_summary_json(std::string_view text, const std::string& path,
                               std::vector<std::pair<std::string, std::string>>& out);

/// Reads the run folder `dir`: config.toml, trials.csv, summary.json and, when config.toml records trials,
/// recording.bin. Returns "" or an error naming the file (and line).
std::string read_run_folder(const std::string& dir, RunFolder& out);

/// The report's HTML for `runs` (at least one), grouped into experiments.
std::string report_html(const std::vector<RunFolder>& runs);

/// What write_report did.
struct ReportStatus {
  std::string error;       ///< "" when the report was written
  bool bad_input = false;  ///< the error is in the input (exit 2), not in writing the file (exit 1)
};

/// Reads the folders `args` names and writes their report to `out_path`, whole or not at all (a temporary
/// sibling file renamed into place).
ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path);

}  // namespace autotelic::view
