// The report over 10 seeds x 2000 trials (it must take under 5 s), and what recording adds to a trial.
// The run folders are real: one multi-seed run of the session (io::run_seeds, as `autotelic run --seeds
// 1-10`) of tests/data/tiny_learner.toml's config for 2000 trials, recording four trials, made once per
// process (about 35 s of steps, two seeds at a time) and removed at exit.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "autotelic/experiment/recording.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"
#include "autotelic/view/report.hpp"

using namespace autotelic;
namespace fs = std::filesystem;

namespace {

constexpr int kSeeds = 10;
constexpr int kTrials = 2000;
constexpr int kJobs = 2;  // seeds run at a time while the folders are made

// tests/data/tiny_learner.toml's values (the learner, error-centroid, seed per folder) for kTrials trials.
experiment::Config bench_config() {
  experiment::Config c;
  c.run.controller = "learner";
  c.learning.signal = "error-centroid";
  c.run.trials = kTrials;
  c.record.trials.text = "first,44,mid,last";
  return c;
}

// OUT/seed-1 .. seed-10 with OUT's config.toml and seeds.txt, made once; removed when the process ends.
struct RunsDir {
  fs::path dir = fs::temp_directory_path() / ("autotelic-report-bench-" + std::to_string(getpid()));
  RunsDir() {
    fs::remove_all(dir);
    std::vector<std::uint64_t> seeds;
    for (int s = 1; s <= kSeeds; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
    const io::SessionResult r = io::run_seeds(dir.string(), bench_config(), seeds, kJobs, {});
    if (r.exit_code != 0) {
      std::fprintf(stderr, "report_bench: %s\n", r.message.c_str());
      std::abort();
    }
  }
  ~RunsDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& runs_dir() {
  static const RunsDir runs;
  return runs.dir;
}

void BM_ReportTenSeedsOf2000Trials(benchmark::State& state) {
  const fs::path out = runs_dir() / "report.html";
  for (auto _ : state) {
    const view::ReportStatus s = view::write_report({runs_dir().string()}, out.string());
    if (!s.error.empty()) state.SkipWithError(s.error.c_str());
  }
  state.counters["html_bytes"] = static_cast<double>(fs::file_size(out));
}

void BM_ReportHtmlFromReadFolders(benchmark::State& state) {
  std::vector<std::string> dirs;
  io::find_run_folders({runs_dir().string()}, dirs);
  std::vector<io::RunFolder> folders(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) io::read_run_folder(dirs[i], folders[i]);
  for (auto _ : state) benchmark::DoNotOptimize(view::report_html(folders));
}

// One trial of the learner, its steps recorded or not: the cost of recording per recorded trial. The
// recorder watches the step as in the session (io/session.cpp); with nothing to record it only returns.
void trial(benchmark::State& state, const char* record) {
  experiment::Config config;
  config.run.trials = 1;
  config.record.trials.text = record;
  for (auto _ : state) {
    experiment::RunState s = experiment::start_run(config);
    experiment::Recording recording = experiment::make_recording(config);
    experiment::Recorder recorder(recording);
    s.observers.push_back(&recorder);
    experiment::run_trial(s);
    benchmark::DoNotOptimize(s.trials.data());
    benchmark::DoNotOptimize(recording.trials.data());
  }
}

void BM_TrialNotRecorded(benchmark::State& state) { trial(state, ""); }
void BM_TrialRecorded(benchmark::State& state) { trial(state, "1"); }

}  // namespace

BENCHMARK(BM_ReportTenSeedsOf2000Trials)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ReportHtmlFromReadFolders)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialNotRecorded)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrialRecorded)->Unit(benchmark::kMillisecond);
