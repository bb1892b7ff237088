#pragma once
// The report's charts of per-trial measures, each as SVG for the page (view/report.hpp):
//   Figures 3 and 5  score per trial: each seed a thin line, the median across seeds and its interquartile
//                    band, the hand-coded tracker's level
//   Figure 7         TSS per trial, the mix of r (+, -, 0) per trial and the mean temperature per trial
//   Drives           energy, starving, meals and bumps per trial, for runs with drives
//   PPO              the mean value and the updates' approximate KL, clip fraction and entropy per trial
//   Attention        the share of steps each body had the robot's attention
// and the overview chart of every experiment's median score. The pictures of the arena and of recorded steps
// (Figures 2, 4 and 6) are view/report_pictures.hpp's, included here.

#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/signals/signal.hpp"
#include "autotelic/view/report_pictures.hpp"
#include "autotelic/view/report_stats.hpp"
#include "autotelic/view/svg.hpp"

namespace autotelic::view {

/// The paper's Figure 3 spans trials 1-150.
inline constexpr int kFigure3Trials = 150;
/// A chart over many trials averages consecutive trials down to at most this many points per line.
inline constexpr int kMaxChartPoints = 400;

/// The trials a chart spans and how many consecutive trials each of its points averages.
struct ChartSpan {
  int last_trial;  ///< trials 1..last_trial
  int bin;         ///< trials per point
};

/// The span of a chart over runs of `trials` trials, cut at `limit` trials (0: no limit), with at most
/// kMaxChartPoints points.
ChartSpan span_for(int trials, int limit);

/// The span's points in words, for captions: "one point per trial" or "each point the mean of N trials".
std::string per_point(const ChartSpan& span);

/// `measure` over span's trials: each seed a thin line ("seed-line") and, with more than one seed, the
/// median across seeds ("median-line") and its interquartile band ("iqr-band"). The y axis spans the data.
svg::Chart seed_chart(const Group& group, const ChartSpan& span, Measure measure, const std::string& id);

/// Figures 3 and 5: the score (y from 0 to 1), with the hand-coded tracker's level (`hand_level`, NaN for
/// none) and, for a signal reinforcing on the prediction error, the paper's peak of experiment 2.
svg::Chart score_chart(const Group& group, const ChartSpan& span, double hand_level, const std::string& id,
                       const std::string& title);

/// Figure 7, top: TSS per trial.
svg::Chart tss_chart(const Group& group, const ChartSpan& span, const std::string& id);

/// Figure 7, middle: per trial, the fraction of steps with r = +1, 0 and -1, stacked, mean across seeds.
svg::Chart reward_mix_chart(const Group& group, const ChartSpan& span, const std::string& id);

/// Figure 7, bottom: the mean temperature tau per trial.
svg::Chart tau_chart(const Group& group, const ChartSpan& span, const std::string& id);

/// The actor-critic's mean V(S_t, C_t) per trial (median and band across seeds) with the median mean TD
/// error, for runs whose trials.csv has value_mean and td_error_mean.
svg::Chart value_chart(const Group& group, const ChartSpan& span, const std::string& id);

/// Where the robot looked (docs/how-to/run-folder.md): per body, the share of steps it had the robot's
/// attention per trial, the median across seeds ("attention-line") and its interquartile band
/// ("attention-band"), with a vertical line ("event-line") where a body appears or vanishes.
svg::Chart attention_chart(const Group& group, const ChartSpan& span, const std::string& id);

/// The drives per trial (docs/how-to/drives.md), for runs whose trials.csv has the drives' columns: one chart
/// each of energy_mean, energy_min, starving, meals and bumps, drawn as seed_chart draws (each seed a line,
/// with several seeds the median and its band), with ids `id`-energy-mean, -energy-min, -starving, -meals and
/// -bumps.
std::vector<svg::Chart> drives_charts(const Group& group, const ChartSpan& span, const std::string& id);

/// PPO per trial (docs/how-to/run-folder.md), for runs whose trials.csv has PPO's columns: one chart each
/// of ppo_value_mean, ppo_approx_kl, ppo_clip_fraction (y from 0 to 1) and ppo_entropy, drawn as seed_chart
/// draws but through the trials that have a value only (no update ended in the others), with ids
/// `id`-value, -approx-kl, -clip-fraction and -entropy.
std::vector<svg::Chart> ppo_charts(const Group& group, const ChartSpan& span, const std::string& id);

/// The median score per trial of every learning experiment whose world has a leg body over trials 1-150,
/// with the hand-coded tracker's level (`hand_level`, NaN for none). Each line is named by its group's entry
/// of `labels` (the overview's difference_labels) where there is one, else by the group's folder. No lines
/// when no experiment learns with a score.
svg::Chart overview_chart(const std::vector<Group>& groups, double hand_level,
                          const std::vector<std::string>& labels = {});

}  // namespace autotelic::view
