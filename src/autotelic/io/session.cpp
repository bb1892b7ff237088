#include "autotelic/io/session.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "autotelic/core/version.hpp"
#include "autotelic/experiment/run.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/io/checkpoint.hpp"
#include "autotelic/io/frames.hpp"
#include "autotelic/io/network_file.hpp"
#include "autotelic/io/recording_file.hpp"
#include "autotelic/io/run_folder.hpp"

namespace autotelic::io {
namespace fs = std::filesystem;
using experiment::Config;
using experiment::ConfigResult;
using experiment::RunState;
namespace {

std::string path_in(const fs::path& dir, const char* file) { return (dir / file).string(); }

using experiment::Run;

// The folder of one run and how far its files are written.
struct Folder {
  fs::path dir;
  long long frames_written = 0;
  int recorded_written = -1;  ///< recorded trials finished when recording.bin was last written (-1: not yet)
  std::string csv;            ///< trials.csv so far: each checkpoint formats only its new rows
  std::size_t csv_rows = 0;
};

const std::string& trials_csv_so_far(Folder& f, const RunState& s) {
  // No config has drives or a mixed signal yet: their columns wait for robot.mobile and [signal.mix].
  const experiment::TrialColumnSet columns = trial_column_set(s.config);
  if (f.csv.empty()) f.csv = trials_csv_header(columns) + "\n";
  append_trials_csv_rows(s.trials, f.csv_rows, f.csv, columns);
  f.csv_rows = s.trials.size();
  return f.csv;
}

std::string write_new_frames(Folder& f, const Run& run) {
  const auto& frames = run.frames.frames();
  const long long upto = std::min<long long>(run.state.steps_done, static_cast<long long>(frames.size()));
  if (std::string e = write_frames(f.dir.string(), frames, f.frames_written, upto); !e.empty()) return e;
  f.frames_written = std::max(f.frames_written, upto);
  return "";
}

// recording.bin: the recorded trials done so far, so that a resume keeps them. It changes only when a
// recorded trial finishes, so most checkpoints skip it (a few MB).
std::string write_recording(Folder& f, const Run& run) {
  if (run.recording.trials.empty()) return "";
  const int done = experiment::recorded_done(run.recording, static_cast<int>(run.state.trials.size()));
  if (done == f.recorded_written) return "";
  if (std::string e = write_recording_file(path_in(f.dir, kRecordingFile), run.recording); !e.empty())
    return e;
  f.recorded_written = done;
  return "";
}

// The first tensor of the controller holding a non-finite value, or "".
std::string non_finite_tensor(const RunState& s) { return s.controller->first_non_finite(); }

// A run at its start, with its initial network when the config names one.
std::string fresh_run(const Config& config, std::unique_ptr<Run>& run) {
  run = std::make_unique<Run>(config);
  if (config.run.init_network.empty()) return "";
  return adopt_initial_network(config.run.init_network, *run->state.controller);
}

// Replays from the last good checkpoint (or the start) to find the step where a tensor first went non-finite.
std::string locate_non_finite(const Config& config, const std::string& last_good, int bad_trial) {
  std::unique_ptr<Run> run;
  if (!fresh_run(config, run).empty()) return "";
  RunState& s = run->state;
  if (!last_good.empty() && !decode_checkpoint(last_good, s).empty()) return "";
  while (static_cast<int>(s.trials.size()) + 1 < bad_trial) experiment::run_trial(s);
  do {
    experiment::step(s);
    if (!non_finite_tensor(s).empty()) return ", step " + std::to_string(s.step_in_trial);
  } while (s.in_trial);
  return "";
}

// The session's watch over a run at each trial boundary: progress, the numeric guard, checkpoints every
// run.checkpoint_every trials and on a stop signal. It ends the run early by setting `result`.
class Checkpointer final : public experiment::Observer {
 public:
  Checkpointer(Folder& f, Run& run, std::string last_good, const SessionOptions& options)
      : f_(f),
        run_(run),
        last_good_(std::move(last_good)),
        options_(options),
        good_(static_cast<int>(run.state.trials.size())) {}

