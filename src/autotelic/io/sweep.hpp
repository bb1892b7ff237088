#pragma once
// A sweep: many runs of one base config over a grid of keys and a range of seeds, planned once into a folder
// and run there by any number of processes, on this machine or as the elements of a Slurm job array.
//
//   DIR/sweep.toml     the sweep, resolved (format, version, base = "base.toml", seeds, trials,
//                      [grid], [set])
//   DIR/base.toml      the base config, resolved (experiment::to_toml)
//   DIR/tasks.tsv      one row per task: task id, point id, seed, the point's grid overrides
//   DIR/points/POINT/seed-K/   one run folder per task (io/session.hpp), finished when summary.json is there
//   DIR/claims/T.G     who runs task T: generation G of its claim (created exclusively, by link())
//   DIR/sweep.sbatch   the Slurm job array (sweep_sbatch)
//   DIR/agent/task-T.toml, task-T.log   an agent sweep's: task T's config, its agent's stdout and stderr
//
// Points are the product of the grid's lists, the first key varying slowest (keys in file order); tasks are
// points x seeds, seeds varying fastest. Ids follow that order, so the same sweep file always gives the same
// ids. A task's config is the base, then [set], then the point's values, then run.seed and run.trials.
//
// Agents. A sweep file that names `agent` (a program, relative to the sweep file) runs it for each task
// instead of a C++ learner (io/agent_task.hpp): keys `agent.NAME` in [set] and [grid] are its arguments, not
// config keys. An agent has no checkpoint: a task found begun is started anew.
//
// Claims. A process runs task T only while it holds T's newest claim, a file T.G written whole and linked
// into place (link() fails when the name exists, so at most one process holds each generation) that names its
// host and pid and a lease time it renews. A claim whose holder is dead (same host, no such pid), whose lease
// ran out, or which its holder released, may be superseded by creating T.(G+1), again exclusively: of several
// processes taking over, one wins.

#include <atomic>
#include <cstdint>
#include <ctime>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/io/session.hpp"

namespace autotelic::io {

inline constexpr const char* kSweepFile = "sweep.toml";
inline constexpr const char* kSweepBaseFile = "base.toml";
inline constexpr const char* kTasksFile = "tasks.tsv";
inline constexpr const char* kSweepScriptFile = "sweep.sbatch";
inline constexpr const char* kPointsDir = "points";
inline constexpr const char* kClaimsDir = "claims";
inline constexpr const char* kAgentDir = "agent";
/// The version of the sweep folder's layout, kept in sweep.toml as `format`.
inline constexpr int kSweepFormat = 1;
/// Slurm's default MaxArraySize, used where no `scontrol show config` says otherwise.
inline constexpr int kDefaultMaxArraySize = 1001;

/// One key of the grid and the values it takes, each as TOML text ("2.5", "\"visual-centroid\"").
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// A sweep file, read.
struct SweepSpec {
  std::string base_toml;          ///< the base config, resolved (to_toml)
  std::vector<SweepAxis> grid;    ///< in file order
  std::vector<std::string> sets;  ///< fixed overrides, "key=value", in file order
  std::string seeds;              ///< "A-B" or "A"
  int trials = 0;                 ///< trials per run
  std::string agent;              ///< the agent program, absolute ("": the config's C++ learner)
};

/// One point of the grid: its id ("p000") and one value of every axis as overrides ("key=value").
struct SweepPoint {
  std::string id;
  std::vector<std::string> overrides;
};

/// One run of the sweep.
struct SweepTask {
  int id = 0;
  int point = 0;  ///< index into SweepPlan::points
  std::uint64_t seed = 0;
};

/// A sweep's points and tasks, in id order.
struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepPoint> points;
  std::vector<SweepTask> tasks;
  std::string planned_by;  ///< open_sweep: the version of the build that planned the folder (its sweep.toml)
};

