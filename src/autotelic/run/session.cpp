#include "autotelic/run/session.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include "autotelic/run/checkpoint.hpp"
#include "autotelic/run/experiment.hpp"
#include "autotelic/run/network_file.hpp"
#include "autotelic/run/output.hpp"
#include "autotelic/run/recording.hpp"
#include "autotelic/run/version.hpp"

namespace autotelic::run {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCheckpointFile = "checkpoint.bin";
constexpr const char* kSummaryFile = "summary.json";
constexpr const char* kRecordingFile = "recording.bin";
constexpr const char* kSeedsFile = "seeds.txt";

std::string sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return "cannot open folder " + dir.string();
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok ? "" : "cannot sync folder " + dir.string();
}

// Temporary file, write, fsync, rename over `path`, fsync of the folder: a kill (or a power cut) leaves old
// or new, whole. `durable` false skips the two fsyncs: a killed process still leaves old or new whole (the
// rename is atomic and the page cache outlives the process), only a power cut may not; for files that the
// next checkpoint or the end writes again anyway.
std::string write_atomic(const fs::path& path, std::string_view bytes, bool durable = true) {
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot write " + tmp.string();
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      return "cannot write " + tmp.string() + " (disk full?)";
    }
    done += static_cast<std::size_t>(n);
  }
  if ((durable && ::fsync(fd) != 0) || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return "cannot write " + tmp.string() + " (disk full?)";
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return "cannot rename " + tmp.string();
  return durable ? sync_folder(path.parent_path()) : "";
}

bool read_file(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

// The folder of one run and how far its frames are written.
struct Folder {
  fs::path dir;
  long long frames_written = 0;
  int recorded_written = -1;  ///< recorded trials finished when recording.bin was last written (-1: not yet)
  std::string csv;            ///< trials.csv so far: each checkpoint formats only its new rows
  std::size_t csv_rows = 0;
};

const std::string& trials_csv_so_far(Folder& f, const RunState& s) {
  if (f.csv.empty()) f.csv = std::string(kTrialsCsvHeader) + "\n";
  append_trials_csv_rows(s.trials, f.csv_rows, f.csv);
  f.csv_rows = s.trials.size();
  return f.csv;
}

// How many of the recorded trials are finished.
int recorded_done(const RunState& s) {
  int n = 0;
  for (const TrialRecording& t : s.recording.trials) n += t.trial <= static_cast<int>(s.trials.size());
  return n;
}

std::string write_frames(Folder& f, const RunState& s) {
  const long long upto = std::min<long long>(s.steps_done, static_cast<long long>(s.frames.size()));
  if (upto <= f.frames_written) return "";
  std::error_code ec;
  fs::create_directories(f.dir / "frames", ec);
  constexpr int kFrameScale = 8;  // 40 x 10 becomes 320 x 80: a person can see it
  for (long long i = f.frames_written; i < upto; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "step-%06lld.png", i + 1);
    const fs::path path = f.dir / "frames" / name;
    const fs::path tmp = path.string() + ".tmp";
    if (std::string e = write_png(tmp.string(), s.frames[i], kFrameScale); !e.empty()) return e;
    fs::rename(tmp, path, ec);
    if (ec) return "cannot rename " + tmp.string();
  }
  f.frames_written = upto;
  return sync_folder(f.dir / "frames");
}

// recording.bin: the recorded trials done so far (run/recording.hpp), so that a resume keeps them.
// It changes only when a recorded trial finishes, so most checkpoints skip it (a few MB).
std::string write_recording(Folder& f, const RunState& s) {
  if (s.recording.trials.empty()) return "";
  const int done = recorded_done(s);
  if (done == f.recorded_written) return "";
  if (std::string e = write_recording_file((f.dir / kRecordingFile).string(), s.recording); !e.empty())
    return e;
  f.recorded_written = done;
  return "";
}

