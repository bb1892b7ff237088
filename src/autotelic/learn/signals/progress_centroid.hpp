#pragma once
// "progress-centroid" (docs/how-to/signals.md; the map route): learning progress per pixel after Oudeyer,
// Kaplan & Hafner (2007). Each pixel keeps its last (theta + window) squared errors (S_t - P_(t-1))^2; the
// cells whose progress exceeds signal.progress_threshold form the map, and the paper's centroid rule turns
// it into r and tau as for error-centroid. No cell counts until the histories are full; a pixel whose error
// is high but not falling (a flicker) shows no progress.

#include <memory>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/progress.hpp"

namespace autotelic::learn {

/// The per-pixel progress map's constants. Defaults from docs/beyond.md.
struct ProgressCentroidParams {
  ProgressWindow window;    ///< window 10, theta 20
  double threshold = 0.02;  ///< a cell counts when its progress exceeds this
};

/// progress-centroid's config keys (`signal.progress_*`).
template <class V>
void visit_keys(ProgressCentroidParams& p, core::Keys<V>& v) {
  v.key("signal.progress_window", p.window.window,
        "progress-centroid: how far back the older stretch of a pixel's errors starts (steps)",
        core::closed(1, 1000));
  v.key("signal.progress_theta", p.window.theta, "progress-centroid: how many errors each stretch averages",
        core::closed(1, 1000));
  v.key("signal.progress_threshold", p.threshold,
        "progress-centroid: a cell counts when its progress (fall in squared error) exceeds this",
        core::closed(0, 1));
}

std::unique_ptr<Signal> make_progress_centroid(const CentroidParams& centroid,
                                               const ProgressCentroidParams& params);

}  // namespace autotelic::learn