/// Reads the sweep file `path`: `base` (a config file, relative to the sweep file), `seeds`, `trials`,
/// `agent` (a program, relative to the sweep file), `[grid]` (every key a list) and `[set]`; keys may be
/// dotted or quoted. Returns the errors, each naming the
/// file and key; empty means fine.
std::vector<std::string> read_sweep_file(const std::string& path, SweepSpec& out);

/// What `autotelic sweep plan` may change for every point of a sweep file: its seeds, its trials and fixed
/// keys of its base config.
struct SweepOverrides {
  std::string seeds;              ///< "A-B" or "A" in place of the file's `seeds` ("": the file's)
  int trials = 0;                 ///< in place of the file's `trials` (0: the file's)
  std::vector<std::string> sets;  ///< "key=value", in order: into [set], replacing the key there if it is
};

/// Applies `overrides` to `spec`, so that the sweep.toml planned from it records them. A value of a set that
/// does not read as TOML is taken as a string (as `run --set` takes it). Returns the errors, each naming the
/// flag (a bad seed range or trial count, a set without '=', run.seed or run.trials, a key of the grid);
/// empty means fine. What the keys and values do to every point's config plan_sweep checks, as for [set].
std::vector<std::string> override_sweep(SweepSpec& spec, const SweepOverrides& overrides);

/// Plans `spec` into points and tasks and validates every point's config as `autotelic run` would.
/// `source` names the sweep file in messages. Returns the errors; empty means fine.
std::vector<std::string> plan_sweep(const SweepSpec& spec, const std::string& source, SweepPlan& out);

/// The config of `task` (without the agent's arguments).
experiment::ConfigResult task_config(const SweepPlan& plan, const SweepTask& task);

/// The arguments `task`'s agent gets after --config, --seed and --run-dir: its `agent.NAME` keys, [set]'s
/// then the point's (io::agent_arguments).
std::vector<std::string> task_agent_arguments(const SweepPlan& plan, const SweepTask& task);

/// The resolved sweep.toml of `spec`, with this build's version.
std::string sweep_toml(const SweepSpec& spec);

/// tasks.tsv: "task\tpoint\tseed\toverrides", the overrides separated by spaces.
std::string tasks_tsv(const SweepPlan& plan);

/// Writes the planned sweep into `dir`, whole or not at all (built beside it, then renamed into place). A
/// `dir` that already holds the same plan is left alone (`already` set). Returns "" or the reason;
/// `bad_input` says whether that reason is the caller's (exit 2: `dir` holds something else) or the disk's.
std::string write_sweep_folder(const std::string& dir, const SweepPlan& plan, bool& already, bool& bad_input);

/// Reads the sweep folder `dir` back and checks it: its format and tasks.tsv. A folder planned by another
/// build's version is read too (`out.planned_by` says which, version_warning what to tell the user): a
/// sweep resumed after an upgrade goes on. Returns "" or an error naming the file.
std::string open_sweep(const std::string& dir, SweepPlan& out);

/// "" for a folder this build planned; else the warning that its runs may differ byte for byte from those
/// of the build that planned it, naming both versions.
std::string version_warning(const std::string& dir, const SweepPlan& plan);

/// The line DIR/resumed.log gains when a build of another version than the planner's runs the sweep.
std::string sweep_resumed_log_line(const std::string& version, const std::string& planned_by);

/// For a folder another version planned, appends sweep_resumed_log_line to DIR/resumed.log (one append, so
/// that processes on several nodes each add a whole line); nothing for this build's own. "" or the reason.
std::string note_sweep_version(const std::string& dir, const SweepPlan& plan);

/// The run folder of `task`: DIR/points/POINT/seed-K.
std::string task_dir(const std::string& dir, const SweepPlan& plan, const SweepTask& task);

/// True when the run folder `run_dir` is finished (summary.json is there).
bool task_done(const std::string& run_dir);

/// A claim file, read.
struct ClaimInfo {
  int generation = -1;  ///< -1: the task was never claimed
  std::string host;
  long long pid = 0;
  std::time_t lease_until = 0;  ///< seconds since the epoch
  std::string state;            ///< "running", "released", "done" or "failed"
  std::string note;             ///< failed: the run's exit code and message
};

