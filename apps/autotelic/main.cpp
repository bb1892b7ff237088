// The command line: args -> Config -> run -> exit code. Bad input exits 2 and leaves no output behind.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "autotelic/core/nearest.hpp"
#include "autotelic/core/version.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/experiment/toml_value.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/io/session.hpp"
#include "autotelic/view/live.hpp"
#include "autotelic/view/report.hpp"
#include "autotelic/view/serve_data.hpp"
#include "serve_cli.hpp"
#include "sweep_cli.hpp"
#include "whole_number.hpp"

namespace {

namespace experiment = autotelic::experiment;
namespace io = autotelic::io;
namespace view = autotelic::view;
using autotelic::cli::kIntMax;
using autotelic::cli::whole_number;
using io::kExitBadInput;

// --seed is a long long (-1: not given).
constexpr long long kSeedMax = std::numeric_limits<long long>::max();

// Set by SIGINT / SIGTERM; runs checkpoint and stop at the next trial boundary.
std::atomic<int> g_stop_signal{0};

extern "C" void on_stop_signal(int signo) { g_stop_signal.store(signo); }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct RunArgs {
  std::string config;
  std::vector<std::string> sets;
  long long seed = -1;
  std::string seeds;
  int jobs = 0;
  int trials = -1;
  std::string out;
  int frames = -1;
  bool force = false;
  std::string resume;
  std::string init_network;
  bool live = false;
  std::string live_rate;            ///< --live-rate: steps per second or "real" ("": as fast as it goes)
  autotelic::cli::ServeArgs serve;  ///< --serve [PORT] and its flags
};

struct EvalArgs {
  std::string network;
  std::string config;
  std::vector<std::string> sets;
  long long seed = -1;
  int trials = -1;
  std::string out;
  bool force = false;
};

int report(const std::vector<std::string>& errors) {
  for (const auto& e : errors) std::fprintf(stderr, "autotelic: %s\n", e.c_str());
  return kExitBadInput;
}

void progress_bar(int done, int total) {
  constexpr int kWidth = 40;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d", filled,
               "========================================", kWidth - filled, "", done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int finish(const io::SessionResult& r, const std::string& done_message) {
  if (!r.message.empty()) std::fprintf(stderr, "autotelic: %s\n", r.message.c_str());
  if (r.exit_code == 0 && r.message.empty()) std::fprintf(stderr, "autotelic: %s\n", done_message.c_str());
  return r.exit_code;
}

int default_jobs(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

io::SessionOptions session_options() {
  io::SessionOptions o;
  o.stop = &g_stop_signal;
  o.on_warning = [](const std::string& w) { std::fprintf(stderr, "autotelic: warning: %s\n", w.c_str()); };
  if (isatty(STDERR_FILENO)) {
    o.on_trial = progress_bar;
    o.on_seed = [](std::uint64_t, int done, int total) { progress_bar(done, total); };
  }
  return o;
}

// One run with --live: the live view draws on stderr while it goes, in place of the progress bar, and holds
// the run to `steps_per_s` (0: no pace).
io::SessionResult run_live(const std::string& out, const experiment::Config& config, double steps_per_s) {
  view::LiveView view(stderr, config, 15.0, steps_per_s);
  io::SessionOptions o = session_options();
  o.on_trial = nullptr;
  o.watch = &view;
  return io::run_new(out, config, o);
}

// Prints each run's MA5 figures as CSV (view::moving_average_csv); writes no file.
int ma5_command(const std::vector<std::string>& dirs, const std::string& out, const std::string& tables) {
  if (!out.empty() || !tables.empty())
    return report({"report: --ma5 prints CSV and writes no file: drop --out and --tables"});
  std::vector<io::RunFolder> runs;
  const view::ReportStatus status = view::read_runs(dirs, runs);
  if (!status.error.empty()) return report({status.error});
  std::fputs(view::moving_average_csv(runs).c_str(), stdout);
  return 0;
}

// Writes the HTML report of run folders; bad input exits 2 and leaves no file behind.
int report_command(const std::vector<std::string>& dirs, std::string out, const std::string& tables) {
  if (out.empty()) out = dirs.size() == 1 ? dirs.front() + "/report.html" : "report.html";
  const view::ReportStatus status = view::write_report(dirs, out, tables);
  if (!status.error.empty()) {
    std::fprintf(stderr, "autotelic: %s\n", status.error.c_str());
    return status.bad_input ? kExitBadInput : io::kExitIo;
  }
  std::fprintf(stderr, "autotelic: wrote %s\n", out.c_str());
  if (!tables.empty()) std::fprintf(stderr, "autotelic: wrote %s\n", tables.c_str());
  return 0;
}

// The kill/resume tests' fault point: with AUTOTELIC_TEST_KILL_IN_UPDATE=N the process kills itself
// (SIGKILL, as a crash or the scheduler would) in the middle of its N-th PPO update.
long long kill_in_update = 0;
void kill_in_the_update(long long update) {
  if (update == kill_in_update) std::raise(SIGKILL);
}
void install_test_fault(experiment::Config& c) {
  const char* n = std::getenv("AUTOTELIC_TEST_KILL_IN_UPDATE");
  if (n == nullptr || *n == '\0') return;
  kill_in_update = std::atoll(n);
  c.learning.fault_in_update = kill_in_the_update;
}

// The run with its page served (--serve): the session is run by `session`, its end said by `done`.
int run_served(const RunArgs& a, const view::ServedFolder& folder, double steps_per_s,
               const std::function<io::SessionResult(const io::SessionOptions&)>& session,
               const std::string& done) {
  io::SessionOptions o = session_options();
  return autotelic::cli::serve_run(a.serve, folder, steps_per_s, g_stop_signal, o, session,
                                   [&](const io::SessionResult& r) { return finish(r, done); });
}

int run_command(const RunArgs& a) {
  install_stop_handlers();
  const bool serve = a.serve.serve->count() > 0;
  if (!serve) {
    for (const CLI::Option* o : {a.serve.fps_opt, a.serve.wait_opt, a.serve.host_opt}) {
      if (o->count() > 0) return report({"run: " + o->get_name() + " goes with --serve"});
    }
  }
  double steps_per_s = 0.0;
  if (!a.live_rate.empty()) {
    if (!a.live && !serve)
      return report({"run: --live-rate " + a.live_rate + " paces the live view: it needs --live or --serve"});
    if (const std::string e = view::parse_live_rate(a.live_rate, steps_per_s); !e.empty()) return report({e});
  }
  if (!a.resume.empty()) {
    const int jobs = default_jobs(a.jobs);
    if (!serve) return finish(io::resume(a.resume, jobs, session_options()), "finished " + a.resume);
    view::ServedFolder folder;
    if (std::string e = view::open_served_folder(a.resume, folder); !e.empty()) return report({"run: " + e});
    return run_served(
        a, folder, steps_per_s, [&](const io::SessionOptions& o) { return io::resume(a.resume, jobs, o); },
        "finished " + a.resume);
  }
  if (a.config.empty() || a.out.empty())
    return report({"run: CONFIG and --out are required (or --resume DIR)"});
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("run.seed=" + std::to_string(a.seed));
  if (a.trials >= 0) sets.push_back("run.trials=" + std::to_string(a.trials));
  if (a.frames >= 0) sets.push_back("run.frames=" + std::to_string(a.frames));
  if (!a.init_network.empty()) sets.push_back("run.init_network=" + experiment::toml_string(a.init_network));
  experiment::ConfigResult loaded = experiment::load_config(a.config, sets);
  if (!loaded.ok()) return report(loaded.errors);
  install_test_fault(loaded.config);
  for (const std::string& w : loaded.warnings) std::fprintf(stderr, "autotelic: warning: %s\n", w.c_str());
  std::vector<std::uint64_t> seeds;
  if (!a.seeds.empty() && !io::parse_seed_range(a.seeds, seeds)) {
    return report({"--seeds " + a.seeds + ": expected A-B with A <= B (or one seed A)"});
  }
  if (const std::string e = io::check_out_dir(a.out, a.force); !e.empty()) return report({e});
  const std::string wrote_seeds = "wrote " + std::to_string(seeds.size()) + " seed folders in " + a.out;
  const std::string wrote_run =
      "wrote " + a.out + " (" + std::to_string(loaded.config.run.trials) + " trials)";
  if (serve) {
    const int jobs = default_jobs(a.jobs);
    return run_served(
        a, view::live_folder(a.out, seeds, loaded.config.run.trials), steps_per_s,
        [&](const io::SessionOptions& o) {
          return seeds.empty() ? io::run_new(a.out, loaded.config, o)
                               : io::run_seeds(a.out, loaded.config, seeds, jobs, o);
        },
        seeds.empty() ? wrote_run : wrote_seeds);
  }
  if (!seeds.empty()) {
    return finish(io::run_seeds(a.out, loaded.config, seeds, default_jobs(a.jobs), session_options()),
                  wrote_seeds);
  }
  return finish(a.live ? run_live(a.out, loaded.config, steps_per_s)
                       : io::run_new(a.out, loaded.config, session_options()),
                wrote_run);
}

// Runs a saved network with learning off and prints its figures; --out also keeps the run folder.
int eval_command(const EvalArgs& a) {
  install_stop_handlers();
  std::vector<std::string> sets = a.sets;
  sets.push_back("run.controller=learner");
  sets.push_back("learning.enabled=false");
  sets.push_back("run.checkpoint_every=0");
  sets.push_back("run.init_network=" + experiment::toml_string(a.network));
  if (a.seed >= 0) sets.push_back("run.seed=" + std::to_string(a.seed));
  if (a.trials >= 0) sets.push_back("run.trials=" + std::to_string(a.trials));
  experiment::ConfigResult loaded = experiment::load_config(a.config, sets);
  if (!loaded.ok()) return report(loaded.errors);
  autotelic::learn::Srn probe;
  if (const std::string e = io::load_network(a.network, probe); !e.empty()) return report({e});
  if (a.out.empty()) {
    experiment::RunState s = experiment::start_run(loaded.config);
    if (const std::string e = io::adopt_initial_network(a.network, *s.controller); !e.empty())
      return report({e});
    while (!experiment::run_finished(s)) experiment::run_trial(s);
    std::fputs(io::summary_json(loaded.config, s.trials).c_str(), stdout);
    return 0;
  }
  if (const std::string e = io::check_out_dir(a.out, a.force); !e.empty()) return report({e});
  const auto r = io::run_new(a.out, loaded.config, session_options());
  if (r.exit_code == 0) {
    // The figures of the run just made, as its folder keeps them.
    std::ifstream summary(a.out + "/summary.json");
    std::cout << summary.rdbuf();
  }
  return finish(r, "wrote " + a.out);
}

// The subcommand that was parsed deepest ("sweep plan" is plan, not sweep), and its path of names.
const CLI::App* parsed_leaf(const CLI::App& app, std::string& path) {
  const std::vector<CLI::App*> parsed = app.get_subcommands();  // at most one: each level requires one
  if (parsed.empty()) return &app;
  path += (path.empty() ? "" : " ") + parsed.front()->get_name();
  return parsed_leaf(*parsed.front(), path);
}

// What CLI11 left over in the parsed subcommand, said the way a user can fix it: each unknown flag with
// the nearest of that subcommand's flags, or else the first argument that has no place. "" when nothing was
// left over (CLI11's own message is then the one to print).
std::vector<std::string> leftover_messages(const CLI::App& app) {
  std::string path;
  const CLI::App* leaf = parsed_leaf(app, path);
  const std::vector<std::string> left = leaf->remaining();
  if (left.empty()) return {};
  // A word where a command is due ("autotelic runs", "autotelic sweep plann"): the nearest command.
  const std::vector<const CLI::App*> commands = leaf->get_subcommands([](const CLI::App*) { return true; });
  if (!commands.empty() && !left.front().empty() && left.front()[0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* c : commands) names.push_back(c->get_name());
    const std::string near = autotelic::core::nearest(left.front(), names);
    const std::string where = path.empty() ? "" : path + ": ";
    const std::string help = "autotelic " + (path.empty() ? "" : path + " ") + "--help";
    return {where + "unknown command '" + left.front() + "'" +
            (near.empty() ? " (" + help + " lists them)" : " (did you mean " + near + "?)")};
  }
  if (leaf == &app) return {};
  std::vector<std::string> flags;  // without their dashes
  for (const CLI::Option* o : leaf->get_options()) {
    for (const std::string& n : o->get_lnames()) flags.push_back(n);
  }
  std::vector<std::string> messages;
  for (const std::string& arg : left) {
    if (arg.size() < 2 || arg[0] != '-') continue;
    const std::string flag = arg.substr(0, arg.find('='));  // --flag=value
    const std::string near = autotelic::core::nearest(flag.substr(flag.find_first_not_of('-')), flags);
    messages.push_back(
        path + ": unknown flag " + flag +
        (near.empty() ? " (autotelic " + path + " --help lists them)" : " (did you mean --" + near + "?)"));
  }
  if (messages.empty()) {
    messages.push_back(path + ": unexpected argument '" + left.front() + "' (autotelic " + path +
                       " --help lists what it takes)");
  }
  return messages;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "autotelic: self-motivated, task-independent reinforcement learning for robots\n"
      "(Meeden, Marshall & Blank 2004)"};
  app.set_version_flag("--version", std::string(autotelic::kVersion));
  app.require_subcommand(1);

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run an experiment and write its run folder");
  run_cmd->add_option("config", run.config, "TOML config file (see configs/)");
  run_cmd
      ->add_option("--set", run.sets,
                   "Override a config key, e.g. --set world.wall_radius_m=2.5 (repeatable)")
      ->take_all();
  CLI::Option* seed_opt = run_cmd->add_option("--seed", run.seed, "Run seed (same as --set run.seed=N)")
                              ->check(whole_number(0, kSeedMax, "; for several seeds, --seeds VALUE"));
  CLI::Option* seeds_opt =
      run_cmd->add_option("--seeds", run.seeds,
                          "Run seeds A..B (\"A-B\"), each into OUT/seed-K; bytes per seed as with --seed K");
  run_cmd
      ->add_option("--jobs", run.jobs,
                   "With --seeds or --resume: run this many seeds at once (default: the number of cores)")
      ->check(whole_number(1, kIntMax));
  run_cmd->add_option("--trials", run.trials, "Number of trials (same as --set run.trials=N)")
      ->check(whole_number(1, kIntMax));
  run_cmd->add_option("--out", run.out,
                      "Run folder to write: config.toml, trials.csv, summary.json, network.bin, frames/");
  run_cmd
      ->add_option(
          "--frames", run.frames,
          "Also write the camera images of the first N steps to OUT/frames/ (same as --set run.frames=N)")
      ->check(whole_number(0, kIntMax));
  run_cmd->add_flag("--force", run.force, "Replace OUT if it exists and is not empty");
  CLI::Option* resume_opt = run_cmd->add_option("--resume", run.resume,
                                                "Continue the run (or every unfinished seed) in DIR from its "
                                                "last checkpoint; a finished run is left alone");
  run_cmd->add_option("--init-network", run.init_network,
                      "Start the learner from a saved network.bin (same as --set run.init_network=FILE)");
  seeds_opt->excludes(seed_opt);
  resume_opt->excludes(seed_opt)->excludes(seeds_opt);
  autotelic::cli::add_serve_flags(*run_cmd, run.serve);
  run_cmd
      ->add_flag("--live", run.live,
                 "Show the camera image, the error map, the trial, the score, r and tau in the "
                 "terminal while the run goes (one run, not with --seeds or --resume)")
      ->excludes(seeds_opt)
      ->excludes(resume_opt)
      ->excludes(run.serve.serve);
  run_cmd->add_option(
      "--live-rate", run.live_rate,
      "With --live or --serve: hold the run to R steps per second, or \"real\" for 10 (the paper's "
      "robot's rate); default: as fast as it goes");

  EvalArgs eval;
  CLI::App* eval_cmd =
      app.add_subcommand("eval", "Run a saved network with learning off and print its figures");
  eval_cmd->add_option("network", eval.network, "A network.bin from a run folder")->required();
  eval_cmd->add_option("config", eval.config, "TOML config file of the world to evaluate in")->required();
  eval_cmd->add_option("--set", eval.sets, "Override a config key (repeatable)")->take_all();
  eval_cmd->add_option("--seed", eval.seed, "Run seed")->check(whole_number(0, kSeedMax));
  eval_cmd->add_option("--trials", eval.trials, "Number of trials")->check(whole_number(1, kIntMax));
  eval_cmd->add_option("--out", eval.out, "Also write a run folder");
  eval_cmd->add_flag("--force", eval.force, "Replace OUT if it exists and is not empty");

  CLI::App* keys_cmd = app.add_subcommand("keys", "List every config key with its type, default and meaning");
  bool keys_markdown = false;
  keys_cmd->add_flag(
      "--markdown", keys_markdown,
      "Print the keys as Markdown: a table per group (run, world, body.NAME, ...) of key, type, "
      "default, range and meaning");

  std::vector<std::string> report_dirs;
  std::string report_out;
  CLI::App* report_cmd = app.add_subcommand(
      "report", "Write one self-contained HTML report of run folders, with the paper's figures");
  report_cmd->add_option("run_dirs", report_dirs, "Run folders, or folders of seed-K/ run folders")
      ->required();
  report_cmd->add_option(
      "--out", report_out,
      "HTML file to write (default: RUN_DIR/report.html for one folder, else ./report.html)");
  std::string report_tables;
  report_cmd->add_option("--tables", report_tables,
                         "Also write the tables comparing experiments that share a world, as Markdown, here");
  bool report_ma5 = false;
  report_cmd->add_flag(
      "--ma5", report_ma5,
      "Print, in place of the report, a CSV line per run: its trials, peak MA5 (the mean score "
      "of 5 trials, from trial 5 on), the peak's trial and the first trial whose MA5 reaches "
      "0.80 (0: never)");

  autotelic::cli::SweepArgs sweep;
  CLI::App* sweep_cmd = autotelic::cli::add_sweep_command(app, sweep);

  autotelic::cli::ServeArgs serve;
  CLI::App* serve_cmd = autotelic::cli::add_serve_command(app, serve);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {
      if (const auto m = leftover_messages(app); !m.empty()) return report(m);
      // A flag's value its check refused (whole_number): said with the command's path, as above.
      if (dynamic_cast<const CLI::ValidationError*>(&e) != nullptr) {
        std::string path;
        parsed_leaf(app, path);
        return report({(path.empty() ? "" : path + ": ") + e.what()});
      }
    }
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  if (*run_cmd) return run_command(run);
  if (*eval_cmd) return eval_command(eval);
  if (*report_cmd && report_ma5) return ma5_command(report_dirs, report_out, report_tables);
  if (*report_cmd) return report_command(report_dirs, report_out, report_tables);
  if (*sweep_cmd) return autotelic::cli::sweep_command(sweep);
  if (*serve_cmd) {
    install_stop_handlers();
    return autotelic::cli::serve_command(serve, g_stop_signal);
  }
  if (*keys_cmd) {
    std::fputs((keys_markdown ? experiment::describe_keys_markdown() : experiment::describe_keys()).c_str(),
               stdout);
    return 0;
  }
  return 0;
}
