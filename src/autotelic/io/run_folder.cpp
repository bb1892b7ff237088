#include "autotelic/io/run_folder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "autotelic/core/version.hpp"

namespace autotelic::io {
using experiment::Config;
using experiment::TrialRecord;
namespace fs = std::filesystem;
namespace {

std::string fixed(double v, int digits = 6) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double mean_score(const std::vector<TrialRecord>& t, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < t.size(); ++i) sum += t[i].score;
  return t.size() > from ? sum / static_cast<double>(t.size() - from) : 0.0;
}

}  // namespace

std::string trials_csv(const std::vector<TrialRecord>& trials) {
  std::string out = std::string(kTrialsCsvHeader) + "\n";
  append_trials_csv_rows(trials, 0, out);
  return out;
}

void append_trials_csv_rows(const std::vector<TrialRecord>& trials, std::size_t from, std::string& out) {
  for (std::size_t i = from; i < trials.size(); ++i) {
    const TrialRecord& r = trials[i];
    out += std::to_string(r.trial) + "," + std::to_string(r.steps) + "," + fixed(r.score) + "," +
           fixed(r.bearing_score) + "," + fixed(r.visible) + "," + fixed(r.tss) + "," +
           std::to_string(r.reward_pos) + "," + std::to_string(r.reward_neg) + "," +
           std::to_string(r.reward_zero) + "," + fixed(r.tau_mean) + "\n";
  }
}

std::string summary_json(const Config& config, const std::vector<TrialRecord>& trials) {
  const std::size_t n = trials.size();
  const std::size_t last10 = n > 10 ? n - 10 : 0;
  double best = 0.0;
  int best_trial = 0;
  for (const TrialRecord& r : trials) {
    if (r.score > best) {
      best = r.score;
      best_trial = r.trial;
    }
  }
  std::string out = "{\n";
  out += "  \"version\": \"" + std::string(kVersion) + "\",\n";
  out += "  \"seed\": " + std::to_string(config.run.seed) + ",\n";
  out += "  \"controller\": \"" + config.run.controller + "\",\n";
  out += "  \"signal\": \"" + config.learning.signal + "\",\n";
  out += "  \"trials\": " + std::to_string(n) + ",\n";
  out += "  \"mean_score\": " + fixed(mean_score(trials, 0)) + ",\n";
  out += "  \"mean_score_last10\": " + fixed(mean_score(trials, last10)) + ",\n";
  out += "  \"final_score\": " + fixed(n ? trials.back().score : 0.0) + ",\n";
  out += "  \"best_score\": " + fixed(best) + ",\n";
  out += "  \"best_trial\": " + std::to_string(best_trial) + "\n";
  out += "}\n";
  return out;
}

std::string check_out_dir(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return dir + ": exists and is not a folder";
  if (fs::is_empty(dir, ec) || force) return "";
  return dir + ": folder exists and is not empty (use --force to replace it)";
}

}  // namespace autotelic::io