  void on_trial_done(const RunState& s) override {
    const int done = static_cast<int>(s.trials.size());
    if (options_.on_trial) options_.on_trial(done, s.config.run.trials);
    if (const std::string bad = non_finite_tensor(s); !bad.empty()) {
      if (std::string e = wait(); !e.empty()) return end(kExitIo, e);
      return end(kExitNumeric,
                 f_.dir.string() + ": non-finite value in " + bad + " at trial " + std::to_string(done) +
                     locate_non_finite(s.config, last_good_, done) + "; the last good checkpoint (" +
                     (last_good_.empty() ? std::string("none") : "trial " + std::to_string(good_)) +
                     ") is kept");
    }
    const int signal = options_.stop ? options_.stop->load() : 0;
    const int every = s.config.run.checkpoint_every;
    const bool due = (every > 0 && done % every == 0) || signal != 0;
    if (due && !experiment::run_finished(s)) {
      if (std::string e = write_checkpoint(s); !e.empty()) return end(kExitIo, e);
      good_ = done;
    }
    if (signal != 0 && !experiment::run_finished(s)) {
      if (std::string e = wait(); !e.empty()) return end(kExitIo, e);
      end(128 + signal, f_.dir.string() + ": stopped after trial " + std::to_string(done) +
                            "; continue with `autotelic run --resume " + f_.dir.string() + "`");
    }
  }

  /// Waits for the checkpoint being written; "" or its error.
  std::string wait() { return pending_.valid() ? pending_.get() : ""; }

  std::optional<SessionResult> result;

 private:
  void end(int code, std::string message) { result = SessionResult{code, std::move(message)}; }

  // Frames and recording.bin now (rare), then trials.csv and checkpoint.bin on a writer thread, so that the
  // run goes on while the disk syncs. The write must be waited for before the next one, a stop or the end.
  std::string write_checkpoint(const RunState& s) {
    if (std::string e = wait(); !e.empty()) return e;
    if (std::string e = write_new_frames(f_, run_); !e.empty()) return e;
    std::string recording;
    const int done = experiment::recorded_done(run_.recording, static_cast<int>(s.trials.size()));
    if (!run_.recording.trials.empty() && done != f_.recorded_written) {
      recording = encode_recording(run_.recording);
      f_.recorded_written = done;
    }
    encode_checkpoint(s, last_good_);  // into the same buffer each time: no fresh pages
    // trials.csv here is for people watching a run; the checkpoint holds the same rows for a resume. The
    // writer reads f.csv and the checkpoint in place: neither changes before the write is waited for.
    const std::string* csv = &trials_csv_so_far(f_, s);
    const std::string* ckpt = &last_good_;
    pending_ = std::async(std::launch::async, [dir = f_.dir, csv, ckpt, rec = std::move(recording)]() {
      if (std::string e = write_atomic(path_in(dir, kTrialsFile), *csv, false); !e.empty()) return e;
      if (!rec.empty()) {
        if (std::string e = write_atomic(path_in(dir, kRecordingFile), rec); !e.empty()) return e;
      }
      return write_atomic(path_in(dir, kCheckpointFile), *ckpt);
    });
    return "";
  }

