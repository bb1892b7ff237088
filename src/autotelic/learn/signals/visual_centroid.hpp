#pragma once
// Experiment 1's external signal (docs/model.md, External reinforcement): the map is the camera image S_t
// itself, a pixel above 0 weighs 1; r is 0 unless this image and the previous one both have a centroid, tau
// is 0. P_(t-1) is not read.

#include <memory>

#include "autotelic/learn/signals/centroid_rule.hpp"

namespace autotelic::learn {

/// "visual-centroid".
std::unique_ptr<Signal> make_visual_centroid(const CentroidParams& params);

}  // namespace autotelic::learn
