#pragma once
// `autotelic run --live`: the run drawn in the terminal while it goes. The camera image S_t and the error map
// E_t as Unicode half-blocks in ANSI 256 colours, with the trial, the score so far, r, tau and the motor
// level. With several banks (docs/how-to/senses.md): S_t of every bank, P_(t-1) and E_t of the predicted
// ones, each a picture of its banks side by side (experiment::bank_picture: the sonar a ring around the
// robot). A run with drives (docs/how-to/drives.md) also shows the arena from above (the robot where it is,
// food that is there) and a line of its drives: energy, pain, restlessness and well-being W. It is an
// observer of the step (experiment/step.hpp), so a run without --live pays nothing for it; with it, the step
// only checks the clock and a redraw happens at most max_per_s times a second. `--live-rate` paces the run by
// sleeping here, in the observer, never in the step.

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::view {

/// How a frame of the live view is laid out.
struct LiveLayout {
  int scale = 2;  ///< terminal cells per image pixel across (and half-cells down)
  /// map cells above this are drawn as counted: the signal's MapInfo (live_layout)
  double error_threshold = 0.0;
  learn::MapKind map_kind = learn::MapKind::kError;  ///< what the map holds (the signal's MapInfo)
  bool color = true;  ///< ANSI colours; false draws shades with plain characters
};

/// The arena from above as a square of pixels (256-colour indices, row 0 north), for the live view of a run
/// with drives: the wall, the floor, every present body (food green), the robot and the cell ahead of it.
struct LiveArena {
  int size = 0;            ///< pixels across and down
  std::vector<int> color;  ///< size x size, row by row
  int robot_col = 0;       ///< the pixel of the robot's centre
  int robot_row = 0;
  int at(int col, int row) const { return color[static_cast<std::size_t>(row) * size + col]; }
};

/// The arena of `world` drawn `size` pixels across (the wall's circle touching the square's edges).
LiveArena live_arena(const sim::World& world, int size);

/// The layout for a run: the signal's map kind and threshold (learn::Signal::map_info).
LiveLayout live_layout(const experiment::RunState& state);

/// One frame of the live view for `step` of `state`: ANSI text that starts at the terminal's home position
/// and clears what it overwrites. Pure: the same step gives the same text.
std::string live_frame(const experiment::RunState& state, const experiment::StepView& step,
                       const LiveLayout& layout);

/// The robot of the paper steps 10 times a second (`--live-rate real`).
inline constexpr double kRealStepsPerS = 10.0;

/// Reads `--live-rate`'s value: a positive, finite number of steps per second, or "real" (kRealStepsPerS).
/// Returns "" and sets `steps_per_s`, or the reason it is refused.
std::string parse_live_rate(const std::string& text, double& steps_per_s);

/// When step number `steps_done` (counted from 0 at `start`) may run at `steps_per_s` steps a second:
/// start + steps_done / steps_per_s. Pure; LiveView sleeps until it.
std::chrono::steady_clock::time_point live_step_due(std::chrono::steady_clock::time_point start,
                                                    long long steps_done, double steps_per_s);

/// Draws frames to a terminal at most `max_per_s` times a second (by wall clock): an observer of the step.
/// With a pace (`steps_per_s` > 0) it also holds the run to that many steps a second, by sleeping in
/// on_step; 0 (the default) lets the run go as fast as it can.
class LiveView final : public experiment::Observer {
 public:
  /// Draws to `out` (a terminal); the layout's scale is fitted to the terminal's size when it has one.
  LiveView(std::FILE* out, const experiment::Config& config, double max_per_s = 15.0,
           double steps_per_s = 0.0);
  /// Restores the colours and the cursor below the last frame.
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  void on_step(const experiment::RunState& state, const experiment::StepView& step) override;

  /// Redraws so far.
  long long frames_drawn() const { return frames_; }
  /// The pace it holds the run to, steps per second (0: none).
  double steps_per_s() const { return steps_per_s_; }

 private:
  std::FILE* out_;
  LiveLayout layout_;
  bool layout_known_ = false;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point next_{};
  long long frames_ = 0;
  bool started_ = false;
  double steps_per_s_ = 0.0;
  long long steps_seen_ = 0;
  std::chrono::steady_clock::time_point paced_from_{};
};

}  // namespace autotelic::view
