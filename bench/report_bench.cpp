// The report over 10 seeds x 2000 trials (it must take under 5 s), and what recording adds to a trial.
// The run folders are synthetic but have the real files' sizes: trials.csv of 2000 rows, config.toml,
// summary.json and a recording.bin of four recorded trials of 360 steps each.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/experiment/recording.hpp"
#include "autotelic/view/report.hpp"

using namespace autotelic;
namespace fs = std::filesystem;

namespace {

constexpr int kSeeds = 10;
constexpr int kTrials = 2000;
constexpr int kStepsPerTrial = 360;

// A recorded trial whose decoy drifts across the view.
void fill_trial(run::TrialRecording& tr, core::Rng& rng) {
  tr.steps = kStepsPerTrial;
  for (int k = 0; k < tr.steps; ++k) {
    run::RecordedStep& st = tr.step[k];
    st.leg = k < kStepsPerTrial / 2 ? 0 : 1;
    st.flags = run::RecordedStep::kHasFeedback | run::RecordedStep::kDecoyInView |
               (k % 180 ? run::RecordedStep::kHasPrediction | run::RecordedStep::kHasCentroid : 0);
    st.r = static_cast<std::int8_t>(rng.uniform() < 0.3 ? 1 : -1);
    st.tau = 50.0f;
    st.level = static_cast<std::uint8_t>(rng.uniform() * 9);
    const double a = 2.0 * 3.14159265 * k / kStepsPerTrial;
    st.decoy_x_m = static_cast<float>(1.5 * std::cos(a + 1.57));
    st.decoy_y_m = static_cast<float>(1.5 * std::sin(a + 1.57));
    st.decoy_bearing_rad = static_cast<float>(0.5 * std::sin(a));
    const int col = 10 + k % 20;
    st.centroid_col = static_cast<float>(col + 1.5);
    st.centroid_row = 4.5f;
    for (int row = 3; row < 7; ++row) {
      for (int c = col; c < col + 4; ++c) {
        tr.s[k * 400 + row * 40 + c] = 255;
        tr.p[k * 400 + row * 40 + c] = static_cast<std::uint8_t>(rng.uniform() * 255);
        tr.e[k * 400 + row * 40 + c] = static_cast<std::int8_t>(rng.uniform() * 127);
      }
    }
  }
}

// OUT/seed-1 .. seed-10, made once.
const fs::path& runs_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("autotelic-report-bench-" + std::to_string(getpid()));
    fs::remove_all(d);
    core::Rng rng(7);
    for (int seed = 1; seed <= kSeeds; ++seed) {
      run::Config c;
      c.run.seed = static_cast<std::uint64_t>(seed);
      c.run.trials = kTrials;
      c.record.trials.text = "first,44,mid,last";
      std::vector<run::TrialRecord> trials;
      for (int t = 1; t <= kTrials; ++t) {
        run::TrialRecord r;
        r.trial = t;
        r.steps = kStepsPerTrial;
        r.score = 0.5 + 0.3 * std::exp(-t / 500.0) * rng.uniform();
        r.bearing_score = r.score;
        r.visible = 0.35;
        r.tss = 0.6 * std::exp(-t / 300.0) + 0.1;
        r.reward_pos = 80;
        r.reward_neg = 250;
        r.reward_zero = 30;
        r.tau_mean = 70.0;
        trials.push_back(r);
      }
      run::RunResult result;
      result.trials = trials;
      result.recording = run::make_recording(c);
      for (run::TrialRecording& tr : result.recording.trials) fill_trial(tr, rng);
      const fs::path sd = d / ("seed-" + std::to_string(seed));
      if (const std::string e = run::write_run_folder(sd.string(), c, result); !e.empty()) std::abort();
    }
    return d;
  }();
  return dir;
}

void BM_ReportTenSeedsOf2000Trials(benchmark::State& state) {
  const fs::path out = runs_dir() / "report.html";
  for (auto _ : state) {
    const run::ReportStatus s = run::write_report({runs_dir().string()}, out.string());
    if (!s.error.empty()) state.SkipWithError(s.error.c_str());
  }
  state.counters["html_bytes"] = static_cast<double>(fs::file_size(out));
}

void BM_ReportHtmlFromReadFolders(benchmark::State& state) {
  std::vector<std::string> dirs;
  run::find_run_folders({runs_dir().string()}, dirs);
  std::vector<run::RunFolder> folders(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) run::read_run_folder(dirs[i], folders[i]);
  for (auto _ : state) benchmark::DoNotOptimize(run::report_html(folders));
}

// One trial of the learner, its steps recorded or not: the cost of recording per recorded trial.
void trial(benchmark::State& state, const char* record) {
  run::Config config;
  config.run.trials = 1;
  config.record.trials.text = record;
  run::RunOptions options;
  for (auto _ : state) {
    run::RunState s = run::start_run(config, options);
    run::run_trial(s, options);
    benchmark::DoNotOptimize(s.trials.data());
  }
}

void BM_TrialNotRecorded(benchmark::State& state) { trial(state, ""); }
void BM_TrialRecorded(benchmark::State& state) { trial(state, "1"); }

}  // namespace

BENCHMARK(BM_ReportTenSeedsOf2000Trials)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ReportHtmlFromReadFolders)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialNotRecorded)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialRecorded)->Unit(benchmark::kMillisecond);
