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

void set_fusion_cells(CentroidParams& p) {
  p.slot_wsin.clear();
  p.slot_wcos.clear();
  p.slot_weight.clear();
  p.cell_slot.assign(p.cell_bearing_rad.size(), 0);
  std::vector<double> slot_bearing;
  for (std::size_t i = 0; i < p.cell_bearing_rad.size(); ++i) {
    const double bearing = p.cell_bearing_rad[i];
    if (std::isnan(bearing)) continue;  // the slot of no bearing, below
    const double weight = p.cell_weight[i];
    std::size_t s = 0;
    while (s < slot_bearing.size() && !(slot_bearing[s] == bearing && p.slot_weight[s] == weight)) ++s;
    if (s == slot_bearing.size()) {
      slot_bearing.push_back(bearing);
      p.slot_weight.push_back(weight);
      p.slot_wsin.push_back(weight == 0.0 ? 0.0 : weight * std::sin(bearing));
      p.slot_wcos.push_back(weight == 0.0 ? 0.0 : weight * std::cos(bearing));
    }
    p.cell_slot[i] = static_cast<int>(s);
  }
  // The cells without a bearing: one last slot of weight 0.
  const int none = static_cast<int>(p.slot_weight.size());
  for (std::size_t i = 0; i < p.cell_bearing_rad.size(); ++i) {
    if (std::isnan(p.cell_bearing_rad[i])) p.cell_slot[i] = none;
  }
  p.slot_weight.push_back(0.0);
  p.slot_wsin.push_back(0.0);
  p.slot_wcos.push_back(0.0);
}

Centroid bearing_centroid(const CentroidParams& params, std::span<const float> map, float threshold,
                          bool magnitude, long long& cells) {
  std::vector<double> slot_sums(params.slot_weight.size(), 0.0);
  return bearing_centroid(params, map, threshold, magnitude, cells, slot_sums);
}

Centroid bearing_centroid(const CentroidParams& params, std::span<const float> map, float threshold,
                          bool magnitude, long long& cells, std::span<double> slot_sums) {
  AUTOTELIC_ASSERT(params.cell_slot.size() == map.size() && slot_sums.size() == params.slot_weight.size());
  // Each cell above the threshold adds 1 (or its value) to its slot, without a branch; then the slots'
  // weighted sines and cosines are summed in slot order.
  const int* slot = params.cell_slot.data();
  for (std::size_t i = 0; i < map.size(); ++i) {
    const bool hit = map[i] > threshold;
    slot_sums[static_cast<std::size_t>(slot[i])] +=
        hit ? (magnitude ? static_cast<double>(map[i]) : 1.0) : 0.0;
  }
  double sum_w = 0.0, sum_sin = 0.0, sum_cos = 0.0;
  long long count = 0;
  const std::size_t none = slot_sums.size() - 1;
  for (std::size_t s = 0; s < slot_sums.size(); ++s) {
    const double v = slot_sums[s];
    slot_sums[s] = 0.0;
    if (v == 0.0 || s == none) continue;
    if (!magnitude) count += static_cast<long long>(v);  // a whole number of cells
    sum_w += params.slot_weight[s] * v;
    sum_sin += params.slot_wsin[s] * v;
    sum_cos += params.slot_wcos[s] * v;
  }
  if (magnitude) {
    for (std::size_t i = 0; i < map.size(); ++i)
      count += (map[i] > threshold && slot[i] != static_cast<int>(none)) ? 1 : 0;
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
  long long cells = 0;  // above the threshold: the map route's interest (docs/beyond.md)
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
