#include "autotelic/view/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "autotelic/core/version.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/view/report_compare.hpp"
#include "autotelic/view/report_figures.hpp"
#include "autotelic/view/report_stats.hpp"
#include "autotelic/view/svg.hpp"

namespace autotelic::view {
using experiment::TrialRecord;
using experiment::TrialRecording;
using io::RunFolder;
using svg::escape;
using svg::num;
namespace fs = std::filesystem;
namespace {

// A summary.json value as text: a JSON string without its quotes, anything else as written.
// `names` joined by ", ".
std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// " Its settings: a = 1, b = 2." of an agent that has some (agent.json), escaped.
std::string settings_text(const io::AgentInfo& agent) {
  std::string s;
  for (const auto& [name, value] : agent.settings) s += (s.empty() ? "" : ", ") + name + " = " + value;
  return s.empty() ? s : " Its settings: " + escape(s) + ".";
}

std::string summary_value(const RunFolder& r, std::string_view key) {
  for (const auto& [k, v] : r.summary) {
    if (k == key) return v.size() >= 2 && v.front() == '"' ? v.substr(1, v.size() - 2) : v;
  }
  return "";
}

std::string fmt(double v, int digits = 3) { return std::isnan(v) ? "&ndash;" : num(v, digits); }

// A summary.json number to three decimals (the text as it is when it is not a number).
std::string summary_number(const RunFolder& r, std::string_view key) {
  const std::string v = summary_value(r, key);
  if (v == "null") return "&ndash;";  // no score: the world has no leg body
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  return !v.empty() && ec == std::errc() && end == v.data() + v.size() && std::isfinite(x) ? fmt(x)
                                                                                           : escape(v);
}

// A CSV field (RFC 4180): quoted, its quotes doubled, when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string s = "\"";
  for (char c : v) s += c == '"' ? std::string("\"\"") : std::string(1, c);
  return s + "\"";
}

std::string summary_table(const Group& g) {
  std::string s =
      "<table class=\"summary\"><tr><th>run</th><th>seed</th><th>trials</th><th>mean score</th>"
      "<th>mean score, last 10</th><th>final score</th><th>best score (trial)</th>"
      "<th>first trial MA5 &ge; 0.80</th><th>mean visible</th><th>TSS, first 10%</th><th>TSS, last "
      "10%</th></tr>\n";
  for (const RunFolder* r : g.runs) {
    const std::vector<double> tss = column(*r, &TrialRecord::tss);
    const std::size_t tenth = std::max<std::size_t>(1, tss.size() / 10);
    const std::vector<double> first(tss.begin(), tss.begin() + std::min(tenth, tss.size()));
    const std::vector<double> last(tss.end() - std::min(tenth, tss.size()), tss.end());
    const int reached = first_moving_average_at(*r, kLearnedLevel);
    s += "<tr><td class=\"k\">" + escape(r->dir) + "</td><td>" + escape(summary_value(*r, "seed")) +
         "</td><td>" + escape(summary_value(*r, "trials")) + "</td><td>" + summary_number(*r, "mean_score") +
         "</td><td>" + summary_number(*r, "mean_score_last10") + "</td><td>" +
         summary_number(*r, "final_score") + "</td><td>" +
         (g.scored ? summary_number(*r, "best_score") + " (" + escape(summary_value(*r, "best_trial")) + ")"
                   : std::string("&ndash;")) +
         "</td><td>" +
         (!g.scored     ? "&ndash;"
          : reached > 0 ? std::to_string(reached)
                        : "never") +
         "</td><td>" + fmt(mean_of(column(*r, &TrialRecord::visible))) + "</td><td>" + fmt(mean_of(first)) +
         "</td><td>" + fmt(mean_of(last)) + "</td></tr>\n";
  }
  return s + "</table>\n";
}

// The meaning of `key` as `autotelic keys` gives it: a body's key (body.NAME.KEY) by the same key of any
// body, since every body has the same keys and list_keys names the default bodies only.
std::string key_doc(const std::vector<experiment::KeyInfo>& keys, const std::string& key) {
  for (const experiment::KeyInfo& k : keys) {
    if (k.name == key) return k.doc;
  }
  if (key.rfind("body.", 0) != 0) return "";
  const std::size_t dot = key.find('.', 5);
  if (dot == std::string::npos) return "";
  const std::string rest = key.substr(dot);
  for (const experiment::KeyInfo& k : keys) {
    if (k.name.rfind("body.", 0) == 0 && k.name.size() > rest.size() &&
        k.name.compare(k.name.size() - rest.size(), rest.size(), rest) == 0 &&
        k.name.find('.', 5) == k.name.size() - rest.size())
      return k.doc;
  }
  return "";
}

// The resolved config as a table of key, value and meaning, every key named as `autotelic keys` names it
// (experiment::key_values); seeds listed for the whole experiment.
std::string config_table(const Group& g) {
  std::string seeds;
  for (const RunFolder* r : g.runs) seeds += (seeds.empty() ? "" : ", ") + std::to_string(r->config.run.seed);
  const std::vector<experiment::KeyInfo> keys = experiment::list_keys();
  std::string s = "<table class=\"config\"><tr><th>key</th><th>value</th><th>meaning</th></tr>\n";
  for (const auto& [key, toml_value] : experiment::key_values(g.runs.front()->config)) {
    const std::string value = key == "run.seed" ? seeds : toml_value;
    s += "<tr><td class=\"k\">" + escape(key) + "</td><td class=\"k\">" + escape(value) +
         "</td><td class=\"doc\">" + escape(key_doc(keys, key)) + "</td></tr>\n";
  }
  return s + "</table>\n";
}

constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #111; margin: 24px auto; max-width: 1120px;
       padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; }
