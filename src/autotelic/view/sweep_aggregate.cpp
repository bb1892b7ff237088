#include "autotelic/view/sweep_aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "autotelic/core/rng.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/view/report.hpp"
#include "autotelic/view/report_stats.hpp"

namespace autotelic::view {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// A grid value as people read it: a TOML string without its quotes.
std::string plain(const std::string& toml_value) {
  if (toml_value.size() >= 2 && toml_value.front() == '"' && toml_value.back() == '"') {
    return toml_value.substr(1, toml_value.size() - 2);
  }
  return toml_value;
}

// Appends ",field" to a CSV row.
void add(std::string& row, const std::string& field) {
  row += ',';
  row += field;
}

}  // namespace

double interquartile_mean(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t cut = v.size() / 4;
  double sum = 0;
  for (std::size_t k = cut; k < v.size() - cut; ++k) sum += v[k];
  return sum / static_cast<double>(v.size() - 2 * cut);
}

void bootstrap_mean_interval(const std::vector<double>& v, double level, int resamples, std::uint64_t seed,
                             double& low, double& high) {
  core::Rng rng(seed);
  const std::size_t n = v.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) {
      // uniform() < 1, so the index is below n; the generator is the project's own (CONTRIBUTING.md: Randomness).
      sum += v[std::min(n - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)))];
    }
    m = sum / static_cast<double>(n);
  }
  low = quantile(means, (1.0 - level) / 2);
  high = quantile(means, (1.0 + level) / 2);
}

SeedStats seed_stats(const std::vector<double>& v) {
  SeedStats s;
  s.n = static_cast<int>(v.size());
  std::vector<double> sorted = v;
  s.q1 = quantile(sorted, 0.25);
  s.median = quantile(sorted, 0.5);
  s.q3 = quantile(sorted, 0.75);
  s.mean = mean_of(v);
  bootstrap_mean_interval(v, 0.95, kBootstrapResamples, kBootstrapSeed, s.ci_low, s.ci_high);
  s.iqm = interquartile_mean(v);
  return s;
}

AggregateStatus aggregate_sweep(const std::string& dir) {
  AggregateStatus status;
  io::SweepPlan plan;
  if (std::string e = io::open_sweep(dir, plan); !e.empty()) return {e, true};
  std::string results = "task,point";
  for (const auto& a : plan.spec.grid) add(results, csv_field(a.key));
  results += ",seed";
  for (const auto& f : kSweepFigures) add(results, f);
  results += "\n";
  // values[point][figure]: the figure of each finished seed of the point, in seed order.
  std::vector<std::vector<std::vector<double>>> values(
      plan.points.size(), std::vector<std::vector<double>>(kSweepFigures.size()));
  std::vector<std::string> finished;
  for (const io::SweepTask& t : plan.tasks) {
    const std::string run_dir = io::task_dir(dir, plan, t);
    if (!io::task_done(run_dir)) {
      ++status.missing;
      continue;
    }
    const std::string path = run_dir + "/" + io::kSummaryFile;
    std::string text;
    std::vector<std::pair<std::string, std::string>> summary;
    if (std::string e = io::read_file(path, text); !e.empty()) return {e, true};
    if (std::string e = io::parse_summary_json(text, path, summary); !e.empty()) return {e, true};
    results += std::to_string(t.id);
    add(results, plan.points[t.point].id);
    for (const auto& o : plan.points[t.point].overrides)
      add(results, csv_field(plain(o.substr(o.find('=') + 1))));
    add(results, std::to_string(t.seed));
    for (std::size_t f = 0; f < kSweepFigures.size(); ++f) {
      const auto it = std::find_if(summary.begin(), summary.end(),
                                   [&](const auto& kv) { return kv.first == kSweepFigures[f]; });
      if (it == summary.end()) return {path + ": no " + kSweepFigures[f], true};
      // null: the run's world has no leg body, so no score (io::summary_json); an empty field, no value.
      if (it->second == "null") {
        add(results, "");
        continue;
      }
      const double v = std::strtod(it->second.c_str(), nullptr);
      values[t.point][f].push_back(v);
      add(results, it->second);
    }
    results += "\n";
    finished.push_back(run_dir);
    ++status.runs;
  }
  std::string points = "point";
  for (const auto& a : plan.spec.grid) add(points, csv_field(a.key));
  points += ",figure,seeds,median,q1,q3,iqr,mean,mean_ci95_low,mean_ci95_high,iqm,ci_note\n";
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    bool few = false;
    for (std::size_t f = 0; f < kSweepFigures.size(); ++f) {
      const auto& v = values[p][f];
      if (v.empty()) continue;
      const SeedStats s = seed_stats(v);
      few = few || s.n < kFewSeeds;
      const std::string note =
          s.n < kFewSeeds ? "rests on " + std::to_string(s.n) + (s.n == 1 ? " seed" : " seeds") + ": rough"
                          : "";
      points += plan.points[p].id;
      for (const auto& o : plan.points[p].overrides) add(points, csv_field(plain(o.substr(o.find('=') + 1))));
      for (const std::string& field :
           {kSweepFigures[f], std::to_string(s.n), number(s.median), number(s.q1), number(s.q3),
            number(s.q3 - s.q1), number(s.mean), number(s.ci_low), number(s.ci_high), number(s.iqm), note}) {
        add(points, field);
      }
      points += "\n";
    }
    status.few_seed_points += few;
  }
  if (finished.empty()) return {dir + ": no finished task yet; nothing to aggregate", true};
  if (std::string e = io::write_atomic(dir + "/results.csv", results); !e.empty()) return {e, false};
  if (std::string e = io::write_atomic(dir + "/points.csv", points); !e.empty()) return {e, false};
  const ReportStatus r = write_report(finished, dir + "/report.html");
  if (!r.error.empty()) return {r.error, r.bad_input};
  return status;
}

}  // namespace autotelic::view
