#pragma once
// `autotelic sweep aggregate`: a sweep folder's finished runs gathered into DIR/results.csv (one row per
// task: the point's values, the seed, the run's summary figures), DIR/points.csv (per point and figure:
// seeds, median, interquartile range, mean with a bootstrap 95% interval, interquartile mean as in rliable,
// and a note where the interval rests on few seeds)
// and DIR/report.html (view/report.hpp, the runs grouped by point).

#include <cstdint>
#include <string>
#include <vector>

#include "autotelic/io/sweep.hpp"

namespace autotelic::view {

/// The summary figures results.csv keeps and points.csv summarises, as summary.json names them.
inline const std::vector<std::string> kSweepFigures = {"mean_score", "mean_score_last10", "final_score",
                                                       "best_score"};
/// Bootstrap resamples of each interval.
inline constexpr int kBootstrapResamples = 10000;
/// The bootstrap's generator seed: the same folder gives the same intervals.
inline constexpr std::uint64_t kBootstrapSeed = 20040601;

/// A point of fewer seeds than this rests on few seeds: its bootstrap interval is rough (points.csv's
/// ci_note says so).
inline constexpr int kFewSeeds = 5;

/// One figure across a point's seeds.
struct SeedStats {
  int n = 0;
  double median = 0, q1 = 0, q3 = 0;  ///< quantiles of type 7 (view/report_stats.hpp)
  double mean = 0;
  double ci_low = 0, ci_high = 0;  ///< the percentile bootstrap 95% interval of the mean
  double iqm = 0;                  ///< the mean of the middle half (rliable's interquartile mean)
};

/// The interquartile mean of `v` (not empty): the mean after dropping floor(n / 4) values at each end
/// (scipy.stats.trim_mean(v, 0.25), which rliable uses).
double interquartile_mean(std::vector<double> v);

/// The percentile bootstrap interval of the mean of `v` (not empty) at `level` (0.95): `resamples` means of
/// n values drawn with replacement by a core::Rng seeded with `seed`, and their (1-level)/2 and (1+level)/2
/// quantiles.
void bootstrap_mean_interval(const std::vector<double>& v, double level, int resamples, std::uint64_t seed,
                             double& low, double& high);

/// Every statistic of `v` (not empty); the bootstrap uses kBootstrapResamples and kBootstrapSeed.
SeedStats seed_stats(const std::vector<double>& v);

/// What aggregate_sweep did.
struct AggregateStatus {
  std::string error;        ///< "" when the files were written
  bool bad_input = false;   ///< the error is in the folder (exit 2), not in writing (exit 1)
  int runs = 0;             ///< finished runs gathered
  int missing = 0;          ///< tasks not finished (left out)
  int few_seed_points = 0;  ///< points with finished runs of fewer than kFewSeeds seeds
};

/// Writes DIR/results.csv, DIR/points.csv and DIR/report.html of the sweep folder `dir`, each whole or not
/// at all. Unfinished tasks are left out (and counted).
AggregateStatus aggregate_sweep(const std::string& dir);

}  // namespace autotelic::view