  Folder& f_;
  Run& run_;
  std::string last_good_;  ///< the bytes of the last checkpoint written ("" for none)
  const SessionOptions& options_;
  int good_;  ///< the trial the last good checkpoint holds
  std::future<std::string> pending_;
};

// The finished folder. The checkpoint goes before summary.json: a kill in between restarts the run from its
// start, which ends in the same bytes.
std::string write_final(Folder& f, const Run& run) {
  const RunState& s = run.state;
  if (std::string e = write_new_frames(f, run); !e.empty()) return e;
  if (std::string e = write_atomic(path_in(f.dir, kTrialsFile), trials_csv_so_far(f, s)); !e.empty())
    return e;
  if (const learn::Srn* net = s.controller->network()) {
    if (std::string e = save_network(path_in(f.dir, kNetworkFile), *net, s.controller->own_tensors());
        !e.empty())
      return e;
  }
  if (std::string e = write_recording(f, run); !e.empty()) return e;
  std::error_code ec;
  fs::remove(f.dir / kCheckpointFile, ec);
  if (std::string e = sync_folder(f.dir.string()); !e.empty()) return e;
  return write_atomic(path_in(f.dir, kSummaryFile), summary_json(s.config, s.trials));
}

// Runs the remaining trials of `run` in folder `f`, checkpointing as the config says.
SessionResult drive(Folder& f, Run& run, std::string last_good, const SessionOptions& options) {
  RunState& s = run.state;
  Checkpointer checkpointer(f, run, std::move(last_good), options);
  s.observers.push_back(&checkpointer);
  experiment::Observer* watch = options.watch;
  if (watch == nullptr && options.watch_run) watch = options.watch_run(f.dir.string(), s.config);
  if (watch != nullptr) s.observers.push_back(watch);
  while (!experiment::run_finished(s) && !checkpointer.result) experiment::run_trial(s);
  if (std::string e = checkpointer.wait(); !e.empty()) return {kExitIo, e};
  if (checkpointer.result) return *checkpointer.result;
  if (std::string e = write_final(f, run); !e.empty()) return {kExitIo, e};
  return {0, ""};
}

void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const fs::path& d : {dir, dir / "frames"}) {
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().extension() == ".tmp") fs::remove(e.path(), ec);
    }
  }
}

// The recorded trials a checkpoint's recording.bin kept, back into `run` (none when there is no file).
std::string read_recording(const fs::path& path, Run& run) {
  std::error_code ec;
  if (run.recording.trials.empty() || !fs::exists(path, ec)) return "";
  experiment::Recording saved;
  if (std::string e = read_recording_file(path.string(), saved); !e.empty()) return e;
  if (std::string e = experiment::restore_recording(run.recording, saved); !e.empty())
    return path.string() + ": " + e;
  return "";
}

// The keys `dir`'s config.toml names: a checkpoint of a build that knew fewer keys resumes with the others at
// their defaults.
std::string written_keys(const fs::path& dir, std::vector<std::string>& keys) {
  std::string text;
  if (std::string e = read_file(path_in(dir, kConfigFile), text); !e.empty()) return e;
  return config_toml_keys(text, path_in(dir, kConfigFile), keys);
}

// A folder that another version started goes on (a sweep resumed after an upgrade must not fail), but its
// files may then differ from an unbroken run's: the user is warned and resumed.log keeps a line of it.
std::string note_other_version(const fs::path& dir, int trials_done, const SessionOptions& options) {
  std::string started_by;
  if (!read_file(path_in(dir, kVersionFile), started_by).empty()) started_by = "(unknown: no VERSION file)";
  while (!started_by.empty() && (started_by.back() == '\n' || started_by.back() == '\r'))
    started_by.pop_back();
  if (started_by == kVersion) return "";
  std::string log;
  std::error_code ec;
  if (fs::exists(dir / kResumedLogFile, ec)) {
    if (std::string e = read_file(path_in(dir, kResumedLogFile), log); !e.empty()) return e;
  }
  log += resumed_log_line(trials_done, kVersion, started_by) + "\n";
  if (std::string e = write_atomic(path_in(dir, kResumedLogFile), log); !e.empty()) return e;
  if (options.on_warning) {
    options.on_warning(dir.string() + ": started by autotelic " + started_by + ", resumed by autotelic " +
                       kVersion + " after trial " + std::to_string(trials_done) +
                       "; its files may differ from an unbroken run's (noted in " +
                       path_in(dir, kResumedLogFile) + ")");
  }
  return "";
}

