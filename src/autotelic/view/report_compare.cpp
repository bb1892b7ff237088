#include "autotelic/view/report_compare.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <map>
#include <string_view>
#include <utility>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/view/report_figures.hpp"
#include "autotelic/view/svg.hpp"

namespace autotelic::view {
using experiment::Config;
using experiment::TrialRecord;
using io::RunFolder;
using svg::escape;
using svg::num;
namespace {

constexpr const char* kColors[] = {"#1b3a87", "#d35400", "#1e8449", "#7d3c98", "#616a6b",
                                   "#b7950b", "#c0392b", "#16a085", "#2c3e50", "#e84393"};

// Appends every piece of `parts` to `s`, in order.
void append(std::string& s, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts) s += p;
}

bool is_world_key(const std::string& k) {
  return k.rfind("world.", 0) == 0 || k.rfind("body.", 0) == 0 || k.rfind("camera.", 0) == 0;
}

// Keys that say how a run was kept, not what it was: never a label.
bool is_bookkeeping(const std::string& k) {
  return (k.rfind("run.", 0) == 0 && k != "run.controller") || k.rfind("record.", 0) == 0;
}

// Collects the names of the keys a room visits.
class KeyNames final : public core::KeyVisitor {
 public:
  std::vector<std::string> names;
  void key(std::string_view name, double&, std::string_view, const core::KeyRange&) override { add(name); }
  void key(std::string_view name, float&, std::string_view, const core::KeyRange&) override { add(name); }
  void key(std::string_view name, int&, std::string_view, const core::KeyRange&) override { add(name); }
  void key(std::string_view name, bool&, std::string_view) override { add(name); }
  void key(std::string_view name, std::string&, std::string_view) override { add(name); }
  void choice(std::string_view name, std::string&, std::span<const std::string_view>,
              std::string_view) override {
    add(name);
  }

 private:
  void add(std::string_view name) { names.emplace_back(name); }
};

// learning.learner and every learner's own keys (ac.*, ppo.*): an agent's run, which has no C++ learner, says
// nothing by them.
bool is_learner_key(const std::string& k) {
  static const std::vector<std::string> keys = [] {
    KeyNames v;
    for (const agent::LearnerEntry& e : agent::learner_registry()) {
      if (e.keys == nullptr) continue;
      agent::LearningParams p;
      e.keys(p, v);
    }
    v.names.emplace_back("learning.learner");
    return v.names;
  }();
  return std::find(keys.begin(), keys.end(), k) != keys.end();
}

double score_of(const TrialRecord& t, int) { return t.score; }
double visible_of(const TrialRecord& t, int) { return t.visible; }

std::string cell(const Quartiles& q) {
  if (std::isnan(q.median)) return "&ndash;";
  return num(q.median, 2) + " <span class=\"small\">[" + num(q.q1, 2) + ", " + num(q.q3, 2) + "]</span>";
}

// A chart of `value` per group of the comparison: the median across seeds and its interquartile band.
svg::Chart per_group_chart(const Comparison& cmp, BodyMeasure value, int body, const std::string& id,
                           const std::string& title, const std::string& y_label) {
  const ChartSpan span = span_for(cmp.trials, 0);
  svg::Chart c;
  c.id = id;
  c.title = title;
  c.x_label = "trial";
  c.y_label = y_label;
  c.x_min = 1;
  c.x_max = std::max(2, span.last_trial);
  c.y_min = 0.0;
  c.y_max = 1.0;
  c.height_px = 340;
  for (std::size_t k = 0; k < cmp.groups.size(); ++k) {
    const Group& g = *cmp.groups[k];
    const char* color = kColors[k % std::size(kColors)];
    const Spread s = spread(g.runs, span.last_trial, value, body);
    const Binned lo = bin_means(s.q1, span.last_trial, span.bin),
                 mid = bin_means(s.median, span.last_trial, span.bin),
                 hi = bin_means(s.q3, span.last_trial, span.bin);
    if (g.runs.size() > 1) c.areas.push_back({lo.x, lo.y, hi.y, "compare-band", color, 0.12});
    c.lines.push_back({mid.x, mid.y, "compare-line", color, 2.0, 1.0, "", cmp.labels[k]});
    c.legend.push_back({cmp.labels[k], color, false, "", 2.0});
  }
  return c;
}

}  // namespace

