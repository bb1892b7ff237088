#include "autotelic/view/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <utility>

#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::view {
using experiment::TrialRecord;
using io::RunFolder;
using svg::num;
namespace {

// Colours: seeds pale, their median dark, the hand-coded tracker red.
constexpr const char* kSeedColor = "#7f9fc8";
constexpr const char* kMedianColor = "#1b3a87";
constexpr const char* kHandColor = "#c0392b";
constexpr const char* kPaperColor = "#555";
constexpr const char* kGroupColors[] = {"#1b3a87", "#d35400", "#1e8449", "#7d3c98", "#616a6b", "#b7950b"};

}  // namespace

ChartSpan span_for(int trials, int limit) {
  const int last = limit > 0 ? std::min(trials, limit) : trials;
  return {last, std::max(1, (last + kMaxChartPoints - 1) / kMaxChartPoints)};
}

std::string per_point(const ChartSpan& s) {
  return s.bin == 1 ? "one point per trial" : "each point the mean of " + std::to_string(s.bin) + " trials";
}

namespace {

// seed_chart of the per-trial value `column_of(run)` (trial 1 first) with its spread across seeds
// `spread_of(runs, trials)`.
template <class Column, class SpreadOf>
svg::Chart seed_chart_of(const Group& g, const ChartSpan& span, Column column_of, SpreadOf spread_of,
                         const std::string& id) {
  svg::Chart c;
  c.id = id;
  c.x_label = "trial";
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  double lo = kNoValue, hi = kNoValue;
  for (const RunFolder* r : g.runs) {
    const Binned b = bin_means(column_of(*r),
                               std::min<int>(span.last_trial, static_cast<int>(r->trials.size())), span.bin);
    for (double y : b.y) {
      if (std::isnan(y)) continue;
      lo = std::isnan(lo) ? y : std::min(lo, y);
      hi = std::isnan(hi) ? y : std::max(hi, y);
    }
    c.lines.push_back(
        {b.x, b.y, "seed-line", kSeedColor, 0.8, g.runs.size() > 1 ? 0.6 : 1.0, "", seed_label(*r)});
  }
  c.y_min = std::isnan(lo) ? 0.0 : lo;
  c.y_max = std::isnan(hi) ? 1.0 : hi;
  c.legend.push_back(
      {g.runs.size() == 1 ? seed_label(*g.runs.front()) : "each seed (" + std::to_string(g.runs.size()) + ")",
       kSeedColor, false, "", 1.0});
  if (g.runs.size() > 1) {
    const Spread s = spread_of(g.runs, span.last_trial);
    const Binned q1 = bin_means(s.q1, span.last_trial, span.bin),
                 med = bin_means(s.median, span.last_trial, span.bin),
                 q3 = bin_means(s.q3, span.last_trial, span.bin);
    c.areas.push_back({q1.x, q1.y, q3.y, "iqr-band", kSeedColor, 0.35});
    c.lines.push_back({med.x, med.y, "median-line", kMedianColor, 2.2, 1.0, "", "median across seeds"});
    c.legend.push_back({"median across seeds", kMedianColor, false, "", 2.2});
    c.legend.push_back({"interquartile range", kSeedColor, true, "", 2.0});
  }
  return c;
}

double meals_of(const TrialRecord& t, int) { return t.meals; }
double bumps_of(const TrialRecord& t, int) { return t.bumps; }

// seed_chart of a count column (meals, bumps) as doubles.
svg::Chart count_chart(const Group& g, const ChartSpan& span, BodyMeasure value, const std::string& id) {
  return seed_chart_of(
      g, span,
      [value](const RunFolder& r) {
        std::vector<double> v;
        v.reserve(r.trials.size());
        for (const TrialRecord& t : r.trials) v.push_back(value(t, 0));
        return v;
      },
      [value](const std::vector<const RunFolder*>& runs, int n) { return spread(runs, n, value, 0); }, id);
}

}  // namespace

svg::Chart seed_chart(const Group& g, const ChartSpan& span, Measure measure, const std::string& id) {
  return seed_chart_of(
      g, span, [measure](const RunFolder& r) { return column(r, measure); },
      [measure](const std::vector<const RunFolder*>& runs, int n) { return spread(runs, n, measure); }, id);
}

