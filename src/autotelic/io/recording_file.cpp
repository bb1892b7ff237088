#include "autotelic/io/recording_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "autotelic/learn/network_codec.hpp"

namespace autotelic::io {
namespace {

using experiment::RecordedPose;
using experiment::RecordedStep;
using experiment::Recording;
using experiment::TrialRecording;

constexpr char kMagic[8] = {'A', 'T', 'L', 'R', 'E', 'C', '\r', '\n'};
constexpr std::size_t kStepScalarBytes = 4 + 4 * sizeof(float);  // u8 x 4, then four f32
constexpr std::size_t kPoseBytes = 4 * sizeof(float) + 1;
constexpr std::size_t kMobileStepBytes = 5 * sizeof(float);  // format 4: x, y, energy, pain, restless
constexpr std::size_t kMobilePoseBytes = 1;                  // format 4: present
constexpr std::uint32_t kMaxBodies = 1024;
constexpr std::uint32_t kMaxName = 256;

// Hands recording.bin's bytes but the checksum to `out(std::string_view)`, in order.
template <class Out>
void emit(const Recording& recording, Out& out) {
  auto put = [&out](auto v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    out(std::string_view(b, sizeof v));
  };
  const std::size_t ns = static_cast<std::size_t>(recording.s_cells());
  const std::size_t n = static_cast<std::size_t>(recording.p_cells());
  const bool mobile = recording.mobile;
  const bool with_banks = mobile || !recording.layout.banks.empty();
  out(std::string_view(kMagic, sizeof kMagic));
  put(std::uint32_t{mobile       ? kRecordingFormatMobile
                    : with_banks ? kRecordingFormatBanks
                                 : kRecordingFormatVersion});
  put(static_cast<std::uint32_t>(recording.width));
  put(static_cast<std::uint32_t>(recording.height));
  if (with_banks) {
    core::ByteWriter banks;
    learn::put_banks(banks, recording.layout);
    out(banks.bytes());
  }
  put(static_cast<std::uint32_t>(recording.body_names.size()));
  for (const std::string& name : recording.body_names) {
    put(static_cast<std::uint32_t>(name.size()));
    out(name);
  }
  put(static_cast<std::int32_t>(recording.leg_body));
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
      for (float v : {st.tau, st.centroid_col, st.centroid_row, st.heading_rad}) put(v);
      if (mobile) {
        for (float v : {st.x_m, st.y_m, st.energy, st.pain, st.restless}) put(v);
      }
      for (int b = 0; b < tr.bodies; ++b) {
        const RecordedPose& p = tr.at(k, b);
        for (float v : {p.x_m, p.y_m, p.heading_rad, p.bearing_rad}) put(v);
        put(p.in_view);
        if (mobile) put(p.present);
      }
      const std::size_t at = static_cast<std::size_t>(k) * n;
      out(std::string_view(reinterpret_cast<const char*>(tr.s.data() + k * ns), ns));
      out(std::string_view(reinterpret_cast<const char*>(tr.p.data() + at), n));
      out(std::string_view(reinterpret_cast<const char*>(tr.e.data() + at), n));
    }
  }
}

}  // namespace

