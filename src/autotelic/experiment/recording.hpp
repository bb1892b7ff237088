#pragma once
// Recording: every step of a few chosen trials (record.trials), kept for the report's Figures 2, 4 and 6.
// For each recorded step: S_t (every bank: with the camera alone, its image), the prediction P_(t-1) and the
// map of step 2 (E_t) over P's banks, its centroid, r, tau, the motor level, and the arena (the developing
// robot's heading, every body's pose; with drives, the robot's position and drives too). The banks
// (docs/how-to/senses.md) are the config's, Config::learning.banks: empty for the paper's camera alone.
//
// The buffers of every recorded trial are sized when the run starts (a trial has at most
// 2 * world.max_leg_steps steps, or run.trial_steps without a leg body); the recorder, an observer of the
// step, only copies into them.
//
// The file recording.bin is io/recording_file.hpp's.

#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/experiment/trial_spec.hpp"

namespace autotelic::experiment {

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
  static constexpr std::uint8_t kDecoyInView = 8;    ///< some part of the leg body (the decoy) was in S_t

  std::uint8_t leg = 0;       ///< 0 leftward, 1 rightward
  std::uint8_t flags = 0;     ///< kHas* bits
  std::int8_t r = 0;          ///< reinforcement of step 3
  std::uint8_t level = 0;     ///< motor level 0..8 performed at step 9
  float tau = 0.0f;           ///< temperature used at step 7
  float centroid_col = 0.0f;  ///< the map's centroid, cells (column 0..width-1)
  float centroid_row = 0.0f;  ///< cells (row 0..height-1)
  /// the developing robot's heading when S_t was seen, counter-clockwise from east
  float heading_rad = 0.0f;
  // A mobile robot's (Recording::mobile; 0 otherwise):
  float x_m = 0.0f;     ///< the developing robot's centre when S_t was seen, m east of the arena centre
  float y_m = 0.0f;     ///< m north
  float energy = 0.0f;  ///< its drives then (docs/how-to/drives.md), each in [0, 1]
  float pain = 0.0f;
  float restless = 0.0f;

  /// True when flag `bit` (kHas*, kDecoyInView) is set.
  bool has(std::uint8_t bit) const { return (flags & bit) != 0; }
};

/// Where one body was when S_t was seen.
struct RecordedPose {
  float x_m = 0.0f;          ///< centre, m east of the arena centre
  float y_m = 0.0f;          ///< m north
  float heading_rad = 0.0f;  ///< counter-clockwise from east
  float bearing_rad = 0.0f;  ///< bearing from the developing robot's heading, left positive
  std::uint8_t in_view = 0;  ///< 1 when some part of it was in S_t
  /// 0 while it is gone (food eaten); formats 2 and 3 keep no such flag and read 1
  std::uint8_t present = 1;
};

/// Every step of one recorded trial. Buffers hold `capacity` steps; the first `steps` are filled.
struct TrialRecording {
  int trial = 0;                    ///< trial number, from 1
  int steps = 0;                    ///< steps recorded
  int capacity = 0;                 ///< steps the buffers hold
  int bodies = 0;                   ///< bodies per step
  int leg_body = -1;                ///< the one carrying the legs (Recording::leg_body)
  int s_cells = 0;                  ///< values of S_t per step (Recording::s_cells)
  int p_cells = 0;                  ///< values of P_(t-1) and of E_t per step (Recording::p_cells)
  bool mobile = false;              ///< the steps keep the robot's position and drives (Recording::mobile)
  std::vector<RecordedStep> step;   ///< capacity entries
  std::vector<RecordedPose> pose;   ///< capacity x bodies: pose(k, b) is body b at step k
  RecordingBuffer<std::uint8_t> s;  ///< capacity x s_cells: S_t, 0..255 (set for the first `steps`)
  RecordingBuffer<std::uint8_t> p;  ///< capacity x p_cells: P_(t-1), 0..255 (0 where the step has none)
  RecordingBuffer<std::int8_t> e;   ///< capacity x p_cells: E_t (the signal's map), -127..127 (0: none)

  /// Body `b` (an index into Recording::body_names) at step `k` (from 0).
  const RecordedPose& at(int k, int b) const { return pose[static_cast<std::size_t>(k) * bodies + b]; }
};

/// The recorded trials of a run, in trial order.
struct Recording {
  int width = 0;                        ///< camera image columns
  int height = 0;                       ///< camera image rows
  core::BankLayout layout;              ///< S's and P's banks; empty: the camera alone (S = P = the image)
  std::vector<std::string> body_names;  ///< the world's bodies, in camera order
  int leg_body = -1;                    ///< the one that carries the legs (the paper's decoy), -1 for none
  /// The run has drives (experiment::has_drive_measures: a mobile robot, or the drives on): each step keeps
  /// the robot's position and drives and each body whether it is present.
  bool mobile = false;
  std::vector<TrialRecording> trials;

  /// Values per camera image.
  int cells() const { return width * height; }
  /// Values of S_t per step: every bank's.
  int s_cells() const { return layout.banks.empty() ? cells() : layout.s_size; }
  /// Values of P_(t-1) (and of E_t) per step: the predicted banks'.
  int p_cells() const { return layout.banks.empty() ? cells() : layout.p_size; }
};

/// A recording for `config` (validated) with the buffers of every trial it records sized.
Recording make_recording(const Config& config);

/// Keeps one step of `view` in `rec`: S_t, P_(t-1), E_t, its centroid, r, tau, the level and every body's
/// pose. Never allocates.
void record_step(TrialRecording& rec, const StepView& view);

/// The recording as an observer of the step: it starts a recorded trial at its first leg and keeps each of
/// its steps.
class Recorder final : public Observer {
 public:
  explicit Recorder(Recording& recording) : recording_(recording) {}
  void on_leg_start(const RunState& state, sim::Leg leg) override;
  void on_step(const RunState&, const StepView& view) override {
    if (current_ != nullptr) record_step(*current_, view);
  }
  void on_trial_done(const RunState&) override { current_ = nullptr; }

 private:
  Recording& recording_;
  TrialRecording* current_ = nullptr;
};

/// How many of the recorded trials are finished after `trials_done` trials.
int recorded_done(const Recording& recording, int trials_done);

/// "" when `recorded`'s banks (names, shapes, predicted or not, in order) are `config_banks`
/// (Config::learning.banks), else a message naming both layouts (core::BankLayout::describe).
std::string check_recorded_banks(const Recording& recorded, const core::BankLayout& config_banks);

/// Copies the steps of every trial of `from` (a decoded recording.bin, e.g. at a resume) into the same trial
/// of `into` (made by make_recording). Returns "" or what does not fit (other banks, naming both layouts;
/// another image size; an unknown trial; more steps than the buffers hold).
std::string restore_recording(Recording& into, const Recording& from);

}  // namespace autotelic::experiment