std::vector<svg::Chart> drives_charts(const Group& g, const ChartSpan& span, const std::string& id) {
  std::vector<svg::Chart> charts;
  auto add = [&](svg::Chart c, const char* title, const char* y_label, bool unit_range) {
    c.title = title;
    c.y_label = y_label;
    c.y_min = std::min(0.0, c.y_min);
    c.y_max = unit_range ? 1.0 : std::max(c.y_max, c.y_min + 1.0);  // a count that never changes still spans
    c.height_px = 200;
    charts.push_back(std::move(c));
  };
  add(seed_chart(g, span, &TrialRecord::energy_mean, id + "-energy-mean"), "Mean energy per trial", "energy",
      true);
  add(seed_chart(g, span, &TrialRecord::energy_min, id + "-energy-min"), "Least energy per trial", "energy",
      true);
  add(seed_chart(g, span, &TrialRecord::starving, id + "-starving"),
      "Starving: fraction of a trial's steps at energy 0", "fraction of steps", true);
  add(count_chart(g, span, meals_of, id + "-meals"), "Meals per trial", "meals", false);
  add(count_chart(g, span, bumps_of, id + "-bumps"), "Bumps per trial", "bumps", false);
  return charts;
}

namespace {

// `c` with only the points that have a value: a measure some trials leave empty (PPO's updates') is drawn
// through the trials that have it rather than broken at every trial without one.
void skip_empty(svg::Chart& c) {
  for (svg::Line& l : c.lines) {
    svg::Line kept = l;
    kept.x.clear();
    kept.y.clear();
    for (std::size_t i = 0; i < std::min(l.x.size(), l.y.size()); ++i) {
      if (std::isnan(l.y[i])) continue;
      kept.x.push_back(l.x[i]);
      kept.y.push_back(l.y[i]);
    }
    l = std::move(kept);
  }
  for (svg::Area& a : c.areas) {
    svg::Area kept = a;
    kept.x.clear();
    kept.lo.clear();
    kept.hi.clear();
    for (std::size_t i = 0; i < std::min({a.x.size(), a.lo.size(), a.hi.size()}); ++i) {
      if (std::isnan(a.lo[i]) || std::isnan(a.hi[i])) continue;
      kept.x.push_back(a.x[i]);
      kept.lo.push_back(a.lo[i]);
      kept.hi.push_back(a.hi[i]);
    }
    a = std::move(kept);
  }
}

}  // namespace

std::vector<svg::Chart> ppo_charts(const Group& g, const ChartSpan& span, const std::string& id) {
  std::vector<svg::Chart> charts;
  auto add = [&](Measure measure, const std::string& suffix, const char* title, const char* y_label,
                 bool unit_range) {
    svg::Chart c = seed_chart(g, span, measure, id + suffix);
    skip_empty(c);
    c.title = title;
    c.y_label = y_label;
    if (unit_range) {
      c.y_min = 0.0;
      c.y_max = 1.0;
    }
    c.height_px = 200;
    charts.push_back(std::move(c));
  };
  add(&TrialRecord::ppo_value_mean, "-value", "PPO: mean value V per trial", "V", false);
  add(&TrialRecord::ppo_approx_kl, "-approx-kl", "PPO: approximate KL of the updates that ended in a trial",
      "approximate KL", false);
  add(&TrialRecord::ppo_clip_fraction, "-clip-fraction",
      "PPO: fraction of samples clipped in the updates that ended in a trial", "fraction of samples", true);
  add(&TrialRecord::ppo_entropy, "-entropy", "PPO: policy entropy in the updates that ended in a trial",
      "entropy (nats)", false);
  return charts;
}

