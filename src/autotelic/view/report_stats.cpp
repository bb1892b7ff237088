#include "autotelic/view/report_stats.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <utility>

#include "autotelic/experiment/controllers.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::view {
using experiment::Config;
using experiment::TrialRecord;
using io::RunFolder;
namespace fs = std::filesystem;

double quantile(std::vector<double>& v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v) {
    if (!std::isnan(x)) {
      sum += x;
      ++n;
    }
  }
  return n > 0 ? sum / n : kNoValue;
}

namespace {

// The spread of value(run, trial index) over trials 1..`trials`, NaNs left out.
template <class Value>
Spread spread_of(const std::vector<const RunFolder*>& runs, int trials, Value value) {
  Spread s;
  s.q1.assign(trials, kNoValue);
  s.median.assign(trials, kNoValue);
  s.q3.assign(trials, kNoValue);
  std::vector<double> v;
  for (int i = 0; i < trials; ++i) {
    v.clear();
    for (const RunFolder* r : runs) {
      if (i < static_cast<int>(r->trials.size())) {
        const double x = value(r->trials[i]);
        if (!std::isnan(x)) v.push_back(x);
      }
    }
    if (v.empty()) continue;
    s.q1[i] = quantile(v, 0.25);
    s.median[i] = quantile(v, 0.5);
    s.q3[i] = quantile(v, 0.75);
  }
  return s;
}

}  // namespace

Spread spread(const std::vector<const RunFolder*>& runs, int trials, Measure measure) {
  return spread_of(runs, trials, [measure](const experiment::TrialRecord& t) { return t.*measure; });
}

Spread spread(const std::vector<const RunFolder*>& runs, int trials, BodyMeasure value, int body) {
  return spread_of(runs, trials, [value, body](const experiment::TrialRecord& t) { return value(t, body); });
}

double attention_of(const experiment::TrialRecord& t, int body) {
  return body >= 0 && body < t.bodies ? t.body[body].attention : kNoValue;
}

Binned bin_means(const std::vector<double>& v, int n, int bin) {
  Binned b;
  for (int from = 0; from < n; from += bin) {
    const int to = std::min(n, from + bin);
    double sum = 0.0;
    int count = 0;
    for (int i = from; i < to; ++i) {
      if (!std::isnan(v[i])) {
        sum += v[i];
        ++count;
      }
    }
    // Trials from..to-1 (from 0) are trials from+1..to; their mean is (from + 1 + to) / 2.
    b.x.push_back(0.5 * (from + 1 + to));
    b.y.push_back(count > 0 ? sum / count : kNoValue);
  }
  return b;
}

std::vector<double> column(const RunFolder& run, Measure measure) {
  std::vector<double> v;
  v.reserve(run.trials.size());
  for (const TrialRecord& t : run.trials) v.push_back(t.*measure);
  return v;
}

std::vector<double> moving_average(const std::vector<double>& v) {
  std::vector<double> ma(v.size(), kNoValue);
  // Each window summed afresh: five additions a trial, and no running sum to carry a NaN or rounding along.
  for (std::size_t i = kMovingAverageTrials - 1; i < v.size(); ++i) {
    double sum = 0.0;
    for (std::size_t k = i + 1 - kMovingAverageTrials; k <= i; ++k) sum += v[k];
    ma[i] = sum / kMovingAverageTrials;
  }
  return ma;
}

int first_moving_average_at(const RunFolder& run, double level) {
  const std::vector<double> ma = moving_average(column(run, &TrialRecord::score));
  for (std::size_t i = 0; i < ma.size(); ++i) {
    if (ma[i] >= level) return static_cast<int>(i) + 1;
  }
  return 0;
}

MovingAveragePeak peak_moving_average(const RunFolder& run, int last_trial) {
  const std::vector<double> ma = moving_average(column(run, &TrialRecord::score));
  const std::size_t n = last_trial > 0 ? std::min<std::size_t>(last_trial, ma.size()) : ma.size();
  MovingAveragePeak peak;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isnan(ma[i]) && (peak.trial == 0 || ma[i] > peak.value)) {
      peak.value = ma[i];
      peak.trial = static_cast<int>(i) + 1;
    }
  }
  return peak;
}

std::string folder_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const std::string leaf = p.filename().string();
  if (leaf.rfind("seed-", 0) == 0 && p.has_parent_path() && !p.parent_path().filename().empty()) {
    return p.parent_path().filename().string();
  }
  return leaf;
}

std::string describe(const Config& c) {
  const experiment::ControllerEntry* controller = experiment::find_controller(c.run.controller);
  if (controller != nullptr && !controller->learns) return std::string(controller->summary);
  // The words come from the signal itself (its map) and its registry line, so that a new signal is
  // described without the report knowing its name. The paper's external reinforcement looks at the camera
  // image; its internal one at the prediction error.
  const std::unique_ptr<learn::Signal> signal = learn::make_signal(c.learning.signal, c.signal);
  if (!signal) return "learner, signal " + c.learning.signal;
  std::string s = signal->map_info().kind == learn::MapKind::kImage ? "external reinforcement, "
                                                                    : "internal reinforcement, ";
  s += c.learning.signal;
  for (const learn::SignalEntry& e : learn::signal_registry()) {
    if (e.name == c.learning.signal) s += ": " + std::string(e.summary);
  }
  if (c.learning.learner != agent::LearningParams{}.learner) s += "; learner " + c.learning.learner;
  return s;
}

std::string describe(const io::AgentInfo& agent) {
  return "agent " + agent.name + " (written elsewhere; " + std::to_string(agent.num_envs) +
         (agent.num_envs == 1 ? " env" : " envs") + " per run), reward " + agent.reward +
         (agent.reward_scale == "none" ? "" : ", scaled " + agent.reward_scale);
}

std::vector<Group> group_runs(const std::vector<RunFolder>& runs) {
  std::vector<Group> groups;
  std::vector<std::string> keys;  // per group, its config with the seed zeroed, as TOML
  for (const RunFolder& r : runs) {
    Config c = r.config;
    c.run.seed = 0;
    // An agent's runs are not a C++ run's of the same config: its agent.json is part of what they share.
    const std::string key = to_toml(c) + (r.agent ? io::agent_json(*r.agent) : std::string());
    const auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end()) {
      keys.push_back(key);
      Group g;
      g.name = folder_name(r.dir);
      g.agent = r.agent ? &*r.agent : nullptr;
      g.description = g.agent ? describe(*g.agent) : describe(r.config);
      g.handcoded = !g.agent && !experiment::controller_learns(r.config.run.controller);
      g.scored = sim::has_leg_body(r.config.world);
      groups.push_back(std::move(g));
      groups.back().runs.push_back(&r);
    } else {
      groups[at - keys.begin()].runs.push_back(&r);
    }
  }
  for (Group& g : groups) {
    for (const RunFolder* r : g.runs) g.trials = std::max(g.trials, static_cast<int>(r->trials.size()));
  }
  return groups;
}

const RunFolder& representative(const Group& g) {
  std::vector<std::pair<double, const RunFolder*>> by_score;
  for (const RunFolder* r : g.runs) by_score.emplace_back(mean_of(column(*r, &TrialRecord::score)), r);
  std::sort(by_score.begin(), by_score.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second->config.run.seed < b.second->config.run.seed);
  });
  return *by_score[(by_score.size() - 1) / 2].second;
}

}  // namespace autotelic::view