/// How long a claim lasts without renewal, and how often the holder renews it.
struct ClaimParams {
  int lease_s = 60;      ///< s
  int heartbeat_s = 10;  ///< s
};

/// Task `task`'s newest claim in `claims_dir`.
ClaimInfo read_claim(const std::string& claims_dir, int task);

/// True when `claim` keeps others off its task at time `now`: running, its lease not run out, and, on this
/// host, its process alive. A failed claim also keeps its task (runs are deterministic; it would fail again).
bool claim_holds(const ClaimInfo& claim, std::time_t now);

/// Takes task `task`: a claim when none was made or the newest does not hold. Returns the claim file's path
/// or "" when someone else holds the task (or won the race to take it).
std::string take_claim(const std::string& claims_dir, int task, const ClaimParams& params);

/// Rewrites the claim at `path` (ours) with `state` and a fresh lease. Returns "" or an error.
std::string renew_claim(const std::string& path, const std::string& state, const ClaimParams& params,
                        const std::string& note = "");

/// How a sweep's processes run its tasks.
struct SweepRunOptions {
  int jobs = 1;           ///< tasks at once (threads)
  std::vector<int> only;  ///< the tasks to run (empty: all)
  ClaimParams claims;
  /// its stop flag ends the sweep at the next trial boundary; on_trial runs per task
  SessionOptions session;
  std::function<void(const SweepTask&, const SessionResult&)> on_task;  ///< after each task this process ran
};

/// What run_sweep did.
struct SweepRunResult {
  SessionResult session;   ///< 0, or the first failure's code and message, or 128 + N when stopped
  int ran = 0;             ///< tasks this process ran to their end
  int skipped_done = 0;    ///< already finished
  int held_elsewhere = 0;  ///< claimed by a live process (or failed before)
};

/// Runs the unfinished tasks of the sweep folder `dir` (opened as `plan`) that this process can claim.
SweepRunResult run_sweep(const std::string& dir, const SweepPlan& plan, const SweepRunOptions& options);

/// The tasks of a sweep by state.
struct SweepStatus {
  int done = 0, running = 0, pending = 0, failed = 0;
  std::vector<std::string> failures;  ///< "task T (POINT seed K): note"
};

/// Where every task of `plan` in `dir` stands now.
SweepStatus sweep_status(const std::string& dir, const SweepPlan& plan);

/// How a sweep becomes a Slurm job array: `tasks_per_element` tasks per element, `elements` elements.
struct ArrayPacking {
  int tasks_per_element = 1;
  int elements = 0;
};

/// The fewest tasks per element (at least `requested`) that fit `tasks` into `max_array_size` elements.
ArrayPacking pack_array(int tasks, int max_array_size, int requested);

/// The tasks of array element `element`: [element * k, min(tasks, element * k + k)).
std::vector<int> element_tasks(int element, int tasks_per_element, int tasks);

/// MaxArraySize from the text of `scontrol show config`, or kDefaultMaxArraySize when it says none.
int parse_max_array_size(std::string_view scontrol_output);

/// What sweep.sbatch asks of Slurm.
struct SlurmParams {
  std::string partition;      ///< "" for the cluster's default
  std::string time;           ///< the time limit ("" for the partition's), e.g. "02:00:00"
  int cpus_per_task = 1;      ///< also the tasks run at once in an element (--jobs)
  int max_parallel = 0;       ///< elements at once (0: no limit)
  int signal_before_s = 120;  ///< s: SIGUSR1 this long before the time limit: checkpoint and requeue
};

/// sweep.sbatch for the sweep folder `dir` (absolute) run by the binary `bin` (absolute), `packing` as above.
std::string sweep_sbatch(const std::string& dir, const std::string& bin, const SlurmParams& params,
                         const ArrayPacking& packing);

}  // namespace autotelic::io
