#include "autotelic/run/recording.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "autotelic/core/check.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/run/experiment.hpp"

namespace autotelic::run {
namespace {

constexpr char kMagic[8] = {'A', 'T', 'L', 'R', 'E', 'C', '\r', '\n'};
constexpr std::size_t kStepScalarBytes = 4 + 8 * sizeof(float);  // u8 x 4, then eight f32

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A whole-string positive decimal integer; false for anything else.
bool parse_int(std::string_view s, long long& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

// A trial number of an item: a keyword or a decimal integer.
bool parse_trial(std::string_view s, int trials, long long& out) {
  if (s == "first") {
    out = 1;
  } else if (s == "mid") {
    out = (trials + 1) / 2;
  } else if (s == "last") {
    out = trials;
  } else {
    return parse_int(s, out);
  }
  return true;
}

std::string quoted(std::string_view s) {
  std::string q(1, '"');
  q += s;
  q += '"';
  return q;
}

std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

std::int8_t to_i8(float v) {
  const float x = std::clamp(v, -1.0f, 1.0f) * 127.0f;
  return static_cast<std::int8_t>(x < 0.0f ? x - 0.5f : x + 0.5f);
}

// A bounds-checked reader: a read past the end returns false and leaves its target alone.
struct Cursor {
  std::string_view bytes;
  std::size_t pos = 0;
  std::size_t remaining() const { return bytes.size() - pos; }
  bool take(void* to, std::size_t n) {
    if (remaining() < n) return false;
    std::memcpy(to, bytes.data() + pos, n);
    pos += n;
    return true;
  }
  template <class T>
  bool get(T& v) {
    return take(&v, sizeof(T));
  }
};

}  // namespace

std::string parse_recorded_trials(std::string_view spec, int trials, std::vector<int>& out) {
  out.clear();
  spec = trim(spec);
  if (spec.empty() || spec == "none") return "";
  long long count = 0;
  std::vector<int> picked;
  while (true) {
    const std::size_t comma = spec.find(',');
    const std::string_view item = trim(spec.substr(0, comma));
    const std::size_t dash = item.find('-');
    long long lo = 0, hi = 0;
    const bool ok = dash == std::string_view::npos ? parse_trial(item, trials, lo) && (hi = lo, true)
                                                   : parse_trial(trim(item.substr(0, dash)), trials, lo) &&
                                                         parse_trial(trim(item.substr(dash + 1)), trials, hi);
    if (!ok) {
      return quoted(item) +
             " is not a trial: expected first, mid, last, a trial number N or a range A-B, comma separated";
    }
    if (lo < 1 || hi < lo) return quoted(item) + ": trials count from 1 and a range A-B needs A <= B";
    if (lo <= trials)
      count += std::min<long long>(hi, trials) - lo + 1;  // trials past the end record nothing
    if (count > kMaxRecordedTrials) {
      return "names more than " + std::to_string(kMaxRecordedTrials) +
             " trials (each keeps every step in memory)";
    }
    for (long long t = lo; t <= std::min<long long>(hi, trials); ++t) picked.push_back(static_cast<int>(t));
    if (comma == std::string_view::npos) break;
    spec.remove_prefix(comma + 1);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  out = std::move(picked);
  return "";
}

Recording make_recording(const Config& config) {
  Recording rec;
  rec.width = config.camera.width;
  rec.height = config.camera.height;
  std::vector<int> trials;
  const std::string error = parse_recorded_trials(config.record.trials.text, config.run.trials, trials);
  AUTOTELIC_ASSERT(error.empty());  // validate() checked record.trials
  const int capacity = 2 * config.world.max_leg_steps;
  const std::size_t cells = static_cast<std::size_t>(capacity) * rec.cells();
  for (int t : trials) {
    TrialRecording& tr = rec.trials.emplace_back();
    tr.trial = t;
    tr.capacity = capacity;
    tr.step.assign(capacity, RecordedStep{});
    tr.s.resize(cells);  // uninitialised: record_observation writes every value of a step it starts
    tr.p.resize(cells);
    tr.e.resize(cells);
  }
  return rec;
}

TrialRecording* begin_trial_recording(Recording& recording, int trial) {
  for (TrialRecording& tr : recording.trials) {
    if (tr.trial == trial) {
      tr.steps = 0;
      return &tr;
    }
  }
  return nullptr;
}

void record_observation(TrialRecording& rec, const World& world, std::span<const float> p_prev) {
  // A trial ends after 2 * max_leg_steps steps at the latest, which is the capacity; the check keeps a
  // release build safe should that ever change.
  AUTOTELIC_ASSERT(rec.steps < rec.capacity);
  if (rec.steps >= rec.capacity) return;
  const std::span<const float> s = world.frame.image.view();
  const std::size_t n = s.size();
  const std::size_t at = static_cast<std::size_t>(rec.steps) * n;
  RecordedStep& st = rec.step[rec.steps];
  st = RecordedStep{};
  st.leg = static_cast<std::uint8_t>(world.state.leg);
  st.flags = decoy_in_view(world) ? RecordedStep::kDecoyInView : 0;
  st.heading_rad = static_cast<float>(world.state.heading_rad);
  st.decoy_x_m = static_cast<float>(world.state.decoy.pos.x);
  st.decoy_y_m = static_cast<float>(world.state.decoy.pos.y);
  st.decoy_heading_rad = static_cast<float>(world.state.decoy.heading_rad);
  st.decoy_bearing_rad = static_cast<float>(sim::decoy_bearing_rad(world.state));
  for (std::size_t i = 0; i < n; ++i) rec.s[at + i] = to_u8(s[i]);
  if (p_prev.size() == n) {
    for (std::size_t i = 0; i < n; ++i) rec.p[at + i] = to_u8(p_prev[i]);
  } else {
    std::fill_n(rec.p.begin() + static_cast<std::ptrdiff_t>(at), n, std::uint8_t{0});
  }
  std::fill_n(rec.e.begin() + static_cast<std::ptrdiff_t>(at), n, std::int8_t{0});  // until record_decision
  ++rec.steps;
}

void record_decision(TrialRecording& rec, const StepInfo& info, std::span<const float> map, int level) {
  if (rec.steps == 0) return;
  const std::size_t n = rec.s.size() / static_cast<std::size_t>(rec.capacity);
  const std::size_t at = static_cast<std::size_t>(rec.steps - 1) * n;
  RecordedStep& st = rec.step[rec.steps - 1];
  st.level = static_cast<std::uint8_t>(level);
  if (info.has_feedback) {
    st.flags |= RecordedStep::kHasFeedback;
    st.r = static_cast<std::int8_t>(info.r);
    st.tau = static_cast<float>(info.tau);
  }
  // A leg's first step has no P_(t-1): the controller's buffers still hold the previous leg's, so they are
  // not kept.
  const bool mapped = info.has_prediction && map.size() == n;
  if (!info.has_prediction) std::fill_n(rec.p.begin() + static_cast<std::ptrdiff_t>(at), n, std::uint8_t{0});
  if (info.has_prediction) st.flags |= RecordedStep::kHasPrediction;
  if (mapped) {
    for (std::size_t i = 0; i < n; ++i) rec.e[at + i] = to_i8(map[i]);
  } else {
    std::fill_n(rec.e.begin() + static_cast<std::ptrdiff_t>(at), n, std::int8_t{0});
  }
  if (info.centroid.present) {
    st.flags |= RecordedStep::kHasCentroid;
    st.centroid_col = static_cast<float>(info.centroid.col);
    st.centroid_row = static_cast<float>(info.centroid.row);
  }
}

std::string restore_recording(Recording& into, const Recording& from) {
  if (from.width != into.width || from.height != into.height) return "recorded images are of another size";
  const std::size_t n = static_cast<std::size_t>(into.cells());
  for (const TrialRecording& f : from.trials) {
    TrialRecording* t = nullptr;
    for (TrialRecording& c : into.trials) t = c.trial == f.trial ? &c : t;
    if (t == nullptr) return "trial " + std::to_string(f.trial) + " is not one record.trials names";
    if (f.steps > t->capacity)
      return "trial " + std::to_string(f.trial) + " has more steps than a trial can have";
    t->steps = f.steps;
    std::copy_n(f.step.begin(), f.steps, t->step.begin());
    std::copy_n(f.s.begin(), f.steps * n, t->s.begin());
    std::copy_n(f.p.begin(), f.steps * n, t->p.begin());
    std::copy_n(f.e.begin(), f.steps * n, t->e.begin());
  }
  return "";
}

namespace {

// Hands recording.bin's bytes but the checksum to `out(std::string_view)`, in order.
template <class Out>
void emit(const Recording& recording, Out& out) {
  auto put = [&out](auto v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    out(std::string_view(b, sizeof v));
  };
  const std::size_t n = static_cast<std::size_t>(recording.cells());
  out(std::string_view(kMagic, sizeof kMagic));
  put(std::uint32_t{kRecordingFormatVersion});
  put(static_cast<std::uint32_t>(recording.width));
  put(static_cast<std::uint32_t>(recording.height));
  put(static_cast<std::uint32_t>(recording.trials.size()));
  for (const TrialRecording& tr : recording.trials) {
    put(static_cast<std::uint32_t>(tr.trial));
    put(static_cast<std::uint32_t>(tr.steps));
    for (int k = 0; k < tr.steps; ++k) {
      const RecordedStep& st = tr.step[k];
      put(st.leg);
      put(st.flags);
      put(st.r);
      put(st.level);
      for (float v : {st.tau, st.centroid_col, st.centroid_row, st.heading_rad, st.decoy_x_m, st.decoy_y_m,
                      st.decoy_heading_rad, st.decoy_bearing_rad}) {
        put(v);
      }
      const std::size_t at = static_cast<std::size_t>(k) * n;
      out(std::string_view(reinterpret_cast<const char*>(tr.s.data() + at), n));
      out(std::string_view(reinterpret_cast<const char*>(tr.p.data() + at), n));
      out(std::string_view(reinterpret_cast<const char*>(tr.e.data() + at), n));
    }
  }
}

std::size_t encoded_size(const Recording& recording) {
  const std::size_t n = static_cast<std::size_t>(recording.cells());
  std::size_t size = sizeof kMagic + 4 * sizeof(std::uint32_t) + sizeof(std::uint64_t);
  for (const TrialRecording& tr : recording.trials) {
    size += 2 * sizeof(std::uint32_t) + static_cast<std::size_t>(tr.steps) * (kStepScalarBytes + 3 * n);
  }
  return size;
}

}  // namespace

std::string encode_recording(const Recording& recording) {
  std::string bytes;
  bytes.reserve(encoded_size(recording));
  auto append = [&bytes](std::string_view b) { bytes.append(b); };
  emit(recording, append);
  const std::uint64_t sum = core::fnv1a64(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

std::string write_recording_file(const std::string& path, const Recording& recording) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot write " + tmp;
  // Through one small buffer: the file is not built in memory first, whose fresh pages would cost more than
  // the copying (a recording is megabytes).
  char chunk[1 << 16];
  std::size_t used = 0;
  bool ok = true;
  std::uint64_t sum = core::fnv1a64("");
  auto flush = [&] {
    for (std::size_t done = 0; ok && done < used;) {
      const ssize_t w = ::write(fd, chunk + done, used - done);
      ok = w > 0;
      done += ok ? static_cast<std::size_t>(w) : 0;
    }
    used = 0;
  };
  auto out = [&](std::string_view b) {
    sum = core::fnv1a64(b, sum);
    while (!b.empty()) {
      const std::size_t take = std::min(b.size(), sizeof chunk - used);
      std::memcpy(chunk + used, b.data(), take);
      used += take;
      b.remove_prefix(take);
      if (used == sizeof chunk) flush();
    }
  };
  emit(recording, out);
  const std::uint64_t total = sum;
  out(std::string_view(reinterpret_cast<const char*>(&total), sizeof total));
  flush();
  ok = ok && ::fsync(fd) == 0;
  ok = ::close(fd) == 0 && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    return "cannot write " + path + " (disk full?)";
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return "";
}

bool decode_recording(std::string_view bytes, Recording& recording, std::string& error) {
  constexpr std::size_t kHeader = sizeof kMagic + 4 * sizeof(std::uint32_t);
  if (bytes.size() < kHeader + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    error = "not an autotelic recording (bad magic number or too short)";
    return false;
  }
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + body, sizeof sum);
  if (sum != core::fnv1a64(bytes.substr(0, body))) {
    error = "checksum mismatch: the file is truncated or corrupted";
    return false;
  }
  Cursor r{bytes.substr(0, body), sizeof kMagic};
  std::uint32_t version = 0, width = 0, height = 0, count = 0;
  r.get(version);
  r.get(width);
  r.get(height);
  r.get(count);
  if (version != kRecordingFormatVersion) {
    error = "format version " + std::to_string(version) + ", this build reads " +
            std::to_string(kRecordingFormatVersion);
    return false;
  }
  constexpr std::uint32_t kMaxSide = 4096;
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide || count > kMaxRecordedTrials) {
    error = "implausible sizes in the header";
    return false;
  }
  Recording out;
  out.width = static_cast<int>(width);
  out.height = static_cast<int>(height);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const std::size_t per_step = kStepScalarBytes + 3 * n;
  for (std::uint32_t t = 0; t < count; ++t) {
    std::uint32_t trial = 0, steps = 0;
    // The step count must fit the bytes left before anything is allocated from it.
    if (!r.get(trial) || !r.get(steps) || steps > r.remaining() / per_step) {
      error = "truncated in the header of recorded trial " + std::to_string(t + 1);
      return false;
    }
    TrialRecording& tr = out.trials.emplace_back();
    tr.trial = static_cast<int>(trial);
    tr.steps = tr.capacity = static_cast<int>(steps);
    tr.step.resize(steps);
    tr.s.resize(steps * n);
    tr.p.resize(steps * n);
    tr.e.resize(steps * n);
    for (std::uint32_t k = 0; k < steps; ++k) {
      RecordedStep& st = tr.step[k];
      r.get(st.leg);
      r.get(st.flags);
      r.get(st.r);
      r.get(st.level);
      for (float* v : {&st.tau, &st.centroid_col, &st.centroid_row, &st.heading_rad, &st.decoy_x_m,
                       &st.decoy_y_m, &st.decoy_heading_rad, &st.decoy_bearing_rad}) {
        r.get(*v);
      }
      r.take(tr.s.data() + k * n, n);
      r.take(tr.p.data() + k * n, n);
      r.take(tr.e.data() + k * n, n);
      if (st.leg > 1 || st.level > 8 || st.r < -1 || st.r > 1) {
        error = "trial " + std::to_string(trial) + " step " + std::to_string(k + 1) + ": values out of range";
        return false;
      }
    }
  }
  if (r.remaining() != 0) {
    error = "file length does not match the step counts in it";
    return false;
  }
  recording = std::move(out);
  return true;
}

}  // namespace autotelic::run
