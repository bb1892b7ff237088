#pragma once
// The report's statistics: quantiles across seeds (median and interquartile range per trial), consecutive
// trials averaged down to a few hundred points, the moving average that says a seed has learned, and the
// grouping of run folders into experiments (runs whose resolved configs are the same but for run.seed).

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "autotelic/experiment/measures.hpp"
#include "autotelic/io/run_folder.hpp"

namespace autotelic::view {

/// A measure with no value (no seed has the trial, or a column left empty, e.g. tss of the tracker).
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// A seed has learned when the 5-trial moving average of its score reaches this (docs/).
inline constexpr double kLearnedLevel = 0.80;
/// The trials of that moving average.
inline constexpr int kMovingAverageTrials = 5;

/// One of the paper's per-trial measures: a column of trials.csv (&TrialRecord::score, ::tss, ...).
using Measure = double experiment::TrialRecord::*;

/// The p-quantile (0 <= p <= 1) of `v` (not empty), interpolated linearly between order statistics (type 7
/// of Hyndman and Fan, R's default): p = 0.5 is the median. Sorts `v`.
double quantile(std::vector<double>& v, double p);

/// The mean of the values of `v` that are not NaN; kNoValue when there are none.
double mean_of(const std::vector<double>& v);

/// Per trial, across seeds: the lower quartile, median and upper quartile of a measure (kNoValue where no
/// seed has a value).
struct Spread {
  std::vector<double> q1, median, q3;
};

/// The spread of `measure` over trials 1..`trials` of `runs`; a run shorter than `trials` counts where it
/// has rows, and NaN values are left out.
Spread spread(const std::vector<const io::RunFolder*>& runs, int trials, Measure measure);

/// A per-trial value of a record that may be a body's (`body` an index into its bodies; measures of the
/// whole trial ignore it); kNoValue where there is none.
using BodyMeasure = double (*)(const experiment::TrialRecord& record, int body);

/// As spread of a Measure, of value(record, body).
Spread spread(const std::vector<const io::RunFolder*>& runs, int trials, BodyMeasure value, int body);

/// Body `body`'s attention share in the trial of `record`; kNoValue when the record has no such body.
double attention_of(const experiment::TrialRecord& record, int body);

/// Points of a chart: x the mean trial number of each bin, y its mean value.
struct Binned {
  std::vector<double> x, y;
};

/// The means of `bin` consecutive values of v[0..n) (NaNs left out; a bin of NaNs only gives kNoValue), x
/// the mean trial number (trials from 1) of each bin. The last bin may be shorter.
Binned bin_means(const std::vector<double>& v, int n, int bin);

/// `measure` of every trial of `run`, trial 1 first.
std::vector<double> column(const io::RunFolder& run, Measure measure);

/// MA5, the one definition the report, `autotelic report --ma5` and the scripts share: the moving average of
/// `v` over full windows of kMovingAverageTrials trials. Element i (trial i + 1) is the mean of trials
/// i + 2 - kMovingAverageTrials .. i + 1; it is kNoValue before trial kMovingAverageTrials (no full window)
/// and where a window holds a NaN.
std::vector<double> moving_average(const std::vector<double>& v);

/// The first trial (from 1, at least kMovingAverageTrials) whose MA5 of score reaches `level`, or 0 when
/// none does (a run of fewer than kMovingAverageTrials trials has none).
int first_moving_average_at(const io::RunFolder& run, double level);

/// The highest MA5 of score and its trial (the first of equals); trial 0 and kNoValue for a run of fewer
/// than kMovingAverageTrials trials.
struct MovingAveragePeak {
  double value = kNoValue;
  int trial = 0;
};

/// The MA5 peak of score over trials 1..`last_trial` of `run` (0: all its trials).
MovingAveragePeak peak_moving_average(const io::RunFolder& run, int last_trial = 0);

/// The runs of one experiment.
struct Group {
  std::string name;                        ///< the folder's name (the parent of seed-K/)
  std::string description;                 ///< the controller and signal in words
  bool handcoded = false;                  ///< the hand-coded tracker's runs
  bool scored = true;                      ///< the world has a leg body (sim::has_leg_body): a score
  const io::AgentInfo* agent = nullptr;    ///< an agent written elsewhere ran them (agent.json); not owned
  std::vector<const io::RunFolder*> runs;  ///< in the order given; not owned
  int trials = 0;                          ///< trials of the longest run
};

/// The experiment's name of the run folder `dir`: the parent's name of a seed-K/ folder, else its own.
std::string folder_name(const std::string& dir);

/// The controller and signal of `config` in words (the signal's own summary from learn's registry).
std::string describe(const experiment::Config& config);

/// An agent run's agent and reward in words (agent.json), as describe gives a C++ run's.
std::string describe(const io::AgentInfo& agent);

/// `runs` grouped into experiments, in the order of each experiment's first run: two runs are in one when
/// their resolved configs are the same but for run.seed. The groups point into `runs`.
std::vector<Group> group_runs(const std::vector<io::RunFolder>& runs);

/// The run of `group` (not empty) whose mean score is the median of its runs' (the lower of the two middle
/// ones, then the lower seed): the paper shows "a representative run".
const io::RunFolder& representative(const Group& group);

}  // namespace autotelic::view
