#pragma once
// Recording: every step of a few chosen trials (record.trials), kept for the report's Figures 2, 4 and 6.
// For each recorded step: the camera image S_t, the prediction P_(t-1), the map of step 2 (E_t), its
// centroid, r, tau, the motor level, and the arena (the developing robot's heading, the moving decoy's pose).
//
// The buffers of every recorded trial are sized when the run starts (a trial has at most
// 2 * world.max_leg_steps steps); record_observation and record_decision only copy into them, and the file is
// written with the rest of the run folder at the end.
//
// recording.bin, little-endian:
//   magic "ATLREC\r\n" (8 bytes), u32 format version, u32 width, u32 height, u32 number of trials;
//   per trial: u32 trial number, u32 step count, then per step:
//     u8 leg (0 leftward, 1 rightward), u8 flags (RecordedStep::kHas*), i8 r, u8 motor level,
//     f32 tau, f32 centroid column, f32 centroid row (cells),
//     f32 heading (rad), f32 decoy x (m), f32 decoy y (m), f32 decoy heading (rad), f32 decoy bearing (rad),
//     u8[width * height] S_t as round(255 v), u8[width * height] P_(t-1) as round(255 v),
//     i8[width * height] E_t as round(127 e) (values clamped to [0, 1] and [-1, 1]);
//   last a u64 FNV-1a checksum of every byte before it.

#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "autotelic/run/config.hpp"
#include "autotelic/run/world.hpp"

namespace autotelic::run {

struct StepInfo;  // experiment.hpp

inline constexpr unsigned kRecordingFormatVersion = 1;

/// At most this many trials are recorded in one run (each may hold 2 * world.max_leg_steps steps).
inline constexpr int kMaxRecordedTrials = 50;

/// An allocator that leaves values of trivial types uninitialised: sizing a recording's image buffers
/// reserves their memory when the run starts without writing it, so that only the pages of the steps recorded
/// are ever touched (a page fault costs as much as recording a step).
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  /// Default-initialises: nothing is written for a trivial type.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A recording's image buffer: a vector whose resize() does not zero what it adds.
template <class T>
using RecordingBuffer = std::vector<T, UninitializedAllocator<T>>;

/// The scalars of one recorded step.
struct RecordedStep {
  static constexpr std::uint8_t kHasPrediction = 1;  ///< P_(t-1) existed, so p and e are set
  static constexpr std::uint8_t kHasFeedback = 2;    ///< r and tau were computed (the learner)
  static constexpr std::uint8_t kHasCentroid = 4;    ///< the step-2 map had a centroid
  static constexpr std::uint8_t kDecoyInView = 8;    ///< some part of the moving decoy was in S_t

  std::uint8_t leg = 0;       ///< 0 leftward, 1 rightward
  std::uint8_t flags = 0;     ///< kHas* bits
  std::int8_t r = 0;          ///< reinforcement of step 3
  std::uint8_t level = 0;     ///< motor level 0..8 performed at step 9
  float tau = 0.0f;           ///< temperature used at step 7
  float centroid_col = 0.0f;  ///< the map's centroid, cells (column 0..width-1)
  float centroid_row = 0.0f;  ///< cells (row 0..height-1)
  float heading_rad =
      0.0f;                ///< the developing robot's heading when S_t was seen, counter-clockwise from east
  float decoy_x_m = 0.0f;  ///< the moving decoy's centre, m east of the arena centre
  float decoy_y_m = 0.0f;  ///< m north of the arena centre
  float decoy_heading_rad = 0.0f;
  float decoy_bearing_rad = 0.0f;  ///< bearing of the decoy from the heading, left positive

  /// True when flag `bit` (kHas*, kDecoyInView) is set.
  bool has(std::uint8_t bit) const { return (flags & bit) != 0; }
};

/// Every step of one recorded trial. Buffers hold `capacity` steps; the first `steps` are filled.
struct TrialRecording {
  int trial = 0;                    ///< trial number, from 1
  int steps = 0;                    ///< steps recorded
  int capacity = 0;                 ///< steps the buffers hold
  std::vector<RecordedStep> step;   ///< capacity entries
  RecordingBuffer<std::uint8_t> s;  ///< capacity x (width * height): S_t, 0..255 (set for the first `steps`)
  RecordingBuffer<std::uint8_t> p;  ///< P_(t-1), 0..255 (0 where the step has no prediction)
  RecordingBuffer<std::int8_t> e;   ///< E_t (the signal's map), -127..127 (0 where there is none)
};

/// The recorded trials of a run, in trial order.
struct Recording {
  int width = 0;   ///< image columns
  int height = 0;  ///< image rows
  std::vector<TrialRecording> trials;

  /// Values per image.
  int cells() const { return width * height; }
};

/// The trials `spec` (record.trials) names in a run of `trials` trials, sorted, each once. `spec` is a comma
/// separated list of "first", "mid" (trial (trials + 1) / 2), "last", a trial number N or a range "A-B";
/// "" or "none" names none. Numbers past `trials` are left out, so a config may name trial 44 and still run
/// with --trials 10. Returns "" or what is wrong (a malformed item, a number below 1, more than
/// kMaxRecordedTrials trials).
std::string parse_recorded_trials(std::string_view spec, int trials, std::vector<int>& out);

/// A recording for `config` (validated) with the buffers of every trial it records sized.
Recording make_recording(const Config& config);

/// The recording of trial `trial`, emptied to receive its steps, or nullptr when it is not recorded.
TrialRecording* begin_trial_recording(Recording& recording, int trial);

/// After step 1: keeps S_t, P_(t-1) (`p_prev`, the controller's prediction before it decides; empty for one
/// that does not predict) and the arena. Starts a new step. Never allocates.
void record_observation(TrialRecording& rec, const World& world, std::span<const float> p_prev);

/// After steps 2 to 8: keeps whether P_(t-1) existed, r, tau, the map (`map`, E_t; may be empty), its
/// centroid and the motor level of the step record_observation started. Never allocates.
void record_decision(TrialRecording& rec, const StepInfo& info, std::span<const float> map, int level);

/// Copies the steps of every trial of `from` (a decoded recording.bin, e.g. at a resume) into the same trial
/// of `into` (made by make_recording). Returns "" or what does not fit (another image size, an unknown trial,
/// more steps than the buffers hold).
std::string restore_recording(Recording& into, const Recording& from);

/// recording.bin's bytes.
std::string encode_recording(const Recording& recording);

/// Writes recording.bin's bytes to `path` atomically (a temporary file, fsync, rename, fsync of the folder),
/// through a small buffer rather than a copy of the file in memory. Returns "" or an error naming the file.
std::string write_recording_file(const std::string& path, const Recording& recording);

/// Reads recording.bin's bytes; on failure returns false and says why in `error` (never crashes).
bool decode_recording(std::string_view bytes, Recording& recording, std::string& error);

}  // namespace autotelic::run