svg::Chart attention_chart(const Group& g, const ChartSpan& span, const std::string& id) {
  static constexpr const char* kBodyColors[] = {"#1b3a87", "#c0392b", "#27ae60",
                                                "#8e44ad", "#e67e22", "#16a085"};
  svg::Chart c;
  c.id = id;
  c.title = "Attention per body, per trial";
  c.x_label = "trial";
  c.y_label = "attention";
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  c.y_min = 0.0;
  c.y_max = 1.0;
  const RunFolder& first = *g.runs.front();
  for (std::size_t b = 0; b < first.bodies.size(); ++b) {
    const char* color = kBodyColors[b % std::size(kBodyColors)];
    const Spread s = spread(g.runs, span.last_trial, attention_of, static_cast<int>(b));
    const Binned lo = bin_means(s.q1, span.last_trial, span.bin),
                 mid = bin_means(s.median, span.last_trial, span.bin),
                 hi = bin_means(s.q3, span.last_trial, span.bin);
    if (g.runs.size() > 1) c.areas.push_back({lo.x, lo.y, hi.y, "attention-band", color, 0.2});
    c.lines.push_back({mid.x, mid.y, "attention-line", color, 2.0, 1.0, "", first.bodies[b]});
    c.legend.push_back(
        {first.bodies[b] + (g.runs.size() > 1 ? " (median, IQR)" : ""), color, false, "", 2.0});
    // Where it comes and goes, from the config.
    for (const sim::BodyParams& bp : first.config.world.bodies) {
      if (bp.name != first.bodies[b]) continue;
      for (int at : {bp.appear_trial > 1 ? bp.appear_trial : 0, bp.vanish_trial}) {
        if (at < 1 || at > span.last_trial) continue;
        c.lines.push_back({{double(at), double(at)},
                           {0.0, 1.0},
                           "event-line",
                           color,
                           1.0,
                           0.8,
                           "4 3",
                           first.bodies[b] + (at == bp.vanish_trial ? " vanishes" : " appears")});
      }
    }
  }
  return c;
}

svg::Chart score_chart(const Group& g, const ChartSpan& span, double hand_level, const std::string& id,
                       const std::string& title) {
  svg::Chart c = seed_chart(g, span, &TrialRecord::score, id);
  c.title = title;
  c.y_label = "score";
  c.y_min = 0.0;  // scores live in [0, 1]; the paper's axes show that whole range
  c.y_max = 1.0;
  if (!std::isnan(hand_level)) {
    const std::string label = "hand-coded tracker " + num(hand_level, 3) + " (paper: 0.92)";
    c.levels.push_back({hand_level, "level-line", kHandColor, label, "6 4"});
    c.legend.push_back({"hand-coded tracker", kHandColor, false, "6 4", 1.5});
  }
  // The paper's Figure 3 peak is of internal reinforcement (experiment 2): a reference for any signal whose
  // map is the prediction error, found from the signal's map, not its name.
  if (!g.handcoded && map_info_of(g.runs.front()->config).kind == learn::MapKind::kError &&
      span.last_trial >= 44) {
    c.marks.push_back({44.0, 0.87, "paper: peak 0.87 at trial 44", kPaperColor});
  }
  return c;
}

svg::Chart tss_chart(const Group& g, const ChartSpan& span, const std::string& id) {
  svg::Chart c = seed_chart(g, span, &TrialRecord::tss, id);
  c.title = "TSS per trial (mean over steps of the sum over P of (S_t - P_(t-1))^2)";
  c.y_label = "TSS";
  c.y_min = std::min(0.0, c.y_min);
  return c;
}

