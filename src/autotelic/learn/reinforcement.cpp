#include "autotelic/learn/reinforcement.hpp"

#include <array>
#include <cmath>
#include <cstddef>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

// What a cell of the map weighs in the centroid: 1 when it exceeds the threshold ("significantly
// greater", the paper's binary weighting), or its own value then (the paper's "weighting a value by the
// magnitude of the error").
enum class Weighting { kCount, kMagnitude };

// Whose rule turns two centroids into r and tau: the internal error-centroid rule of experiment 2, or
// experiment 1's external rule (no learning while out of view, tau fixed at 0).
enum class Rule { kInternal, kExternal };

// The map's weighted centroid; the threshold is compared in float, so a cell holding exactly
// float(threshold) does not count.
template <class Weight>
Centroid centroid_of(std::span<const float> map, int width, Weight weight) {
  double sum_w = 0.0, sum_col = 0.0, sum_row = 0.0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const double w = weight(map[i]);
    if (w == 0.0) continue;
    sum_w += w;
    sum_col += w * static_cast<double>(static_cast<int>(i) % width);
    sum_row += w * static_cast<double>(static_cast<int>(i) / width);
  }
  if (sum_w == 0.0) return {};
  return {true, sum_col / sum_w, sum_row / sum_w};
}

double squared_distance_from_center(const SignalParams& params, const Centroid& c) {
  const double dc = c.col - params.center_col;
  const double dr = c.row - params.center_row;
  return dc * dc + dr * dr;
}

class CentroidSignal final : public Signal {
 public:
  CentroidSignal(std::string_view name, const SignalParams& params, bool error_map, float threshold,
                 Weighting weighting, Rule rule)
      : name_(name),
        params_(params),
        error_map_(error_map),
        threshold_(threshold),
        weighting_(weighting),
        rule_(rule) {}

  void reset() override {
    had_previous_ = false;
    prev_ = {};
  }

  Feedback step(std::span<const float> s, std::span<const float> p_prev, std::span<float> map) override {
    const std::size_t n = static_cast<std::size_t>(params_.width) * params_.height;
    AUTOTELIC_ASSERT(s.size() == n && map.size() == n);
    // Step 2: E_t = S_t - P_(t-1) (SPEC.md, Reinforcement), or the image itself for the visual centroid.
    if (error_map_) {
      AUTOTELIC_ASSERT(p_prev.size() == n);
      for (std::size_t i = 0; i < n; ++i) map[i] = s[i] - p_prev[i];
    } else {
      for (std::size_t i = 0; i < n; ++i) map[i] = s[i];
    }
    const float threshold = threshold_;
    const Centroid now =
        weighting_ == Weighting::kCount
            ? centroid_of(map, params_.width, [threshold](float v) { return v > threshold ? 1.0 : 0.0; })
            : centroid_of(map, params_.width,
                          [threshold](float v) { return v > threshold ? static_cast<double>(v) : 0.0; });
    // Step 3: compare with the previous map's centroid.
    Feedback fb;
    fb.centroid = now;
    if (rule_ == Rule::kInternal) {
      fb.r = centroid_reinforcement(params_, had_previous_, prev_, now);
      fb.tau = centroid_temperature(params_, had_previous_, prev_, now);
    } else {
      const bool both_in_view = had_previous_ && prev_.present && now.present;
      fb.r = both_in_view ? centroid_reinforcement(params_, true, prev_, now) : 0;
      fb.tau = 0.0;
    }
    prev_ = now;
    had_previous_ = true;
    return fb;
  }

  std::string_view name() const override { return name_; }

 private:
  std::string_view name_;
  SignalParams params_;
  bool error_map_;
  float threshold_;
  Weighting weighting_;
  Rule rule_;
  bool had_previous_ = false;
  Centroid prev_;
};

constexpr std::string_view kErrorCentroid = "error-centroid";
constexpr std::string_view kErrorMagnitudeCentroid = "error-magnitude-centroid";
constexpr std::string_view kVisualCentroid = "visual-centroid";
constexpr std::array<std::string_view, 3> kSignalNames = {kErrorCentroid, kErrorMagnitudeCentroid,
                                                          kVisualCentroid};

}  // namespace

std::unique_ptr<Signal> make_signal(std::string_view name, const SignalParams& params) {
  const float threshold = static_cast<float>(params.error_threshold);
  if (name == kErrorCentroid) {
    return std::make_unique<CentroidSignal>(kErrorCentroid, params, true, threshold, Weighting::kCount,
                                            Rule::kInternal);
  }
  if (name == kErrorMagnitudeCentroid) {
    return std::make_unique<CentroidSignal>(kErrorMagnitudeCentroid, params, true, threshold,
                                            Weighting::kMagnitude, Rule::kInternal);
  }
  if (name == kVisualCentroid) {
    // Experiment 1: the mean position of the pixels above 0 (SPEC.md, External reinforcement).
    return std::make_unique<CentroidSignal>(kVisualCentroid, params, false, 0.0f, Weighting::kCount,
                                            Rule::kExternal);
  }
  return nullptr;
}

std::string signal_names() {
  std::string names;
  for (std::string_view n : kSignalNames) {
    if (!names.empty()) names += ", ";
    names += n;
  }
  return names;
}

Centroid weighted_centroid(std::span<const float> weights, int width, int height) {
  AUTOTELIC_ASSERT(weights.size() == static_cast<std::size_t>(width) * height);
  (void)height;
  return centroid_of(weights, width, [](float v) { return static_cast<double>(v); });
}

double distance_from_center(const SignalParams& params, const Centroid& c) {
  return std::sqrt(squared_distance_from_center(params, c));
}

int centroid_reinforcement(const SignalParams& params, bool had_previous, const Centroid& prev,
                           const Centroid& now) {
  if (!had_previous) return 0;  // the first map of a leg has nothing to compare with
  if (!now.present) return -1;  // perfect prediction is punished: seek novelty (the paper)
  if (!prev.present) return 1;  // an error centroid appeared (the paper's Figure 6 text)
  // Squared distances: the same order as the distances, without a rounding of the square root.
  const double before = squared_distance_from_center(params, prev);
  const double after = squared_distance_from_center(params, now);
  if (after < before) return 1;
  if (after > before) return -1;
  return 0;
}

double centroid_temperature(const SignalParams& params, bool had_previous, const Centroid& prev,
                            const Centroid& now) {
  if (!now.present) return 100.0;  // perfect prediction: explore
  if (had_previous && prev.present) {
    const double dc = now.col - prev.col;
    const double dr = now.row - prev.row;
    const double moved = std::sqrt(dc * dc + dr * dr);  // sqrt is exact-rounded everywhere, hypot is not
    if (moved < params.stay_put_cells && distance_from_center(params, now) > params.centred_cells)
      return 50.0;
  }
  return 0.0;
}

}  // namespace autotelic::learn