// A checkpoint: frames and recording.bin now (rare), then trials.csv and checkpoint.bin on a writer thread,
// so that the run goes on while the disk syncs. `pending` is that write; it must be waited for before the
// next checkpoint, a stop or the end.
std::string write_checkpoint(Folder& f, const RunState& s, std::string& bytes,
                             std::future<std::string>& pending) {
  if (pending.valid()) {
    if (std::string e = pending.get(); !e.empty()) return e;
  }
  if (std::string e = write_frames(f, s); !e.empty()) return e;
  // recording.bin changes only when a recorded trial has finished; its bytes are taken now.
  std::string recording;
  if (!s.recording.trials.empty() && recorded_done(s) != f.recorded_written) {
    recording = encode_recording(s.recording);
    f.recorded_written = recorded_done(s);
  }
  encode_checkpoint(s, bytes);  // into the same buffer each time: no fresh pages
  // trials.csv here is for people watching a run; the checkpoint holds the same rows for a resume. The
  // writer reads f.csv and `bytes` in place: neither changes before `pending` is waited for.
  const std::string* csv = &trials_csv_so_far(f, s);
  const std::string* ckpt = &bytes;
  pending = std::async(std::launch::async, [dir = f.dir, csv, ckpt, rec = std::move(recording)]() {
    if (std::string e = write_atomic(dir / "trials.csv", *csv, false); !e.empty()) return e;
    if (!rec.empty()) {
      if (std::string e = write_atomic(dir / kRecordingFile, rec); !e.empty()) return e;
    }
    return write_atomic(dir / kCheckpointFile, *ckpt);
  });
  return "";
}

std::string wait_for(std::future<std::string>& pending) { return pending.valid() ? pending.get() : ""; }

// The finished folder. The checkpoint goes before summary.json: a kill in between restarts the run from its
// start, which ends in the same bytes.
std::string write_final(Folder& f, const RunState& s) {
  if (std::string e = write_frames(f, s); !e.empty()) return e;
  if (std::string e = write_atomic(f.dir / "trials.csv", trials_csv_so_far(f, s)); !e.empty()) return e;
  if (const learn::Srn* net = s.controller->network()) {
    if (std::string e = write_atomic(f.dir / "network.bin", encode_network(*net)); !e.empty()) return e;
  }
  if (std::string e = write_recording(f, s); !e.empty()) return e;
  std::error_code ec;
  fs::remove(f.dir / kCheckpointFile, ec);
  if (std::string e = sync_folder(f.dir); !e.empty()) return e;
  return write_atomic(f.dir / kSummaryFile, summary_json(s.config, s.trials));
}

// The first tensor of the controller's network holding a non-finite value, or "".
std::string non_finite_tensor(const RunState& s) {
  const learn::Srn* net = s.controller->network();
  return net == nullptr ? "" : first_non_finite_tensor(*net);
}

// A state at the start of the run, with its initial network when the config names one.
std::string fresh_state(const Config& config, const RunOptions& ro, RunState& s) {
  s = start_run(config, ro);
  if (config.run.init_network.empty()) return "";
  learn::Srn loaded;
  if (std::string e = load_network(config.run.init_network, loaded); !e.empty())
    return "run.init_network: " + e;
  if (std::string e = s.controller->adopt_network(loaded); !e.empty()) {
    return "run.init_network: " + config.run.init_network + ": " + e;
  }
  return "";
}

// Replays from the last good checkpoint (or the start) to find the step where `tensor` first went non-finite.
std::string locate_non_finite(const Config& config, const std::string& last_good, int bad_trial) {
  RunOptions ro;
  ro.frames = 0;
  RunState s;
  if (!fresh_state(config, ro, s).empty()) return "";
  if (!last_good.empty() && !decode_checkpoint(last_good, s).empty()) return "";
  while (static_cast<int>(s.trials.size()) + 1 < bad_trial) run_trial(s, ro);
  int bad_step = 0;
  ro.after_step = [&](const RunState& st, int step) {
    if (non_finite_tensor(st).empty()) return false;
    bad_step = step;
    return true;
  };
  run_trial(s, ro);
  return bad_step > 0 ? ", step " + std::to_string(bad_step) : "";
}