h2 { font-size: 19px; border-bottom: 2px solid #1b3a87; padding-bottom: 3px; margin-top: 36px; }
h3 { font-size: 15px; margin: 22px 0 6px; }
p, li { font-size: 13px; line-height: 1.45; max-width: 900px; }
figure { margin: 10px 0 22px; break-inside: avoid; page-break-inside: avoid; }
figcaption { font-size: 12px; color: #333; max-width: 880px; margin-top: 4px; line-height: 1.4; }
table { border-collapse: collapse; font-size: 12px; margin: 6px 0 12px; }
th, td { border: 1px solid #c8c8c8; padding: 2px 6px; text-align: right; vertical-align: middle; }
th { background: #eef1f7; }
td.k { text-align: left; font-family: Menlo, Consolas, monospace; font-size: 11px; }
td.doc { text-align: left; color: #444; font-size: 11px; }
td.fb { text-align: left; font-size: 11px; min-width: 150px; }
td.none { color: #777; font-size: 11px; text-align: center; }
table.strip td { padding: 4px 8px; }
img.px { display: block; image-rendering: pixelated; border: 1px solid #888; }
.row { display: flex; flex-wrap: wrap; gap: 18px; align-items: flex-start; }
.small { font-size: 10px; color: #555; }
.note { color: #555; font-size: 12px; }
svg { max-width: 100%; height: auto; }
@media print {
  body { margin: 0; max-width: none; }
  section.experiment { break-before: page; page-break-before: always; }
  h2, h3 { break-after: avoid; page-break-after: avoid; }
}
)";

// Beside a learner's score: the paper's score falls after its peak too, so a late fall is not a fault.
constexpr const char* kDeclineNote =
    " In the paper's experiment 2 (internal reinforcement) the score also falls after its peak (Meeden et "
    "al. 2004, Figure 5: about 0.87 at trial 44, then declining over the 2000 trials, with no number given "
    "at the end), so a late score well below the peak, even near 0.5, is the shape the paper shows and not "
    "by itself a bug; here the decline is steeper than the paper suggests (docs/reproduction.md).";

// What MA5 means, under each table that has it.
constexpr const char* kMa5Note =
    "<p class=\"note\">MA5: the mean score over 5 consecutive trials, a trial and the four before it "
    "(defined from trial 5 on). 0.80 is the level the paper's experiment 2 passes within about 40 "
    "trials.</p>\n";

std::string overview_html(const std::vector<Group>& groups, double hand_level) {
  // Experiments that share a folder name or a description are told apart by the keys in which they
  // differ (as the comparison sections name them).
  std::vector<const Group*> all;
  for (const Group& g : groups) all.push_back(&g);
  const bool named = groups.size() > 1;
  const std::vector<std::string> labels = named ? difference_labels(all, 4) : std::vector<std::string>();
  std::string s = "<table class=\"overview\"><tr><th>experiment</th>";
  if (named) s += "<th>differs from the others in</th>";
  s += "<th>what</th><th>seeds</th><th>trials</th><th>median of mean score</th><th>median score, last "
       "10</th><th>seeds whose MA5 reaches 0.80</th></tr>\n";
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    std::vector<double> means, last10;
    int learned = 0;
    for (const RunFolder* r : g.runs) {
      const std::vector<double> score = column(*r, &TrialRecord::score);
      means.push_back(mean_of(score));
      last10.push_back(
          mean_of(std::vector<double>(score.end() - std::min<std::size_t>(10, score.size()), score.end())));
      learned += first_moving_average_at(*r, kLearnedLevel) > 0;
    }
    s += "<tr><td class=\"k\"><a href=\"#" + escape("exp-" + g.name) + "\">" + escape(g.name) + "</a></td>";
    if (named) s += "<td class=\"k\">" + escape(labels[gi]) + "</td>";
    s += "<td class=\"doc\">" + escape(g.description) + "</td><td>" + std::to_string(g.runs.size()) +
         "</td><td>" + std::to_string(g.trials) + "</td><td>" +
         (g.scored ? fmt(quantile(means, 0.5)) + "</td><td>" + fmt(quantile(last10, 0.5)) + "</td><td>" +
                         std::to_string(learned) + " of " + std::to_string(g.runs.size())
                   : std::string("&ndash;</td><td>&ndash;</td><td>&ndash; (no leg body: no score)")) +
         "</td></tr>\n";
  }
  s += "</table>\n";
  s += kMa5Note;
  const svg::Chart chart = overview_chart(groups, hand_level, labels);
  if (!chart.lines.empty()) s += "<figure>" + svg::render(chart) + "</figure>\n";
  return s;
}

std::string experiment_html(const Group& g, std::size_t index, double hand_level) {
  const std::string gid = "g" + std::to_string(index + 1);
  std::string s = "<section class=\"experiment\" id=\"" + escape("exp-" + g.name) + "\">\n";
  s += "<h2>" + escape(g.name) + " &mdash; " + escape(g.description) + "</h2>\n";
  s += "<p>" + std::to_string(g.runs.size()) + (g.runs.size() == 1 ? " run" : " seeds") + ", " +
       std::to_string(g.trials) + " trials each.</p>\n";
  if (g.agent) {
    s += "<p class=\"note\">Runs of an agent written elsewhere (agent.json): each trial is one finished "
         "episode of one of its " +
         std::to_string(g.agent->num_envs) +
         " envs, in the order the episodes ended, with the world's measures of a C++ run; trials.csv then "
         "holds env, global_step and the agent's own columns" +
         (g.agent->columns.empty() ? std::string() : " (" + escape(join(g.agent->columns)) + ")") +
         ". Such a run keeps no recording.bin (no recorded steps, no path in Figure 2) and no network.bin; "
         "its TSS and interest are the env's curiosity module's, and it has no r or temperature." +
         settings_text(*g.agent) + "</p>\n";
  }

  // Figures 3 and 5: the score, of a world with a leg body only (without one it is 0 every trial).
  const ChartSpan first = span_for(g.trials, kFigure3Trials);
  if (!g.scored) {
    s += "<p class=\"note\">No score (Figures 3 and 5): this world has no leg body (no body with "
         "carries_legs, the paper's moving decoy), and the score measures how well the robot centres it. Its "
         "measures are those below.</p>\n";
  } else {
    s += "<h3>Figure 3: score, trials 1&ndash;" + std::to_string(first.last_trial) + "</h3>\n<figure>";
    s += svg::render(score_chart(g, first, g.handcoded ? kNoValue : hand_level, "fig3-" + gid,
                                 "Score per trial, trials 1-" + std::to_string(first.last_trial)));
    s +=
        "<figcaption>Score: over the steps with the moving decoy in view, the mean of 1 &minus; min(1, |b| / "
        "60&deg;), b "
        "its bearing from the heading (0.5 is what a random heading gives). Each seed a thin line, " +
        per_point(first) +
        "; the dark line is the median across seeds and the band its interquartile range." +
        std::string(std::isnan(hand_level) || g.handcoded
                        ? ""
                        : " The dashed red line is the hand-coded tracker's mean score.") +
        std::string(g.handcoded || g.agent ? "" : kDeclineNote) + "</figcaption></figure>\n";
    if (g.trials > kFigure3Trials) {
      const ChartSpan all = span_for(g.trials, 0);
      s += "<h3>Figure 5: score, all " + std::to_string(g.trials) + " trials</h3>\n<figure>";
      s += svg::render(score_chart(g, all, g.handcoded ? kNoValue : hand_level, "fig5-" + gid,
                                   "Score per trial, all " + std::to_string(g.trials) + " trials"));
      s += "<figcaption>As Figure 3 over the whole run, " + per_point(all) + ".</figcaption></figure>\n";
    }
  }

  // Figure 7: prediction error, with the mix of r and the temperature.
  if (g.agent) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Figure 7: prediction error (TSS) per trial</h3>\n<figure>";
    s += svg::render(tss_chart(g, all, "fig7-tss-" + gid));
    s += "<figcaption>TSS of the env's curiosity module (" + per_point(all) +
         "); empty where the reward has no signal, whose module would predict.</figcaption></figure>\n";
  } else if (!g.handcoded) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Figure 7: prediction error (TSS) per trial; the mix of r and the temperature</h3>\n<figure>";
    s += svg::render(tss_chart(g, all, "fig7-tss-" + gid));
    s += svg::render(reward_mix_chart(g, all, "fig7-rmix-" + gid));
    s += svg::render(tau_chart(g, all, "fig7-tau-" + gid));
    const bool value = g.runs.front()->trials.empty() ? false : g.runs.front()->trials.front().has_value;
    if (value) s += svg::render(value_chart(g, all, "fig7-value-" + gid));
    s += "<figcaption>Top: TSS, the paper's Figure 7 (" + per_point(all) +
         "). Then: the share of steps rewarded (r = +1), punished (r = &minus;1) and skipped (r = 0) by the "
         "signal; the "
         "mean temperature at step 7 (100 when the error map has no centroid, 50 when the centroid stays put "
         "off "
         "centre)" +
         std::string(value ? "; the actor-critic's mean value V(S_t, C_t) and mean TD error per trial (its "
                             "r counts the signal's own r, which the actor-critic's reward follows on the "
                             "map route only)"
                           : "") +
         ".</figcaption></figure>\n";
  }

  // Where the robot looked, per body (docs/beyond.md): for runs whose trials.csv has the per-body columns.
  if (!g.runs.front()->bodies.empty()) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Attention per body</h3>\n<figure>";
    s += svg::render(attention_chart(g, all, "attention-" + gid));
    s +=
        "<figcaption>For each body, the share of a trial's steps on which it was the in-view body nearest "
        "the centre of view and within 30&deg; of it (" +
        per_point(all) +
        "; median across seeds, interquartile band); dashed: where a body appears or vanishes. The shares of "
        "a trial add up to at most 1.</figcaption></figure>\n";
  }

  // The drives per trial (docs/how-to/drives.md): for runs whose trials.csv has the drives' columns.
  if (!g.runs.front()->trials.empty() && g.runs.front()->trials.front().has_drives) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>Drives per trial</h3>\n<figure class=\"drives\" id=\"drives-" + gid + "\">";
    for (const svg::Chart& c : drives_charts(g, all, "drives-" + gid)) s += svg::render(c);
    s += "<figcaption>The robot's drives per trial (" + per_point(all) +
         "): its mean and least energy, the share of steps it starved (energy 0), the food it ate and the "
         "steps it spent pushing against a wall or a body. Each seed a thin line" +
         std::string(g.runs.size() > 1 ? "; the dark line is the median across seeds and the band its "
                                         "interquartile range"
                                       : "") +
         ".</figcaption></figure>\n";
  }

  // PPO per trial (docs/how-to/run-folder.md): for runs whose trials.csv has PPO's columns.
  if (!g.runs.front()->trials.empty() && g.runs.front()->trials.front().has_ppo) {
    const ChartSpan all = span_for(g.trials, 0);
    s += "<h3>PPO per trial</h3>\n<figure class=\"ppo\" id=\"ppo-" + gid + "\">";
    for (const svg::Chart& c : ppo_charts(g, all, "ppo-" + gid)) s += svg::render(c);
    s += "<figcaption>PPO per trial (" + per_point(all) +
         "): the mean value V over the trial's steps, then over the updates that ended in the trial (each "
         "counted once) the approximate KL between the policy before and after, the fraction of samples "
         "whose probability ratio was clipped and the policy's entropy; a trial in which no update ended "
         "has none of these three, and their lines go through the trials that do. Each seed a thin line" +
         std::string(g.runs.size() > 1 ? "; the dark line is the median across seeds and the band its "
                                         "interquartile range"
                                       : "") +
         ".</figcaption></figure>\n";
  }

  // Figure 2 and Figures 4 and 6, from the representative run's recording.
  const RunFolder& rep = representative(g);
  const TrialRecording* shown = nullptr;
  int shown_step = 0;
  std::string strips;
  if (rep.recording) {
    for (const TrialRecording& tr : rep.recording->trials) {
      if (tr.steps == 0) continue;
      const int from = strip_start(tr);
      const std::string phase = phase_of(tr.trial);
      const std::string label =
          std::string(g.handcoded               ? ""
                      : phase == "middle phase" ? "As the paper's Figure 4: "
                      : phase == "late phase"   ? "As the paper's Figure 6: "
                                                : "") +
          "trial " + std::to_string(tr.trial) + " (" + phase + "), steps " + std::to_string(from + 1) +
          "&ndash;" + std::to_string(std::min(tr.steps, from + kStripRows)) + " of " + seed_label(rep) + ".";
      if (shown == nullptr || phase == "middle phase") {
        shown = &tr;
        shown_step = from;
      }
      strips += "<h3>Trial " + std::to_string(tr.trial) + " (" + phase + ")</h3>\n";
      strips += strip_html(rep, tr, from, label + " " + strip_legend(rep.config),
                           "strip-" + gid + "-t" + std::to_string(tr.trial));
    }
  }
  s += "<h3>Figure 2: the arena from above</h3>\n<div class=\"row\"><figure>";
  s += arena_svg(rep.config, shown, shown_step, "fig2-" + gid);
  if (experiment::has_drive_measures(rep.config)) {
    s += "<figcaption>The wall (radius " + num(rep.config.world.wall_radius_m, 2) +
         " m), the developing robot (red) with its " + num(rep.config.camera.fov_deg, 0) +
         "&deg; field of view and every body of the world in its gray level" +
         (shown ? ", at step " + std::to_string(shown_step + 1) + " of trial " +
                      std::to_string(shown->trial) + " of " + seed_label(rep) +
                      "; the red line is the robot's path over that trial, the dashed green circles every "
                      "place food was at during it (eaten food is not drawn)."
                : ", at the start of a trial (no recording: no path).") +
         "</figcaption></figure></div>\n";
  } else {
    s += "<figcaption>The wall (radius " + num(rep.config.world.wall_radius_m, 2) +
         " m), the developing robot (red) at the centre with its " + num(rep.config.camera.fov_deg, 0) +
         "&deg; field of view, the moving decoy (dark)" +
         (rep.config.world.bodies.size() > 1 ? ", the other bodies in their gray levels" : "") +
         (shown ? " and its path in trial " + std::to_string(shown->trial) + " of " + seed_label(rep) +
                      " (blue: leg 1, leftward from due north; orange: leg 2, rightward), at step " +
                      std::to_string(shown_step + 1) + "."
                : " at the start of a trial and its nominal path (no recording).") +
         "</figcaption></figure></div>\n";
  }
  if (!strips.empty()) {
    s += "<h3>Figures 4 and 6: recorded steps</h3>\n<p class=\"note\">From " + escape(rep.dir) +
         (g.scored ? ", the run whose mean score is the median of this experiment's.</p>\n"
                   : ", the experiment's middle seed (this world has no score to take a median of).</p>\n") +
         strips;
  } else if (g.agent) {
    s += "<p class=\"note\">No recorded steps: an agent run keeps none (Figures 4 and 6 need a C++ run's "
         "recording.bin).</p>\n";
  } else {
    s += "<p class=\"note\">No recorded steps: set record.trials (e.g. \"first,44,last\") to see Figures 4 "
         "and 6.</p>\n";
  }

  s += "<h3>Runs</h3>\n" + summary_table(g) + kMa5Note;
  s += "<h3>Config</h3>\n" + config_table(g);
  s += "</section>\n";
  return s;
}

}  // namespace

std::string report_html(const std::vector<RunFolder>& runs) {
  const std::vector<Group> groups = group_runs(runs);
  // The hand-coded tracker's level: its mean score over every hand-coded run and trial given.
  double hand_sum = 0.0;
  int hand_n = 0;
  for (const Group& g : groups) {
    if (!g.handcoded) continue;
    for (const RunFolder* r : g.runs) {
      for (const TrialRecord& t : r->trials) {
        hand_sum += t.score;
        ++hand_n;
      }
    }
  }
  const double hand_level = hand_n > 0 ? hand_sum / hand_n : kNoValue;

  std::string s;
  s.reserve(1 << 20);
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += "<title>autotelic report</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  s += "<h1>autotelic report</h1>\n";
  s += "<p class=\"note\">Meeden, Marshall &amp; Blank (2004), <i>Self-Motivated, Task-Independent "
       "Reinforcement "
       "Learning for Robots</i>, reimplemented. " +
       std::to_string(runs.size()) + " run folder" + (runs.size() == 1 ? "" : "s") + " in " +
       std::to_string(groups.size()) + " experiment" + (groups.size() == 1 ? "" : "s") +
       "; runs of one experiment share their config but for the seed. "
       "Report by autotelic " +
       escape(kVersion) + ".</p>\n";
  s += "<h2>Experiments</h2>\n" + overview_html(groups, hand_level);
  s += comparison_html(groups);
  for (std::size_t i = 0; i < groups.size(); ++i) s += experiment_html(groups[i], i, hand_level);
  s += "</body>\n</html>\n";
  return s;
}

ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path) {
  return write_report(args, out_path, "");
}

ReportStatus read_runs(const std::vector<std::string>& args, std::vector<RunFolder>& runs) {
  runs.clear();
  std::vector<std::string> dirs;
  if (std::string e = io::find_run_folders(args, dirs); !e.empty()) return {e, true};
  runs.resize(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (std::string e = io::read_run_folder(dirs[i], runs[i]); !e.empty()) return {e, true};
    // The strips draw the recording by the config's banks (docs/how-to/senses.md): they must be the same.
    if (runs[i].recording) {
      if (std::string e = experiment::check_recorded_banks(*runs[i].recording, runs[i].config.learning.banks);
          !e.empty())
        return {(fs::path(dirs[i]) / io::kRecordingFile).string() + ": " + e + " (" +
                    (fs::path(dirs[i]) / io::kConfigFile).string() + ")",
                true};
    }
  }
  return {};
}

std::string moving_average_csv(const std::vector<RunFolder>& runs) {
  std::string s = "run,trials,peak_ma5,peak_trial,first_ma5_080\n";
  for (const RunFolder& r : runs) {
    // A world without a leg body has no score, so no MA5: an empty peak and trial 0, as for a short run.
    const bool scored = sim::has_leg_body(r.config.world);
    const MovingAveragePeak peak = scored ? peak_moving_average(r) : MovingAveragePeak{};
    s += csv_field(r.dir) + "," + std::to_string(r.trials.size()) + "," +
         (peak.trial > 0 ? num(peak.value, 6) : "") + "," + std::to_string(peak.trial) + "," +
         std::to_string(scored ? first_moving_average_at(r, kLearnedLevel) : 0) + "\n";
  }
  return s;
}

ReportStatus write_report(const std::vector<std::string>& args, const std::string& out_path,
                          const std::string& tables_path) {
  std::vector<RunFolder> runs;
  if (ReportStatus status = read_runs(args, runs); !status.error.empty()) return status;
  const std::string html = report_html(runs);
  const fs::path target(out_path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (!tables_path.empty()) {
    const fs::path tables(tables_path);
    if (tables.has_parent_path()) fs::create_directories(tables.parent_path(), ec);
    if (std::string e = io::write_atomic(tables_path, comparison_markdown(group_runs(runs))); !e.empty())
      return {e, false};
  }
  return {io::write_atomic(out_path, html), false};
}

}  // namespace autotelic::view
