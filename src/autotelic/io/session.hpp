#pragma once
// A run in its folder, from start to finish, surviving kills: the folder holds config.toml and VERSION from
// the start, trials.csv and checkpoint.bin from each checkpoint on, and network.bin and summary.json (written
// last: it marks a finished run) at the end. Every file is replaced atomically (io/atomic_file.hpp), so a
// kill at any instant leaves the old or the new file, whole. `--resume` continues from the last checkpoint
// so that the finished folder has the same bytes as a run that was never stopped.
//
// The session drives experiment::step through experiment::run_trial; the recording, the frames, the
// checkpoints and the caller's own observer (the live view) watch it from RunState::observers.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/observer.hpp"

namespace autotelic::io {

/// How a session reports and when it stops early.
struct SessionOptions {
  /// When it holds a signal number (not 0), runs stop at the next trial boundary after a checkpoint.
  const std::atomic<int>* stop = nullptr;
  std::function<void(int trials_done, int trials_total)> on_trial;  ///< progress of a single run
  experiment::Observer* watch = nullptr;  ///< watches a single run's steps (the live view); not owned
  /// Watches each run the session drives (a single run, each seed, each resumed run) when `watch` does
  /// not: called with the run's folder and config from the thread that drives it, before its first step;
  /// the observer it returns (nullptr: none) must outlive the run. The browser page (view/serve_feed.hpp).
  std::function<experiment::Observer*(const std::string& dir, const experiment::Config& config)> watch_run;
  std::function<void(std::uint64_t seed, int done, int total)> on_seed;  ///< progress of a multi-seed run
  /// What the user should know though the run goes on (a folder started by another version resumed); may
  /// be called from several threads at once.
  std::function<void(const std::string& warning)> on_warning;
};

/// How a session ended: the process exit code and what to tell the user ("" when there is nothing to say).
struct SessionResult {
  /// 0 done, 1 I/O failure, 2 bad input, 3 non-finite numbers, 128 + N stopped by signal N
  int exit_code = 0;
  std::string message;
};

inline constexpr int kExitIo = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumeric = 3;

/// Runs `config` into the folder `dir` (which must not exist or be empty, or be replaced: the caller checks).
SessionResult run_new(const std::string& dir, const experiment::Config& config,
                      const SessionOptions& options);

/// Runs every seed of `seeds` into dir/seed-K, `jobs` at a time; dir keeps config.toml and seeds.txt so that
/// the whole set can be resumed.
SessionResult run_seeds(const std::string& dir, const experiment::Config& base,
                        const std::vector<std::uint64_t>& seeds, int jobs, const SessionOptions& options);

/// Continues the run (or every unfinished seed of the multi-seed run) in `dir`. A finished run is left alone.
/// The checkpoint must have been made with config.toml's values, key by key (a key config.toml does not name
/// is at its default: no difference); a run folder that VERSION says another version started goes on, with
/// a warning (options.on_warning) and a line in its resumed.log.
SessionResult resume(const std::string& dir, int jobs, const SessionOptions& options);

/// Parses "A-B" or "A" into seeds A..B; false on a malformed or reversed range.
bool parse_seed_range(const std::string& text, std::vector<std::uint64_t>& seeds);

}  // namespace autotelic::io
