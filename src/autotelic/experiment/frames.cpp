#include "autotelic/experiment/frames.hpp"

#include <algorithm>

#include "autotelic/experiment/step.hpp"

namespace autotelic::experiment {

FrameKeeper::FrameKeeper(int count, int width, int height) : frames_(count, core::Image(width, height)) {}

void FrameKeeper::on_step(const RunState& state, const StepView& view) {
  const long long k = state.steps_done - 1;  // the step being observed (steps_done counts it)
  if (k >= static_cast<long long>(frames_.size())) return;
  const std::vector<float>& s = view.world->frame.image.data;
  std::copy(s.begin(), s.end(), frames_[k].data.begin());
}

}  // namespace autotelic::experiment