std::vector<std::string> difference_labels(const std::vector<const Group*>& groups, int max_keys) {
  // key -> its value per group, "" where a group has no such key (a body or a mix part of its own)
  std::map<std::string, std::vector<std::string>> seen;
  std::vector<std::string> order;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    for (const auto& [k, v] : experiment::key_values(groups[gi]->runs.front()->config)) {
      if (is_bookkeeping(k)) continue;
      auto [it, fresh] = seen.try_emplace(k, groups.size());
      if (fresh) order.push_back(k);
      it->second[gi] = v;
    }
  }
  std::vector<std::string> differing;
  for (const std::string& k : order) {
    const std::vector<std::string>& v = seen[k];
    if (std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) != v.end()) differing.push_back(k);
  }
  // An agent's settings that differ between the agents' groups, as config keys that differ.
  std::vector<std::string> agent_differing;
  for (const Group* g : groups) {
    if (!g->agent) continue;
    for (const auto& [name, value] : g->agent->settings) {
      if (std::find(agent_differing.begin(), agent_differing.end(), name) != agent_differing.end()) continue;
      for (const Group* h : groups) {
        if (!h->agent) continue;
        const auto& other = h->agent->settings;
        const auto at =
            std::find_if(other.begin(), other.end(), [&](const auto& kv) { return kv.first == name; });
        if (at == other.end() || at->second != value) {
          agent_differing.push_back(name);
          break;
        }
      }
    }
  }
  std::vector<std::string> labels;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    // The hand-coded tracker has no learner: its learner's keys say nothing of it. A learner among
    // trackers is named by its learner's keys.
    const bool tracker = groups[gi]->handcoded, agent = groups[gi]->agent != nullptr;
    std::string label;
    int shown = 0, left = 0;
    for (const std::string& k : differing) {
      if (agent && is_learner_key(k)) continue;
      if (tracker && !(k.rfind("run.", 0) == 0 || k.rfind("tracker.", 0) == 0)) continue;
      if (!tracker && (k == "run.controller" || k.rfind("tracker.", 0) == 0) && differing.size() > 1)
        continue;
      if (seen[k][gi].empty()) continue;
      if (max_keys > 0 && shown == max_keys) {
        ++left;
        continue;
      }
      std::string v = seen[k][gi];
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      label += (label.empty() ? "" : ", ") + k + " = " + v;
      ++shown;
    }
    if (left > 0) label += " and " + std::to_string(left) + " more key" + (left == 1 ? "" : "s");
    // An agent's runs may share every key with a C++ run's: its agent and reward tell them apart.
    if (const io::AgentInfo* a = groups[gi]->agent) {
      std::string own = "agent " + a->name + ", reward " + a->reward;
      for (const auto& [name, value] : a->settings) {
        if (std::find(agent_differing.begin(), agent_differing.end(), name) != agent_differing.end())
          own += ", " + name + " = " + value;
      }
      label = own + (label.empty() ? "" : ", " + label);
    }
    labels.push_back(label.empty() ? groups[gi]->name : label);
  }
  return labels;
}

std::vector<Phase> phases_of(const Config& config, int trials) {
  const int tenth = std::max(1, trials / 10);
  std::vector<Phase> phases;
  phases.push_back({"1-" + std::to_string(tenth), 1, tenth, {}});
  std::vector<std::pair<int, std::string>> events;
  for (const sim::BodyParams& b : config.world.bodies) {
    if (!b.enabled) continue;
    if (b.appear_trial > 1 && b.appear_trial <= trials)
      events.emplace_back(b.appear_trial, b.name + " appears");
    if (b.vanish_trial > 1 && b.vanish_trial <= trials)
      events.emplace_back(b.vanish_trial, b.name + " vanishes");
  }
  std::sort(events.begin(), events.end());
  for (const auto& [at, what] : events) {
    const int before = std::max(1, at - tenth);
    phases.push_back({std::to_string(before) + "-" + std::to_string(at - 1) + " (before " + what + ")",
                      before,
                      at - 1,
                      {}});
    const int until = std::min(trials, at + tenth - 1);
    phases.push_back({std::to_string(at) + "-" + std::to_string(until) + " (" + what + ")", at, until, {}});
  }
  if (trials > tenth) {
    phases.push_back(
        {std::to_string(trials - tenth + 1) + "-" + std::to_string(trials), trials - tenth + 1, trials, {}});
  }
  // The bodies (trials.csv's order: the enabled ones) there in some trial of each phase.
  for (Phase& p : phases) {
    int index = 0;
    for (const sim::BodyParams& b : config.world.bodies) {
      if (!b.enabled) continue;
      const bool there = b.appear_trial <= p.last && (b.vanish_trial == 0 || b.vanish_trial > p.first);
      if (there) p.bodies.push_back(index);
      ++index;
    }
  }
  return phases;
}

