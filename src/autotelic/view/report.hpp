#pragma once
// `autotelic report`: run folders in, one self-contained HTML file out (inline SVG charts and base64 PNG
// images, no script, no network), with the paper's figures for these runs:
//   Figure 3  score per trial, trials 1-150        each seed a thin line, median and interquartile band
//   Figure 5  score per trial, all trials          across seeds, the hand-coded tracker's level
//   Figure 7  TSS per trial, beside it the mix of r (+, -, 0) and the mean temperature per trial
//   Figure 2  the arena from above: wall, developing robot and its field of view, every body, the leg path
//   Figures 4 and 6  recorded steps: camera image, prediction and error map with its centroid
// and a table of every run's summary and of the experiment's config.
//
// Runs are grouped into experiments: two runs belong to one experiment when their resolved configs are the
// same but for run.seed (so the seeds of `autotelic run --seeds` form one, and two experiments that differ in
// any key stay apart). An experiment is named after its folder (the parent of seed-K/).
//
// The run folders are read by io/run_folder.hpp; the statistics are view/report_stats.hpp's, the figures
// view/report_figures.hpp's; this file lays out the page and writes it.

#include <string>
#include <vector>

#include "autotelic/io/run_folder.hpp"

namespace autotelic::view {

/// The report's HTML for `runs` (at least one), grouped into experiments.
std::string report_html(const std::vector<io::RunFolder>& runs);

/// What write_report did.
struct ReportStatus {
  std::string error;       ///< "" when the report was written
  bool bad_input = false;  ///< the error is in the input (exit 2), not in writing the file (exit 1)
};

/// Reads the folders `args` names (io::find_run_folders, io::read_run_folder) into `runs`, checking each
/// recording against its config's banks; on bad input the status says what is wrong (bad_input set).
ReportStatus read_runs(const std::vector<std::string>& args, std::vector<io::RunFolder>& runs);

/// `autotelic report --ma5`: the header `run,trials,peak_ma5,peak_trial,first_ma5_080` and a line per run of
/// `runs`: its folder, its trials, its peak MA5 of score (view::peak_moving_average, to 6 decimals; empty
/// before trial 5) and that peak's trial, and the first trial whose MA5 reaches kLearnedLevel (0: never). A
/// world without a leg body (sim::has_leg_body) has no score: its peak is empty and both trials 0.
std::string moving_average_csv(const std::vector<io::RunFolder>& runs);

/// Reads the folders `args` names (io::find_run_folders, io::read_run_folder) and writes their report to
/// `out_path`, whole or not at all (io::write_atomic); the folder of `out_path` is made when missing.
ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path);

/// The same, also writing the comparison tables as Markdown to `tables_path` ("" for none).
ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path,
                          const std::string& tables_path);

}  // namespace autotelic::view