// Runs the remaining trials of `s` in folder `f`, checkpointing as the config says.
SessionResult drive(Folder& f, RunState& s, std::string last_good, const SessionOptions& options) {
  const RunOptions ro{static_cast<int>(s.frames.size()), options.on_trial, {}, options.on_step};
  const int every = s.config.run.checkpoint_every;
  int good = static_cast<int>(s.trials.size());  // the trial the last good checkpoint holds
  std::future<std::string> pending;
  while (!run_finished(s)) {
    run_trial(s, ro);
    const int done = static_cast<int>(s.trials.size());
    if (const std::string bad = non_finite_tensor(s); !bad.empty()) {
      if (std::string e = wait_for(pending); !e.empty()) return {kExitIo, e};
      return {kExitNumeric,
              f.dir.string() + ": non-finite value in " + bad + " at trial " + std::to_string(done) +
                  locate_non_finite(s.config, last_good, done) + "; the last good checkpoint (" +
                  (last_good.empty() ? std::string("none") : "trial " + std::to_string(good)) + ") is kept"};
    }
    const int signal = options.stop ? options.stop->load() : 0;
    const bool due = (every > 0 && done % every == 0) || signal != 0;
    if (due && !run_finished(s)) {
      if (std::string e = write_checkpoint(f, s, last_good, pending); !e.empty()) return {kExitIo, e};
      good = done;
    }
    if (signal != 0 && !run_finished(s)) {
      if (std::string e = wait_for(pending); !e.empty()) return {kExitIo, e};
      return {128 + signal, f.dir.string() + ": stopped after trial " + std::to_string(done) +
                                "; continue with `autotelic run --resume " + f.dir.string() + "`"};
    }
  }
  if (std::string e = wait_for(pending); !e.empty()) return {kExitIo, e};
  if (std::string e = write_final(f, s); !e.empty()) return {kExitIo, e};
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

// The recorded trials a checkpoint's recording.bin kept, back into `s` (none when there is no file).
std::string read_recording(const fs::path& path, RunState& s) {
  std::error_code ec;
  if (s.recording.trials.empty() || !fs::exists(path, ec)) return "";
  std::string bytes, error;
  Recording saved;
  if (!read_file(path, bytes)) return path.string() + ": cannot read";
  if (!decode_recording(bytes, saved, error)) return path.string() + ": " + error;
  if (std::string e = restore_recording(s.recording, saved); !e.empty()) return path.string() + ": " + e;
  return "";
}

SessionResult resume_one(const fs::path& dir, const SessionOptions& options) {
  ConfigResult loaded = load_config((dir / "config.toml").string(), {});
  if (!loaded.ok()) return {kExitBadInput, loaded.errors.front()};
  std::error_code ec;
  const bool has_checkpoint = fs::exists(dir / kCheckpointFile, ec);
  if (!has_checkpoint && fs::exists(dir / kSummaryFile, ec)) return {0, dir.string() + ": already finished"};
  remove_stale_temporaries(dir);
  RunState s;
  const RunOptions ro{loaded.config.run.frames, {}, {}};
  if (std::string e = fresh_state(loaded.config, ro, s); !e.empty()) return {kExitBadInput, e};
  std::string bytes;
  Folder f{dir, 0, -1, {}, 0};
  if (has_checkpoint) {
    if (!read_file(dir / kCheckpointFile, bytes))
      return {kExitBadInput, (dir / kCheckpointFile).string() + ": cannot read"};
    if (std::string e = decode_checkpoint(bytes, s); !e.empty()) {
      return {kExitBadInput, (dir / kCheckpointFile).string() + ": " + e};
    }
    f.frames_written = std::min<long long>(s.steps_done, static_cast<long long>(s.frames.size()));
    if (std::string e = read_recording(dir / kRecordingFile, s); !e.empty()) return {kExitBadInput, e};
  }
  return drive(f, s, has_checkpoint ? bytes : std::string(), options);
}

std::string start_folder(const fs::path& dir, const Config& config) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  if (std::string e = write_atomic(dir / "VERSION", std::string(kVersion) + "\n"); !e.empty()) return e;
  return write_atomic(dir / "config.toml", to_toml(config));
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
  RunState s;
  const RunOptions ro{config.run.frames, {}, {}};
  // Bad input (an unreadable initial network) is found before the folder is touched.
  if (std::string e = fresh_state(config, ro, s); !e.empty()) return {kExitBadInput, e};
  if (std::string e = start_folder(dir, config); !e.empty()) return {kExitIo, e};
  Folder f{dir, 0, -1, {}, 0};
  return drive(f, s, "", options);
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
  if (std::string e = write_atomic(dir / kSeedsFile, range + "\n"); !e.empty()) return {kExitIo, e};
  SessionOptions per_seed = options;
  per_seed.on_trial = nullptr;
  per_seed.on_step = nullptr;  // one live view cannot show several seeds at once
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
  if (!read_file(dir / kSeedsFile, range))
    return {kExitBadInput, (dir / kSeedsFile).string() + ": cannot read"};
  range.erase(std::remove(range.begin(), range.end(), '\n'), range.end());
  if (!parse_seed_range(range, seeds))
    return {kExitBadInput, (dir / kSeedsFile).string() + ": malformed seed range"};
  ConfigResult base = load_config((dir / "config.toml").string(), {});
  if (!base.ok()) return {kExitBadInput, base.errors.front()};
  SessionOptions per_seed = options;
  per_seed.on_trial = nullptr;
  per_seed.on_step = nullptr;  // one live view cannot show several seeds at once
  return for_each_seed(dir, seeds, jobs, options, [&](std::uint64_t seed, const fs::path& d) {
    std::error_code e;
    if (fs::exists(d / "config.toml", e)) return resume_one(d, per_seed);
    Config c = base.config;
    c.run.seed = seed;
    return run_new(d.string(), c, per_seed);
  });
}

}  // namespace autotelic::run
