#pragma once
// `--frames N`: the camera images of a run's first N steps, kept in memory by an observer of the step until
// io/frames.hpp writes them as PNGs.

#include <vector>

#include "autotelic/core/image.hpp"
#include "autotelic/experiment/observer.hpp"

namespace autotelic::experiment {

/// Keeps S_t of the run's steps 1..count (RunState::steps_done), buffers sized when it is made.
class FrameKeeper final : public Observer {
 public:
  FrameKeeper(int count, int width, int height);
  void on_step(const RunState& state, const StepView& view) override;
  /// Frame of step k + 1 (valid once that step ran in this process).
  const std::vector<core::Image>& frames() const { return frames_; }

 private:
  std::vector<core::Image> frames_;
};

}  // namespace autotelic::experiment