SessionResult resume_one(const fs::path& dir, const SessionOptions& options) {
  ConfigResult loaded = experiment::load_config(path_in(dir, kConfigFile), {});
  if (!loaded.ok()) return {kExitBadInput, loaded.errors.front()};
  std::error_code ec;
  const bool has_checkpoint = fs::exists(dir / kCheckpointFile, ec);
  if (!has_checkpoint && fs::exists(dir / kSummaryFile, ec)) return {0, dir.string() + ": already finished"};
  remove_stale_temporaries(dir);
  std::unique_ptr<Run> run;
  if (std::string e = fresh_run(loaded.config, run); !e.empty()) return {kExitBadInput, e};
  std::string bytes;
  Folder f{dir, 0, -1, {}, 0};
  if (has_checkpoint) {
    if (std::string e = read_file(path_in(dir, kCheckpointFile), bytes); !e.empty())
      return {kExitBadInput, e};
    std::vector<std::string> keys;
    if (std::string e = written_keys(dir, keys); !e.empty()) return {kExitBadInput, e};
    if (std::string e = decode_checkpoint(bytes, run->state, &keys); !e.empty()) {
      return {kExitBadInput, path_in(dir, kCheckpointFile) + ": " + e};
    }
    f.frames_written =
        std::min<long long>(run->state.steps_done, static_cast<long long>(loaded.config.run.frames));
    if (std::string e = read_recording(dir / kRecordingFile, *run); !e.empty()) return {kExitBadInput, e};
  }
  const int done = static_cast<int>(run->state.trials.size());
  if (std::string e = note_other_version(dir, done, options); !e.empty()) return {kExitIo, e};
  return drive(f, *run, has_checkpoint ? bytes : std::string(), options);
}

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

// The start of `dir` by another process of this host that died between its two steps (a kill) left its
// temporary folder; it is removed, so that a started folder's parent holds nothing else (a sweep's points
// compare byte for byte with an unbroken sweep's).
void remove_dead_starts(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() ||
        !std::all_of(pid_text.begin(), pid_text.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const long long pid = std::atoll(pid_text.c_str());
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      fs::remove_all(e.path(), ec);
  }
}

// A new run folder appears whole: VERSION and config.toml are written into a sibling temporary folder
// (.starting-NAME-HOST-PID) that is then renamed into place, so that a folder without its config.toml (which
// could not be resumed) never exists, whenever a kill comes.
std::string start_folder(const fs::path& dir, const Config& config) {
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string prefix = ".starting-" + dir.filename().string() + "-" + this_host() + "-";
  remove_dead_starts(parent, prefix);
  const fs::path tmp = parent / (prefix + std::to_string(::getpid()));
  // The caller allowed replacing `dir` (empty, or --force).
  return write_folder(
      dir.string(), tmp.string(),
      {{kVersionFile, std::string(kVersion) + "\n"}, {kConfigFile, experiment::to_toml(config)}}, true);
}
// Runs `work(seed, folder)` for every seed, `jobs` at a time; the first failure's result wins.
SessionResult for_each_seed(const fs::path& dir, const std::vector<std::uint64_t>& seeds, int jobs,
                            const SessionOptions& options,
                            const std::function<SessionResult(std::uint64_t, const fs::path&)>& work) {
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  SessionResult worst;
  int done = 0;
  auto worker = [&]() {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      if (options.stop && options.stop->load() != 0) {
        std::lock_guard lock(mu);
        if (worst.exit_code == 0) worst = {128 + options.stop->load(), ""};
        continue;
      }
      const SessionResult r = work(seeds[i], dir / ("seed-" + std::to_string(seeds[i])));
      std::lock_guard lock(mu);
      ++done;
      if (r.exit_code != 0 && (worst.exit_code == 0 || worst.exit_code >= 128)) worst = r;
      if (options.on_seed) options.on_seed(seeds[i], done, static_cast<int>(seeds.size()));
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(seeds.size())));
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (worst.exit_code >= 128 && worst.message.empty()) {
    worst.message = dir.string() + ": stopped; continue with `autotelic run --resume " + dir.string() + "`";
  }
  return worst;
}

}  // namespace

