#pragma once
// `autotelic sweep plan|run|slurm|status|aggregate` (io/sweep.hpp, view/sweep_aggregate.hpp; docs/sweeps.md).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace autotelic::cli {

/// The arguments of every sweep subcommand.
struct SweepArgs {
  std::string file, dir, out;
  std::string seeds;              ///< plan --seeds ("": the sweep file's)
  int trials = 0;                 ///< plan --trials (0: the sweep file's)
  std::vector<std::string> sets;  ///< plan --set key=value, in order
  int jobs = 1;
  int task = -1;
  bool array_task = false;
  int tasks_per_element = 0;
  std::string partition, time;
  int cpus_per_task = 1, max_parallel = 0, signal_before_s = 120;
  bool submit = false;
  CLI::App *plan = nullptr, *run = nullptr, *slurm = nullptr, *status = nullptr, *aggregate = nullptr;
};

/// Adds `sweep` and its subcommands to `app`, filling `args`; returns the `sweep` command.
CLI::App* add_sweep_command(CLI::App& app, SweepArgs& args);

/// Runs the sweep subcommand that was parsed; the process exit code (2 for bad input).
int sweep_command(const SweepArgs& args);

}  // namespace autotelic::cli