std::string encode_recording(const Recording& recording) {
  std::string bytes;
  auto append = [&bytes](std::string_view b) { bytes.append(b); };
  emit(recording, append);
  const std::uint64_t sum = core::fnv1a64(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

std::string write_recording_file(const std::string& path, const Recording& recording) {
  AtomicFile file(path);
  std::uint64_t sum = core::fnv1a64("");
  auto out = [&](std::string_view b) {
    sum = core::fnv1a64(b, sum);
    file.append(b);
  };
  emit(recording, out);
  const std::uint64_t total = sum;
  file.append(std::string_view(reinterpret_cast<const char*>(&total), sizeof total));
  if (std::string e = file.commit(); !e.empty()) return e + " (" + path + ")";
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
  core::ByteReader r(bytes.substr(0, body), sizeof kMagic);
  std::uint32_t version = 0, width = 0, height = 0, bodies = 0;
  r.get(version);
  if (version != kRecordingFormatVersion && version != kRecordingFormatBanks &&
      version != kRecordingFormatMobile) {
    error = "format version " + std::to_string(version) + ", this build reads versions " +
            std::to_string(kRecordingFormatVersion) + " to " + std::to_string(kRecordingFormatMobile) +
            (version < kRecordingFormatVersion
                 ? " (an older autotelic wrote it, before recordings kept every body: run again to record it)"
                 : "");
    return false;
  }
  if (sum != core::fnv1a64(bytes.substr(0, body))) {
    error = "checksum mismatch: the file is truncated or corrupted";
    return false;
  }
  r.get(width);
  r.get(height);
  Recording out;
  out.mobile = version == kRecordingFormatMobile;
  // Format 4 keeps the banks as format 3 does, none for the camera alone.
  if (version != kRecordingFormatVersion &&
      (!learn::get_banks(r, out.layout) || (version == kRecordingFormatBanks && out.layout.banks.empty()) ||
       (!out.layout.banks.empty() && out.layout.p_size == 0))) {
    error = "malformed banks in the header";
    return false;
  }
  r.get(bodies);
  constexpr std::uint32_t kMaxSide = 4096;
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide || bodies > kMaxBodies) {
    error = "implausible sizes in the header";
    return false;
  }
  out.width = static_cast<int>(width);
  out.height = static_cast<int>(height);
  for (std::uint32_t b = 0; b < bodies; ++b) {
    std::uint32_t len = 0;
    if (!r.get(len) || len > kMaxName || len > r.remaining()) {
      error = "truncated in the body names";
      return false;
    }
    std::string name(len, '\0');
    r.take(name.data(), len);
    out.body_names.push_back(std::move(name));
  }
  std::int32_t leg_body = -1;
  std::uint32_t count = 0;
  if (!r.get(leg_body) || !r.get(count) || leg_body < -1 || leg_body >= static_cast<std::int32_t>(bodies) ||
      count > experiment::kMaxRecordedTrials) {
    error = "implausible header";
    return false;
  }
  out.leg_body = leg_body;
  const std::size_t ns = static_cast<std::size_t>(out.s_cells());
  const std::size_t n = static_cast<std::size_t>(out.p_cells());
  const std::size_t per_step = kStepScalarBytes + bodies * kPoseBytes + ns + 2 * n +
                               (out.mobile ? kMobileStepBytes + bodies * kMobilePoseBytes : 0);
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
    tr.bodies = static_cast<int>(bodies);
    tr.leg_body = leg_body;
    tr.s_cells = static_cast<int>(ns);
    tr.p_cells = static_cast<int>(n);
    tr.mobile = out.mobile;
    tr.step.resize(steps);
    tr.pose.resize(static_cast<std::size_t>(steps) * bodies);
    tr.s.resize(steps * ns);
    tr.p.resize(steps * n);
    tr.e.resize(steps * n);
    for (std::uint32_t k = 0; k < steps; ++k) {
      RecordedStep& st = tr.step[k];
      r.get(st.leg);
      r.get(st.flags);
      r.get(st.r);
      r.get(st.level);
      for (float* v : {&st.tau, &st.centroid_col, &st.centroid_row, &st.heading_rad}) r.get(*v);
      if (out.mobile) {
        for (float* v : {&st.x_m, &st.y_m, &st.energy, &st.pain, &st.restless}) r.get(*v);
      }
      for (std::uint32_t b = 0; b < bodies; ++b) {
        RecordedPose& p = tr.pose[static_cast<std::size_t>(k) * bodies + b];
        for (float* v : {&p.x_m, &p.y_m, &p.heading_rad, &p.bearing_rad}) r.get(*v);
        r.get(p.in_view);
        if (out.mobile) r.get(p.present);
        if (p.in_view > 1 || p.present > 1) {
          error = "trial " + std::to_string(trial) + " step " + std::to_string(k + 1) +
                  ": bad in-view or present flag";
          return false;
        }
      }
      r.take(tr.s.data() + k * ns, ns);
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

std::string read_recording_file(const std::string& path, Recording& recording) {
  std::string bytes, error;
  if (std::string e = read_file(path, bytes); !e.empty()) return e;
  if (!decode_recording(bytes, recording, error)) return path + ": " + error;
  return "";
}

}  // namespace autotelic::io