bool parse_seed_range(const std::string& text, std::vector<std::uint64_t>& seeds) {
  if (text.empty() || text.find_first_not_of("0123456789-") != std::string::npos) return false;
  const auto dash = text.find('-');
  const std::string lo_text = text.substr(0, dash);
  const std::string hi_text = dash == std::string::npos ? lo_text : text.substr(dash + 1);
  if (lo_text.empty() || hi_text.empty() || hi_text.find('-') != std::string::npos) return false;
  if (lo_text.size() > 19 || hi_text.size() > 19) return false;
  const std::uint64_t lo = std::stoull(lo_text), hi = std::stoull(hi_text);
  constexpr std::uint64_t kMaxSeeds = 100000;
  if (hi < lo || hi - lo >= kMaxSeeds) return false;
  for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
  return true;
}

SessionResult run_new(const std::string& dir_text, const Config& config, const SessionOptions& options) {
  const fs::path dir(dir_text);
  std::unique_ptr<Run> run;
  // Bad input (an unreadable initial network) is found before the folder is touched.
  if (std::string e = fresh_run(config, run); !e.empty()) return {kExitBadInput, e};
  if (std::string e = start_folder(dir, config); !e.empty()) return {kExitIo, e};
  Folder f{dir, 0, -1, {}, 0};
  return drive(f, *run, "", options);
}

SessionResult run_seeds(const std::string& dir_text, const Config& base,
                        const std::vector<std::uint64_t>& seeds, int jobs, const SessionOptions& options) {
  const fs::path dir(dir_text);
  if (!base.run.init_network.empty()) {
    learn::Srn probe;
    if (std::string e = load_network(base.run.init_network, probe); !e.empty()) {
      return {kExitBadInput, "run.init_network: " + e};
    }
  }
  if (std::string e = start_folder(dir, base); !e.empty()) return {kExitIo, e};
  const std::string range = std::to_string(seeds.front()) + "-" + std::to_string(seeds.back());
  if (std::string e = write_atomic(path_in(dir, kSeedsFile), range + "\n"); !e.empty()) return {kExitIo, e};
  SessionOptions per_seed = options;
  per_seed.on_trial = nullptr;
  per_seed.watch = nullptr;  // one live view cannot show several seeds at once
  return for_each_seed(dir, seeds, jobs, options, [&](std::uint64_t seed, const fs::path& d) {
    Config c = base;
    c.run.seed = seed;
    return run_new(d.string(), c, per_seed);
  });
}

SessionResult resume(const std::string& dir_text, int jobs, const SessionOptions& options) {
  const fs::path dir(dir_text);
  std::error_code ec;
  if (!fs::exists(dir / kSeedsFile, ec)) {
    if (!fs::exists(dir / "config.toml", ec)) {
      return {kExitBadInput, dir.string() + ": not a run folder (no config.toml)"};
    }
    return resume_one(dir, options);
  }
  std::string range;
  std::vector<std::uint64_t> seeds;
  if (std::string e = read_file(path_in(dir, kSeedsFile), range); !e.empty()) return {kExitBadInput, e};
  range.erase(std::remove(range.begin(), range.end(), '\n'), range.end());
  if (!parse_seed_range(range, seeds))
    return {kExitBadInput, (dir / kSeedsFile).string() + ": malformed seed range"};
  ConfigResult base = experiment::load_config(path_in(dir, kConfigFile), {});
  if (!base.ok()) return {kExitBadInput, base.errors.front()};
  SessionOptions per_seed = options;
  per_seed.on_trial = nullptr;
  per_seed.watch = nullptr;  // one live view cannot show several seeds at once
  return for_each_seed(dir, seeds, jobs, options, [&](std::uint64_t seed, const fs::path& d) {
    std::error_code e;
    if (fs::exists(d / "config.toml", e)) return resume_one(d, per_seed);
    Config c = base.config;
    c.run.seed = seed;
    return run_new(d.string(), c, per_seed);
  });
}

}  // namespace autotelic::io
