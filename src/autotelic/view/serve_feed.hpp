#pragma once
// `autotelic run --serve`: what the browser page of a running run shows, copied out of the step. A LiveFeed
// is an observer of one run's step (experiment/step.hpp): at most `max_per_s` times a second (by wall clock)
// it copies S_t, P_(t-1), E_t, the pose, the bodies, the drives and the recent path into a buffer sized when
// it is made, and at each trial boundary the trial's row; the server's threads copy them out again. The step
// never allocates, logs, touches a file or waits for a lock here: it only tries the lock, and a frame the
// server holds is skipped (the next one comes a frame later). Watching changes nothing in the run.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "autotelic/core/vec2.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/measures.hpp"
#include "autotelic/experiment/observer.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::view {

/// Steps of the path a frame carries: the mobile robot's own, or else the leg body's (the moving decoy's).
inline constexpr int kLivePathSteps = 600;

/// One moment of a run, as the page draws it. Its vectors are sized once (LiveFeed's constructor) and only
/// copied into afterwards.
struct LiveFrame {
  long long seq = 0;  ///< frames taken so far (0: none yet)
  int trial = 0;      ///< from 1
  int step_in_trial = 0;
  long long steps_done = 0;
  int level = 0;              ///< the motor level step 9 is about to perform
  bool has_feedback = false;  ///< r and tau are set (a learner; not the hand-coded tracker)
  int r = 0;
  double tau = 0.0;
  double interest = 0.0;        ///< the signal's interest of the step
  bool has_prediction = false;  ///< prediction and map hold P_(t-1) and E_t
  bool centroid_present = false;
  double centroid_col = 0.0, centroid_row = 0.0;     ///< on the camera's cells
  std::vector<float> s;                              ///< S_t (the camera image alone, or every bank in order)
  std::vector<float> prediction;                     ///< P_(t-1), P's cells
  std::vector<float> map;                            ///< E_t (the signal's map), P's cells
  learn::MapKind map_kind = learn::MapKind::kError;  ///< what the map holds (the signal's MapInfo)
  double map_threshold = 0.0;                        ///< map cells above it count toward the centroid
  double heading_rad = 0.0;
  core::Vec2 robot_pos{};         ///< m
  std::vector<sim::Body> bodies;  ///< every enabled body, in camera order
  sim::DriveState drives;
  std::vector<core::Vec2> path;  ///< the last path_len positions, oldest first (kLivePathSteps slots), m
  int path_len = 0;
};

/// A frame sized for runs of `config`: the buffers a LiveFeed copies into.
LiveFrame sized_frame(const experiment::Config& config);

/// The page's view of one run: an observer of its step. Made with the run's config, before the run starts.
class LiveFeed final : public experiment::Observer {
 public:
  /// `max_per_s`: frames a second at most; `steps_per_s` > 0 holds the run to that many steps a second
  /// (`--live-rate`, by sleeping in on_step as the terminal's live view does).
  LiveFeed(const experiment::Config& config, double max_per_s, double steps_per_s = 0.0);

  void on_step(const experiment::RunState& state, const experiment::StepView& step) override;
  void on_trial_done(const experiment::RunState& state) override;

  /// The config of the run watched.
  const experiment::Config& config() const { return config_; }
  /// Copies the last frame into `out` (any sizes; the server's thread). False when none was taken yet.
  bool read_frame(LiveFrame& out) const;
  /// Copies the rows of the trials done so far into `out`.
  void read_rows(std::vector<experiment::TrialRecord>& out) const;
  /// Rows done so far.
  int rows_done() const;

 private:
  void take(const experiment::RunState& state, const experiment::StepView& step);

  const experiment::Config config_;
  mutable std::mutex mu_;
  LiveFrame frame_;                            ///< guarded by mu_
  std::vector<experiment::TrialRecord> rows_;  ///< guarded by mu_; one slot per trial of the run
  int rows_done_ = 0;                          ///< guarded by mu_
  std::vector<core::Vec2> path_;               ///< the step thread's own ring of positions
  int path_head_ = 0, path_len_ = 0;           ///< its next slot and fill
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point next_{};
  std::chrono::steady_clock::time_point checked_at_{};  ///< the clock's last read
  long long since_check_ = 0;                           ///< steps since then
  long long check_every_ = 1;                           ///< steps between reads
  double steps_per_s_ = 0.0;
  long long steps_seen_ = 0;
  std::chrono::steady_clock::time_point paced_from_{};
};

/// How a watched session ended, for the page.
enum class LiveState { kRunning, kFinished, kStopped, kFailed };

/// The feeds of every run a session drives (one, or one per seed), by run id: the run folder's path
/// relative to the folder the page serves ("." for a single run, "seed-3" for a seed). Thread-safe.
class LiveHub {
 public:
  /// `root`: the folder the page serves (`--out` or the resumed folder).
  LiveHub(std::string root, double max_per_s, double steps_per_s);

  /// The feed of the run in folder `dir`, made for `config` on the first call (io::SessionOptions::watch_run;
  /// any thread, before that run's first step). Owned by the hub.
  experiment::Observer* watch(const std::string& dir, const experiment::Config& config);
  /// The feed of run `id`, or nullptr when no such run was watched.
  const LiveFeed* find(const std::string& id) const;
  /// The ids of the runs watched so far.
  std::vector<std::string> ids() const;
  /// The session ended: how, and what it said.
  void end(LiveState state, const std::string& message);
  LiveState state() const;
  std::string message() const;
  /// Frames a second at most (`--serve-fps`).
  double max_per_s() const { return max_per_s_; }

 private:
  const std::string root_;
  const double max_per_s_, steps_per_s_;
  mutable std::mutex mu_;
  std::map<std::string, std::unique_ptr<LiveFeed>> feeds_;
  LiveState state_ = LiveState::kRunning;
  std::string message_;
};

}  // namespace autotelic::view
