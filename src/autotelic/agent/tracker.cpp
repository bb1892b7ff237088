#include "autotelic/agent/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {

int tracker_level(const TrackerParams& p, TrackerState& state, const core::Image& s) {
  double mass = 0.0, col_sum = 0.0;
  for (int row = 0; row < s.height; ++row) {
    for (int col = 0; col < s.width; ++col) {
      const double v = s.at(col, row);
      mass += v;
      col_sum += v * col;
    }
  }
  if (mass <= 0.0) {
    return state.last_seen_left ? sim::kStopLevel - p.search_levels : sim::kStopLevel + p.search_levels;
  }
  // Offset in cells, right positive; a centroid right of centre needs a right turn, a level above 4.
  const double offset = col_sum / mass - 0.5 * (s.width - 1);
  state.last_seen_left = offset < 0.0;
  const int level = sim::kStopLevel + static_cast<int>(std::lround(p.gain * offset));
  return std::clamp(level, 0, sim::kMotorBits);
}

}  // namespace autotelic::agent

namespace autotelic::agent {

void TrackerController::save(core::ByteWriter& out) const {
  out.put<std::uint8_t>(state_.last_seen_left ? 1 : 0);
}

std::string TrackerController::restore(core::ByteReader& in) {
  std::uint8_t left = 0;
  if (!in.get(left) || left > 1) return "bad tracker state";
  state_.last_seen_left = left == 1;
  return "";
}

}  // namespace autotelic::agent