std::vector<Comparison> compare_groups(const std::vector<Group>& groups) {
  std::vector<Comparison> out;
  std::vector<std::string> worlds;
  std::vector<std::vector<std::pair<std::string, std::string>>> values;  // per group
  values.reserve(groups.size());
  for (const Group& g : groups) values.push_back(experiment::key_values(g.runs.front()->config));
  for (std::size_t i = 0; i < groups.size(); ++i) {
    std::string world;
    for (const auto& [k, v] : values[i]) {
      if (is_world_key(k)) world += k + "=" + v + "\n";
    }
    const std::size_t at =
        static_cast<std::size_t>(std::find(worlds.begin(), worlds.end(), world) - worlds.begin());
    if (at == worlds.size()) {
      worlds.push_back(world);
      Comparison c;
      std::string names;
      for (const sim::BodyParams& b : groups[i].runs.front()->config.world.bodies) {
        if (b.enabled) names += (names.empty() ? "" : ", ") + b.name;
      }
      c.world = "bodies: " + names;
      out.push_back(std::move(c));
    }
    Comparison& c = out[at];
    c.groups.push_back(&groups[i]);
    c.trials = std::max(c.trials, groups[i].trials);
  }
  // Labels: the keys in which a world's groups differ (its world keys are the same in all of them).
  for (Comparison& c : out) c.labels = difference_labels(c.groups);
  std::erase_if(out, [](const Comparison& c) { return c.groups.size() < 2; });
  return out;
}

Quartiles across_seeds(const Group& g, int first, int last, BodyMeasure value, int body) {
  std::vector<double> per_seed;
  for (const RunFolder* r : g.runs) {
    double sum = 0.0;
    int n = 0;
    for (int t = first; t <= last && t <= static_cast<int>(r->trials.size()); ++t) {
      const double x = value(r->trials[t - 1], body);
      if (std::isnan(x)) continue;
      sum += x;
      ++n;
    }
    if (n > 0) per_seed.push_back(sum / n);
  }
  if (per_seed.empty()) return {};
  std::vector<double> v = per_seed;
  return {quantile(v, 0.25), quantile(v, 0.5), quantile(v, 0.75)};
}

