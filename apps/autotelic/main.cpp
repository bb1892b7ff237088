// The command line: args -> Config -> run -> exit code. Bad input exits 2 and leaves no output behind.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "autotelic/run/config.hpp"
#include "autotelic/run/experiment.hpp"
#include "autotelic/run/output.hpp"
#include "autotelic/run/version.hpp"

namespace {

constexpr int kExitBadInput = 2;

struct RunArgs {
  std::string config;
  std::vector<std::string> sets;
  long long seed = -1;
  std::string seeds;
  int jobs = 0;
  int trials = -1;
  std::string out;
  int frames = 0;
  bool force = false;
};

int report(const std::vector<std::string>& errors) {
  for (const auto& e : errors) std::fprintf(stderr, "autotelic: %s\n", e.c_str());
  return kExitBadInput;
}

void progress_bar(int done, int total) {
  constexpr int kWidth = 40;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\r[%.*s%*s] trial %d/%d", filled, "========================================",
               kWidth - filled, "", done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

// "A-B" or "A": the seeds A..B. Returns false on a malformed range.
bool parse_seeds(const std::string& text, std::vector<std::uint64_t>& seeds) {
  const auto dash = text.find('-');
  std::uint64_t lo = 0, hi = 0;
  try {
    std::size_t used = 0;
    lo = std::stoull(text.substr(0, dash), &used);
    if (used != text.substr(0, dash).size()) return false;
    hi = lo;
    if (dash != std::string::npos) {
      const std::string rest = text.substr(dash + 1);
      hi = std::stoull(rest, &used);
      if (used != rest.size()) return false;
    }
  } catch (const std::exception&) {
    return false;
  }
  constexpr std::uint64_t kMaxSeeds = 100000;
  if (hi < lo || hi - lo >= kMaxSeeds || text.find_first_not_of("0123456789-") != std::string::npos) return false;
  for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
  return true;
}

// Runs every seed into OUT/seed-K, `jobs` at a time. Each seed's folder depends on its seed alone.
int run_seeds(const autotelic::run::Config& base, const std::vector<std::uint64_t>& seeds, int jobs,
              const std::string& out, int frames) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return report({out + ": cannot create: " + ec.message()});
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0};
  std::mutex io;
  std::size_t done = 0;
  const bool tty = isatty(STDERR_FILENO);
  auto worker = [&]() {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      autotelic::run::Config c = base;
      c.run.seed = seeds[i];
      autotelic::run::RunOptions options;
      options.frames = frames;
      const auto result = autotelic::run::run_experiment(c, options);
      const std::string dir = out + "/seed-" + std::to_string(seeds[i]);
      const std::string e = autotelic::run::write_run_folder(dir, c, result);
      std::lock_guard lock(io);
      ++done;
      if (!e.empty()) {
        std::fprintf(stderr, "autotelic: %s\n", e.c_str());
        ++failures;
      } else if (tty) {
        progress_bar(static_cast<int>(done), static_cast<int>(seeds.size()));
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(seeds.size())));
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failures > 0) return 1;
  std::fprintf(stderr, "autotelic: wrote %zu seed folders in %s\n", seeds.size(), out.c_str());
  return 0;
}

int run_command(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("run.seed=" + std::to_string(a.seed));
  if (a.trials >= 0) sets.push_back("run.trials=" + std::to_string(a.trials));
  autotelic::run::ConfigResult loaded = autotelic::run::load_config(a.config, sets);
  if (!loaded.ok()) return report(loaded.errors);
  std::vector<std::uint64_t> seeds;
  if (!a.seeds.empty() && !parse_seeds(a.seeds, seeds)) {
    return report({"--seeds " + a.seeds + ": expected A-B with A <= B (or one seed A)"});
  }
  if (const std::string e = autotelic::run::check_out_dir(a.out, a.force); !e.empty()) return report({e});
  if (!seeds.empty()) {
    const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return run_seeds(loaded.config, seeds, jobs, a.out, a.frames);
  }

  autotelic::run::RunOptions options;
  options.frames = a.frames;
  if (isatty(STDERR_FILENO)) options.on_trial = progress_bar;
  const autotelic::run::RunResult result = autotelic::run::run_experiment(loaded.config, options);
  if (const std::string e = autotelic::run::write_run_folder(a.out, loaded.config, result); !e.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return 1;
  }
  std::fprintf(stderr, "autotelic: wrote %s (%zu trials)\n", a.out.c_str(), result.trials.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"autotelic: self-motivated, task-independent reinforcement learning for robots\n"
               "(Meeden, Marshall & Blank 2004)"};
  app.set_version_flag("--version", std::string(autotelic::kVersion));
  app.require_subcommand(1);

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run an experiment and write its run folder");
  run_cmd->add_option("config", run.config, "TOML config file (see configs/)")->required();
  run_cmd->add_option("--set", run.sets, "Override a config key, e.g. --set world.wall_radius_m=2.5 (repeatable)")
      ->take_all();
  CLI::Option* seed_opt = run_cmd->add_option("--seed", run.seed, "Run seed (same as --set run.seed=N)")
                              ->check(CLI::NonNegativeNumber);
  CLI::Option* seeds_opt = run_cmd->add_option(
      "--seeds", run.seeds, "Run seeds A..B (\"A-B\"), each into OUT/seed-K; bytes per seed as with --seed K");
  run_cmd->add_option("--jobs", run.jobs, "With --seeds: run this many seeds at once (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--trials", run.trials, "Number of trials (same as --set run.trials=N)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--out", run.out, "Run folder to write: config.toml, trials.csv, summary.json, frames/")
      ->required();
  run_cmd->add_option("--frames", run.frames, "Also write the camera images of the first N steps to OUT/frames/")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--force", run.force, "Replace OUT if it exists and is not empty");
  seeds_opt->excludes(seed_opt);

  CLI::App* keys_cmd = app.add_subcommand("keys", "List every config key with its type, default and meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  if (*run_cmd) return run_command(run);
  if (*keys_cmd) {
    std::fputs(autotelic::run::describe_keys().c_str(), stdout);
    return 0;
  }
  return 0;
}
