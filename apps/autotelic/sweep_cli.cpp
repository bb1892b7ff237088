#include "sweep_cli.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/sweep.hpp"
#include "autotelic/view/sweep_aggregate.hpp"
#include "whole_number.hpp"

namespace autotelic::cli {
namespace {
namespace fs = std::filesystem;
using io::kExitBadInput;

// Set by SIGINT, SIGTERM or SIGUSR1 (Slurm's warning before the time limit): runs checkpoint and stop at
// their next trial boundary.
std::atomic<int> g_sweep_stop{0};

extern "C" void on_sweep_signal(int signo) { g_sweep_stop.store(signo); }

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigemptyset(&sa.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGUSR1}) sigaction(s, &sa, nullptr);
}

int bad(const std::string& message) {
  std::fprintf(stderr, "autotelic: %s\n", message.c_str());
  return kExitBadInput;
}

// The whole output of `command` (stdout), and its exit status.
int capture(const std::string& command, std::string& out) {
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  return pclose(p);
}

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

int plan_command(const SweepArgs& a) {
  io::SweepSpec spec;
  if (auto errors = io::read_sweep_file(a.file, spec); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return kExitBadInput;
  }
  if (auto errors = io::override_sweep(spec, {a.seeds, a.trials, a.sets}); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return kExitBadInput;
  }
  io::SweepPlan plan;
  if (auto errors = io::plan_sweep(spec, a.file, plan); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return kExitBadInput;
  }
  bool already = false, bad_input = false;
  if (std::string e = io::write_sweep_folder(a.out, plan, already, bad_input); !e.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return bad_input ? kExitBadInput : io::kExitIo;
  }
  const std::string what = plan.spec.agent.empty() ? std::to_string(plan.spec.trials) + " trials"
                                                   : "agent " + fs::path(plan.spec.agent).filename().string();
  std::printf("%zu points x %zu seeds = %zu tasks of %s%s %s\n", plan.points.size(),
              plan.tasks.size() / std::max<std::size_t>(1, plan.points.size()), plan.tasks.size(),
              what.c_str(), already ? " already planned in" : " planned in", a.out.c_str());
  return 0;
}

// A folder another version planned goes on, with a warning on stderr naming both versions.
void warn_of_version(const std::string& dir, const io::SweepPlan& plan) {
  if (const std::string w = io::version_warning(dir, plan); !w.empty())
    std::fprintf(stderr, "autotelic: warning: %s\n", w.c_str());
}

int run_command(const SweepArgs& a) {
  io::SweepPlan plan;
  if (std::string e = io::open_sweep(a.dir, plan); !e.empty()) return bad(e);
  warn_of_version(a.dir, plan);
  // Recorded in the folder as well: its runs may then differ from an unbroken sweep's.
  if (std::string e = io::note_sweep_version(a.dir, plan); !e.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return io::kExitIo;
  }
  io::SweepRunOptions o;
  o.jobs = a.jobs;
  const int n = static_cast<int>(plan.tasks.size());
  if (a.task >= 0) {
    if (a.task >= n)
      return bad("--task " + std::to_string(a.task) + ": the sweep has tasks 0-" + std::to_string(n - 1));
    o.only = {a.task};
  } else if (a.array_task) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    char* end = nullptr;
    const long element = id ? std::strtol(id, &end, 10) : -1;
    if (id == nullptr || *id == '\0' || *end != '\0' || element < 0) {
      return bad("--array-task: SLURM_ARRAY_TASK_ID is " +
                 std::string(id ? "\"" + std::string(id) + "\"" : "not set") +
                 " (an array element's index is expected)");
    }
    const int k = std::max(1, a.tasks_per_element);
    o.only = io::element_tasks(static_cast<int>(element), k, n);
    if (o.only.empty()) return bad("SLURM_ARRAY_TASK_ID " + std::string(id) + ": past the sweep's last task");
  }
  install_handlers();
  o.session.stop = &g_sweep_stop;
  o.session.on_warning = [](const std::string& w) {
    std::fprintf(stderr, "autotelic: warning: %s\n", w.c_str());
  };
  std::mutex mu;
  o.on_task = [&](const io::SweepTask& t, const io::SessionResult& r) {
    std::lock_guard lock(mu);
    std::printf("task %d %s seed %llu: %s\n", t.id, plan.points[t.point].id.c_str(),
                static_cast<unsigned long long>(t.seed),
                r.exit_code == 0     ? "done"
                : r.exit_code >= 128 ? "stopped"
                                     : "failed");
    std::fflush(stdout);
  };
  const io::SweepRunResult r = io::run_sweep(a.dir, plan, o);
  if (!r.session.message.empty()) std::fprintf(stderr, "autotelic: %s\n", r.session.message.c_str());
  std::fprintf(stderr, "autotelic: ran %d task(s); %d already done; %d held by other processes\n", r.ran,
               r.skipped_done, r.held_elsewhere);
  return r.session.exit_code;
}