svg::Chart reward_mix_chart(const Group& g, const ChartSpan& span, const std::string& id) {
  svg::Chart mix;
  mix.id = id;
  mix.title = "Mix of r per trial (fraction of steps, mean across seeds)";
  mix.x_label = "trial";
  mix.y_label = "fraction of steps";
  mix.x_min = 1;
  mix.x_max = std::max(2, span.last_trial);
  mix.height_px = 240;
  const int n_trials = span.last_trial;
  std::vector<double> pos(n_trials, 0.0), zero(n_trials, 0.0), neg(n_trials, 0.0);
  std::vector<int> seen(n_trials, 0);
  for (const RunFolder* r : g.runs) {
    for (int i = 0; i < std::min<int>(n_trials, static_cast<int>(r->trials.size())); ++i) {
      const TrialRecord& t = r->trials[i];
      const double steps = std::max(1, t.reward_pos + t.reward_neg + t.reward_zero);
      pos[i] += t.reward_pos / steps;
      zero[i] += t.reward_zero / steps;
      neg[i] += t.reward_neg / steps;
      ++seen[i];
    }
  }
  // Stacked bands: r = +1 from 0 to mid1, r = 0 from mid1 to mid2, r = -1 from mid2 to hi.
  std::vector<double> lo(n_trials, 0.0), mid1(n_trials), mid2(n_trials), hi(n_trials, 1.0);
  for (int i = 0; i < n_trials; ++i) {
    const double n = std::max(1, seen[i]);
    mid1[i] = pos[i] / n;
    mid2[i] = mid1[i] + zero[i] / n;
    hi[i] = mid2[i] + neg[i] / n;
  }
  const Binned b_lo = bin_means(lo, n_trials, span.bin), b_m1 = bin_means(mid1, n_trials, span.bin),
               b_m2 = bin_means(mid2, n_trials, span.bin), b_hi = bin_means(hi, n_trials, span.bin);
  mix.areas.push_back({b_lo.x, b_lo.y, b_m1.y, "r-pos", "#27ae60", 0.75});
  mix.areas.push_back({b_m1.x, b_m1.y, b_m2.y, "r-zero", "#bdc3c7", 0.75});
  mix.areas.push_back({b_m2.x, b_m2.y, b_hi.y, "r-neg", "#c0392b", 0.6});
  mix.legend = {{"r = +1 (reward)", "#27ae60", true, "", 2.0},
                {"r = 0 (no learning)", "#bdc3c7", true, "", 2.0},
                {"r = -1 (punishment)", "#c0392b", true, "", 2.0}};
  return mix;
}

svg::Chart tau_chart(const Group& g, const ChartSpan& span, const std::string& id) {
  svg::Chart c = seed_chart(g, span, &TrialRecord::tau_mean, id);
  c.title = "Mean temperature tau per trial";
  c.y_label = "tau";
  c.y_min = 0.0;
  c.y_max = std::max(c.y_max, 1.0);
  c.height_px = 240;
  return c;
}

svg::Chart value_chart(const Group& g, const ChartSpan& span, const std::string& id) {
  svg::Chart c = seed_chart(g, span, &TrialRecord::value_mean, id);
  const svg::Chart td = seed_chart(g, span, &TrialRecord::td_error_mean, id + "-td");
  c.title = "Actor-critic: mean value V and mean TD error per trial";
  c.y_label = "V, TD error";
  // The TD error's median line, in its own color, over the value's band and lines.
  for (svg::Line line : td.lines) {
    if (line.cls != "median-line") continue;
    line.color = "#c0392b";
    line.cls = "td-error-line";
    line.title = "TD error, median across seeds";
    c.lines.push_back(line);
  }
  c.legend.push_back({"TD error (median across seeds)", "#c0392b", false, "", 2.0});
  c.y_min = std::min(c.y_min, td.y_min);
  c.y_max = std::max(c.y_max, td.y_max);
  c.height_px = 240;
  return c;
}

svg::Chart overview_chart(const std::vector<Group>& groups, double hand_level,
                          const std::vector<std::string>& labels) {
  int longest = 0;
  for (const Group& g : groups) longest = std::max(longest, g.trials);
  const ChartSpan span = span_for(longest, kFigure3Trials);
  svg::Chart c;
  c.id = "overview-score";
  c.title = "Median score per trial of each experiment, trials 1-" + std::to_string(span.last_trial);
  c.x_label = "trial";
  c.y_label = "score (median across seeds)";
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  c.y_min = 0;
  c.y_max = 1;
  std::size_t k = 0;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    if (g.handcoded || !g.scored) continue;
    const char* color = kGroupColors[k++ % std::size(kGroupColors)];
    const int n = std::min(span.last_trial, g.trials);
    const Spread sp = spread(g.runs, n, &TrialRecord::score);
    const Binned med = bin_means(sp.median, n, span.bin);
    const std::string& name = gi < labels.size() ? labels[gi] : g.name;
    c.lines.push_back({med.x, med.y, "group-line", color, 2.0, 1.0, "", name});
    c.legend.push_back({name + " (" + std::to_string(g.runs.size()) + " seeds)", color, false, "", 2.0});
  }
  if (!std::isnan(hand_level)) {
    c.levels.push_back(
        {hand_level, "level-line", kHandColor, "hand-coded tracker " + num(hand_level, 3), "6 4"});
    c.legend.push_back({"hand-coded tracker", kHandColor, false, "6 4", 1.5});
  }
  return c;
}

}  // namespace autotelic::view