std::vector<ComparisonRow> comparison_rows(const Comparison& cmp, const std::vector<Phase>& phases) {
  std::vector<ComparisonRow> rows;
  const std::size_t bodies = cmp.groups.front()->runs.front()->bodies.size();
  for (std::size_t gi = 0; gi < cmp.groups.size(); ++gi) {
    const Group& g = *cmp.groups[gi];
    ComparisonRow row{cmp.labels[gi],
                      static_cast<int>(g.runs.size()),
                      g.scored ? across_seeds(g, 1, g.trials, score_of, 0) : Quartiles{},  // no leg body
                      across_seeds(g, 1, g.trials, visible_of, 0),
                      {}};
    for (const Phase& p : phases) {
      for (int b : p.bodies) {
        if (b < static_cast<int>(bodies))
          row.attention.push_back(across_seeds(g, p.first, p.last, attention_of, b));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string comparison_markdown(const std::vector<Group>& groups) {
  // Built by appending pieces to one string: `"text" + std::string&&` inserts at the front of a temporary,
  // where g++ 12 warns of a memcpy overlap that cannot happen (-Wrestrict, GCC bug 105651).
  std::string s;
  auto md = [](const Quartiles& q) {
    std::string t;
    if (std::isnan(q.median)) return t.append("-");
    append(t, {num(q.median, 2), " [", num(q.q1, 2), ", ", num(q.q3, 2), "]"});
    return t;
  };
  for (const Comparison& cmp : compare_groups(groups)) {
    const RunFolder& first = *cmp.groups.front()->runs.front();
    const std::vector<Phase> phases = phases_of(first.config, cmp.trials);
    append(s, {"### ", cmp.world, " (", std::to_string(cmp.trials),
               " trials)\n\n| experiment | seeds | score | visible |"});
    std::string rule = "| --- | --- | --- | --- |";
    for (const Phase& p : phases) {
      for (int b : p.bodies) {
        if (b >= static_cast<int>(first.bodies.size())) continue;
        append(s, {" att. ", first.bodies[b], ", ", p.name, " |"});
        rule += " --- |";
      }
    }
    append(s, {"\n", rule, "\n"});
    for (const ComparisonRow& r : comparison_rows(cmp, phases)) {
      append(s,
             {"| ", r.label, " | ", std::to_string(r.seeds), " | ", md(r.score), " | ", md(r.visible), " |"});
      for (const Quartiles& q : r.attention) append(s, {" ", md(q), " |"});
      s += "\n";
    }
    s += "\n";
  }
  return s;
}

std::string comparison_html(const std::vector<Group>& groups) {
  const std::vector<Comparison> comparisons = compare_groups(groups);
  if (comparisons.empty()) return "";
  std::string s =
      "<h2>Experiments compared, world by world</h2>\n<p class=\"note\">Experiments whose worlds "
      "are the same (their bodies and camera), side by side, each named by the keys in which it "
      "differs from the others. Curves: the median across seeds and its interquartile band. Table: "
      "per seed the mean over the trials named, then the median and [quartiles] across "
      "seeds.</p>\n";
  for (std::size_t ci = 0; ci < comparisons.size(); ++ci) {
    const Comparison& cmp = comparisons[ci];
    const std::string id = "cmp" + std::to_string(ci + 1);
    const RunFolder& first = *cmp.groups.front()->runs.front();
    s += "<section class=\"comparison\" id=\"" + id + "\">\n<h3>" + escape(cmp.world) + " (" +
         std::to_string(cmp.trials) + " trials)</h3>\n<figure>";
    // A world without a leg body has no score (sim::has_leg_body): no chart of a flat 0.
    if (cmp.groups.front()->scored)
      s += svg::render(per_group_chart(cmp, score_of, 0, id + "-score", "Score per trial", "score"));
    for (std::size_t b = 0; b < first.bodies.size(); ++b) {
      s += svg::render(per_group_chart(cmp, attention_of, static_cast<int>(b), id + "-att-" + first.bodies[b],
                                       "Attention on " + first.bodies[b] + " per trial",
                                       "attention on " + first.bodies[b]));
    }
    s += "<figcaption>" + per_point(span_for(cmp.trials, 0)) + ".</figcaption></figure>\n";
    // The table: score, visible, then attention per body in each phase.
    const std::vector<Phase> phases = phases_of(first.config, cmp.trials);
    s += "<table class=\"compare\"><tr><th rowspan=\"2\">experiment</th><th rowspan=\"2\">seeds</th><th "
         "rowspan=\"2\">score</th><th rowspan=\"2\">visible</th>";
    auto shown = [&](const Phase& p) {
      std::vector<int> b;
      for (int i : p.bodies) {
        if (i < static_cast<int>(first.bodies.size())) b.push_back(i);
      }
      return b;
    };
    for (const Phase& p : phases) {
      s += "<th colspan=\"" + std::to_string(shown(p).size()) + "\">attention, trials " + escape(p.name) +
           "</th>";
    }
    s += "</tr>\n<tr>";
    for (const Phase& p : phases) {
      for (int b : shown(p)) s += "<th>" + escape(first.bodies[b]) + "</th>";
    }
    s += "</tr>\n";
    const std::vector<ComparisonRow> rows = comparison_rows(cmp, phases);
    for (std::size_t gi = 0; gi < rows.size(); ++gi) {
      const ComparisonRow& r = rows[gi];
      s += "<tr><td class=\"k\"><a href=\"#" + escape("exp-" + cmp.groups[gi]->name) + "\">" +
           escape(r.label) + "</a></td><td>" + std::to_string(r.seeds) + "</td><td>" + cell(r.score) +
           "</td><td>" + cell(r.visible) + "</td>";
      for (const Quartiles& q : r.attention) s += "<td>" + cell(q) + "</td>";
      s += "</tr>\n";
    }
    s += "</table>\n</section>\n";
  }
  return s;
}

}  // namespace autotelic::view