int slurm_command(const SweepArgs& a) {
  io::SweepPlan plan;
  if (std::string e = io::open_sweep(a.dir, plan); !e.empty()) return bad(e);
  warn_of_version(a.dir, plan);
  std::string config;
  const int rc = capture("scontrol show config 2>/dev/null", config);
  const int max_array = rc == 0 ? io::parse_max_array_size(config) : io::kDefaultMaxArraySize;
  const io::ArrayPacking packing =
      io::pack_array(static_cast<int>(plan.tasks.size()), max_array, a.tasks_per_element);
  io::SlurmParams p{a.partition, a.time, a.cpus_per_task, a.max_parallel, a.signal_before_s};
  const std::string dir = absolute(a.dir);
  std::error_code ec;
  fs::create_directories(dir + "/slurm", ec);
  const std::string script = dir + "/" + io::kSweepScriptFile;
  const std::string bin = fs::read_symlink("/proc/self/exe", ec).string();
  if (std::string e = io::write_atomic(script, io::sweep_sbatch(dir, bin, p, packing)); !e.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", e.c_str());
    return io::kExitIo;
  }
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
  std::fprintf(stderr, "autotelic: wrote %s: %d element(s) of %d task(s) (MaxArraySize %d)\n", script.c_str(),
               packing.elements, packing.tasks_per_element, max_array);
  if (!a.submit) return 0;
  std::string out;
  const int s = capture("sbatch --parsable '" + script + "'", out);
  if (s != 0) {
    std::fprintf(stderr, "autotelic: sbatch failed (status %d): %s\n", s, out.c_str());
    return io::kExitIo;
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  std::printf("%s\n", out.substr(0, out.find(';')).c_str());
  return 0;
}

int status_command(const SweepArgs& a) {
  io::SweepPlan plan;
  if (std::string e = io::open_sweep(a.dir, plan); !e.empty()) return bad(e);
  warn_of_version(a.dir, plan);
  const io::SweepStatus s = io::sweep_status(a.dir, plan);
  const int total = static_cast<int>(plan.tasks.size());
  if (isatty(STDOUT_FILENO)) {
    constexpr int kWidth = 40;
    const int filled = total > 0 ? s.done * kWidth / total : kWidth;
    std::printf("[%.*s%*s] %d/%d\n", filled, "========================================", kWidth - filled, "",
                s.done, total);
  }
  std::printf("done %d\nrunning %d\npending %d\nfailed %d\n", s.done, s.running, s.pending, s.failed);
  for (const auto& f : s.failures) std::printf("failed: %s\n", f.c_str());
  return 0;
}

int aggregate_command(const SweepArgs& a) {
  if (io::SweepPlan plan; io::open_sweep(a.dir, plan).empty()) warn_of_version(a.dir, plan);
  const view::AggregateStatus s = view::aggregate_sweep(a.dir);
  if (!s.error.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", s.error.c_str());
    return s.bad_input ? kExitBadInput : io::kExitIo;
  }
  std::fprintf(
      stderr,
      "autotelic: wrote %s/results.csv, points.csv and report.html (%d runs; %d unfinished left out)\n",
      a.dir.c_str(), s.runs, s.missing);
  std::fprintf(stderr, "autotelic: the report: %s/report.html\n", a.dir.c_str());
  if (s.few_seed_points > 0) {
    std::fprintf(stderr,
                 "autotelic: %d point%s rest%s on fewer than %d seeds: %s bootstrap interval%s "
                 "(points.csv, ci_note) say%s little\n",
                 s.few_seed_points, s.few_seed_points == 1 ? "" : "s", s.few_seed_points == 1 ? "s" : "",
                 view::kFewSeeds, s.few_seed_points == 1 ? "its" : "their", s.few_seed_points == 1 ? "" : "s",
                 s.few_seed_points == 1 ? "s" : "");
  }
  return 0;
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepArgs& a) {
  CLI::App* sweep =
      app.add_subcommand("sweep", "Plan, run (here or as a Slurm job array) and aggregate a sweep");
  sweep->require_subcommand(1);
  a.plan = sweep->add_subcommand(
      "plan", "Validate a sweep file and write DIR/sweep.toml, DIR/base.toml and DIR/tasks.tsv");
  a.plan->add_option("sweep", a.file, "Sweep file (TOML; see sweeps/ and docs/sweeps.md)")->required();
  a.plan->add_option("--out", a.out, "Sweep folder to write")->required();
  a.plan->add_option(
      "--seeds", a.seeds,
      "Seeds A..B (\"A-B\", or one seed A) of every point, in place of the sweep file's seeds");
  a.plan->add_option("--trials", a.trials, "Trials per run, in place of the sweep file's trials")
      ->check(whole_number(1, kIntMax));
  a.plan
      ->add_option("--set", a.sets,
                   "Override a key of the base config for every point, e.g. --set run.checkpoint_every=10 "
                   "(repeatable; replaces the sweep file's [set] value of that key; kept in DIR/sweep.toml)")
      ->take_all();

  a.run = sweep->add_subcommand("run", "Run the sweep's unfinished tasks that no other process holds");
  a.run->add_option("dir", a.dir, "Sweep folder")->required();
  a.run->add_option("--jobs", a.jobs, "Tasks at once")->check(whole_number(1, kIntMax));
  CLI::Option* task =
      a.run->add_option("--task", a.task, "Run only task I (tasks.tsv)")->check(whole_number(0, kIntMax));
  CLI::Option* array = a.run->add_flag("--array-task", a.array_task,
                                       "Run the tasks of Slurm array element SLURM_ARRAY_TASK_ID");
  task->excludes(array);
  a.run
      ->add_option("--tasks-per-element", a.tasks_per_element,
                   "With --array-task: tasks per element (default 1)")
      ->check(whole_number(1, kIntMax));

  a.slurm = sweep->add_subcommand("slurm", "Write DIR/sweep.sbatch, a Slurm job array of the sweep");
  a.slurm->add_option("dir", a.dir, "Sweep folder (on a file system every node shares)")->required();
  a.slurm->add_option("--partition", a.partition, "Partition (default: the cluster's)");
  a.slurm->add_option("--time", a.time, "Time limit per element, e.g. 02:00:00");
  a.slurm->add_option("--cpus-per-task", a.cpus_per_task, "CPUs per element; its tasks run this many at once")
      ->check(whole_number(1, kIntMax));
  a.slurm->add_option("--max-parallel", a.max_parallel, "Elements at once (default: no limit)")
      ->check(whole_number(1, kIntMax));
  a.slurm
      ->add_option("--tasks-per-element", a.tasks_per_element,
                   "Tasks per element (default: the fewest that fit MaxArraySize)")
      ->check(whole_number(1, kIntMax));
  a.slurm
      ->add_option("--signal-before", a.signal_before_s,
                   "Seconds before the time limit at which elements checkpoint and requeue (default 120)")
      ->check(whole_number(1, kIntMax));
  a.slurm->add_flag("--submit", a.submit, "Submit it with sbatch and print the job id");

  a.status = sweep->add_subcommand("status", "Count the sweep's tasks: done, running, pending, failed");
  a.status->add_option("dir", a.dir, "Sweep folder")->required();

  a.aggregate =
      sweep->add_subcommand("aggregate", "Write DIR/results.csv, DIR/points.csv and DIR/report.html");
  a.aggregate->add_option("dir", a.dir, "Sweep folder")->required();
  return sweep;
}

int sweep_command(const SweepArgs& a) {
  if (*a.plan) return plan_command(a);
  if (*a.run) return run_command(a);
  if (*a.slurm) return slurm_command(a);
  if (*a.status) return status_command(a);
  if (*a.aggregate) return aggregate_command(a);
  return kExitBadInput;
}

}  // namespace autotelic::cli
