#pragma once
// "learning-progress" (docs/how-to/signals.md; the scalar route): Intelligent Adaptive Curiosity (Oudeyer,
// Kaplan & Hafner 2007). The step's squared error e_t = sum (S_t - P_(t-1))^2 is filed in the region of
// the transition that produced it: by default the motor level of M_(t-1) (9) times where the visual
// centroid of S_(t-1) lay (none, left, centre or right third of the view), 36 regions; or one region
// ("global"). interest_t = the progress of the region just filed into (0 until it holds window + theta
// errors); reinforcement comparison turns it into r, the boredom rule gives tau.

#include <memory>
#include <span>
#include <string>

#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/progress.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// How learning-progress splits its transitions into regions (`signal.lp_regions`).
enum class LpRegions {
  kMotorView,  ///< "motor-view": 9 motor levels x 4 thirds of the view of S_(t-1)
  kGlobal,     ///< "global": one region
};
inline constexpr core::Named<LpRegions> kLpRegionNames[] = {{LpRegions::kMotorView, "motor-view"},
                                                            {LpRegions::kGlobal, "global"}};
constexpr std::span<const core::Named<LpRegions>> choices(LpRegions) { return kLpRegionNames; }

/// The regions' constants. Defaults from docs/beyond.md.
struct LearningProgressParams {
  ProgressWindow window;                      ///< window 10, theta 20
  LpRegions regions = LpRegions::kMotorView;  ///< motor level x third of the view, or one region
};

/// learning-progress's config keys (`signal.lp_*`).
template <class V>
void visit_keys(LearningProgressParams& p, core::Keys<V>& v) {
  v.key("signal.lp_window", p.window.window,
        "learning-progress: how far back the older stretch of a region's errors starts (steps)",
        core::closed(1, 1000));
  v.key("signal.lp_theta", p.window.theta, "learning-progress: how many errors each stretch averages",
        core::closed(1, 1000));
  v.key("signal.lp_regions", p.regions,
        "learning-progress regions: " + core::names_of(choices(p.regions)) +
            " (motor level x third of the view where S_(t-1)'s visual centroid lay, or one)");
}

/// Regions of the view by the visual centroid of an image (pixels above 0): 0 none, 1 left, 2 centre,
/// 3 right third of the columns (column < width / 3 is left, < 2 width / 3 centre).
int view_third(std::span<const float> image, int width);

std::unique_ptr<Signal> make_learning_progress(const CentroidParams& centroid,
                                               const LearningProgressParams& params,
                                               const ComparisonParams& comparison);

}  // namespace autotelic::learn
