#pragma once
// The hand-coded tracker the paper compares against (it scored 0.92): turn toward the visual centroid with a
// speed chosen from its offset; when nothing is seen, turn toward the side where the decoy was last seen.

#include "autotelic/core/image.hpp"
#include "autotelic/run/config.hpp"

namespace autotelic::run {

struct TrackerState {
  bool last_seen_left = true;  ///< side of the image where the decoy was last seen
};

/// The motor level (0 fast left .. 8 fast right) for camera image `s`.
int tracker_level(const TrackerParams& params, TrackerState& state, const core::Image& s);

}  // namespace autotelic::run
