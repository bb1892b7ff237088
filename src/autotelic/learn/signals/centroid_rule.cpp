#include "autotelic/learn/signals/centroid_rule.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

// The map's weighted centroid; `weight` maps a cell's value to its weight.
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

// The centroid of the cells above `threshold`, each weighing 1. The sums are of whole numbers, exact in a
// double, so counting in integers gives the same bits as centroid_of's double sums, and the loop vectorises.
Centroid count_centroid(std::span<const float> map, int width, float threshold, long long& cells) {
  const int height = static_cast<int>(map.size()) / width;
  long long count = 0, sum_col = 0, sum_row = 0;
  for (int row = 0; row < height; ++row) {
    const float* cells = map.data() + static_cast<std::size_t>(row) * width;
    int row_count = 0, row_cols = 0;
    for (int col = 0; col < width; ++col) {
      const int hit = cells[col] > threshold ? 1 : 0;
      row_count += hit;
      row_cols += hit * col;
    }
    count += row_count;
    sum_col += row_cols;
    sum_row += static_cast<long long>(row_count) * row;
  }
  cells = count;
  if (count == 0) return {};
  const double sum_w = static_cast<double>(count);
  return {true, static_cast<double>(sum_col) / sum_w, static_cast<double>(sum_row) / sum_w};
}

double squared_distance_from_center(const CentroidParams& params, const Centroid& c) {
  const double dc = c.col - params.center_col;
  const double dr = c.row - params.center_row;
  return dc * dc + dr * dr;
}

}  // namespace

Centroid bearing_centroid(const CentroidParams& params, std::span<const float> map, float threshold,
                          bool magnitude, long long& cells) {
  AUTOTELIC_ASSERT(params.cell_bearing_rad.size() == map.size() && params.cell_weight.size() == map.size());
  double sum_w = 0.0, sum_sin = 0.0, sum_cos = 0.0;
  long long count = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (!(map[i] > threshold)) continue;
    const double bearing = params.cell_bearing_rad[i];
    if (std::isnan(bearing)) continue;  // a bank without bearings has no say in where
    ++count;
    const double w = static_cast<double>(params.cell_weight[i]) * (magnitude ? map[i] : 1.0);
    if (w == 0.0) continue;
    sum_w += w;
    sum_sin += w * std::sin(bearing);
    sum_cos += w * std::cos(bearing);
  }
  cells = count;
  if (sum_w == 0.0) return {};
  // A circular mean: cells at -170 and +170 degrees lie behind the robot, not ahead of it.
  const double mean = std::atan2(sum_sin, sum_cos);
  return {true, params.center_col - mean / params.column_rad, params.center_row};
}

Centroid weighted_centroid(std::span<const float> weights, int width, int height) {
  AUTOTELIC_ASSERT(weights.size() == static_cast<std::size_t>(width) * height);
  (void)height;
  return centroid_of(weights, width, [](float v) { return static_cast<double>(v); });
}

double distance_from_center(const CentroidParams& params, const Centroid& c) {
  return std::sqrt(squared_distance_from_center(params, c));
}

int centroid_reinforcement(const CentroidParams& params, bool had_previous, const Centroid& prev,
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

double centroid_temperature(const CentroidParams& params, bool had_previous, const Centroid& prev,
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

void CentroidRoute::reset() {
  had_previous_ = false;
  prev_ = {};
}

Feedback CentroidRoute::follow(std::span<const float> whole) {
  const float threshold = threshold_;
  long long cells = 0;  // above the threshold: the map route's interest (BEYOND.md)
  Centroid now;
  if (params_.fusion == Fusion::kBearing) {
    now = bearing_centroid(params_, whole, threshold, weighting_ == Weighting::kMagnitude, cells);
  } else {
    // The paper's rule on the camera bank (all of P with the camera alone).
    const std::span<const float> map =
        whole.subspan(static_cast<std::size_t>(params_.camera_offset),
                      static_cast<std::size_t>(params_.width) * params_.height);
    now = weighting_ == Weighting::kCount ? count_centroid(map, params_.width, threshold, cells)
                                          : centroid_of(map, params_.width, [threshold, &cells](float v) {
                                              if (!(v > threshold)) return 0.0;
                                              ++cells;
                                              return static_cast<double>(v);
                                            });
  }
  Feedback fb;
  fb.centroid = now;
  fb.interest = static_cast<double>(cells);
  if (rule_ == CentroidRule::kInternal) {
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

void CentroidRoute::save(core::ByteWriter& out) const {
  out.put<std::uint8_t>(had_previous_ ? 1 : 0);
  out.put<std::uint8_t>(prev_.present ? 1 : 0);
  out.put<double>(prev_.col);
  out.put<double>(prev_.row);
}

std::string CentroidRoute::restore(core::ByteReader& in) {
  std::uint8_t had = 0, present = 0;
  double col = 0.0, row = 0.0;
  if (!in.get(had) || !in.get(present) || !in.get(col) || !in.get(row)) return "truncated centroid state";
  if (had > 1 || present > 1 || !std::isfinite(col) || !std::isfinite(row)) return "bad centroid state";
  had_previous_ = had == 1;
  prev_ = {present == 1, col, row};
  return "";
}

}  // namespace autotelic::learn
