#pragma once
// "progress-centroid" (docs/how-to/signals.md; the map route): learning progress per pixel after Oudeyer,
// Kaplan & Hafner (2007). Each pixel keeps its last (theta + window) squared errors (S_t - P_(t-1))^2; the
// cells whose progress exceeds signal.progress_threshold form the map, and the paper's centroid rule turns
// it into r and tau as for error-centroid. No cell counts until the histories are full; a pixel whose error
// is high but not falling (a flicker) shows no progress.

#include <memory>

#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/progress.hpp"

namespace autotelic::learn {

/// The per-pixel progress map's constants. Defaults from docs/beyond.md.
struct ProgressCentroidParams {
  ProgressWindow window;    ///< window 10, theta 20
  double threshold = 0.02;  ///< a cell counts when its progress exceeds this
};

std::unique_ptr<Signal> make_progress_centroid(const CentroidParams& centroid,
                                               const ProgressCentroidParams& params);

}  // namespace autotelic::learn
