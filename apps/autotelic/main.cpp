// The command line: args -> Config -> run -> exit code. Bad input exits 2 and leaves no output behind.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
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

int run_command(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("run.seed=" + std::to_string(a.seed));
  if (a.trials >= 0) sets.push_back("run.trials=" + std::to_string(a.trials));
  autotelic::run::ConfigResult loaded = autotelic::run::load_config(a.config, sets);
  if (!loaded.ok()) return report(loaded.errors);
  if (const std::string e = autotelic::run::check_out_dir(a.out, a.force); !e.empty()) return report({e});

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
  run_cmd->add_option("--seed", run.seed, "Run seed (same as --set run.seed=N)")->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--trials", run.trials, "Number of trials (same as --set run.trials=N)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--out", run.out, "Run folder to write: config.toml, trials.csv, summary.json, frames/")
      ->required();
  run_cmd->add_option("--frames", run.frames, "Also write the camera images of the first N steps to OUT/frames/")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--force", run.force, "Replace OUT if it exists and is not empty");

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
