#pragma once
// The paper's map route from a map to r and tau (docs/model.md, Reinforcement): weigh the map's cells, take
// their centroid, and compare it with the previous step's. Every centroid signal (error-centroid,
// error-magnitude-centroid, visual-centroid, progress-centroid) is this rule over its own map.

#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::learn {

/// Which cells the map route's centroid is taken over (`signal.fusion`, docs/how-to/senses.md).
enum class Fusion {
  kCamera,   ///< "camera": the paper's 2-D centroid on the camera bank alone
  kBearing,  ///< "bearing": the weighted mean bearing of the cells above threshold in every predicted bank
};
inline constexpr core::Named<Fusion> kFusionNames[] = {{Fusion::kCamera, "camera"},
                                                       {Fusion::kBearing, "bearing"}};
constexpr std::span<const core::Named<Fusion>> choices(Fusion) { return kFusionNames; }

/// Constants of the centroid rules. Defaults from docs/model.md; the grid's size and centre follow the
/// camera.
struct CentroidParams {
  int width = 40;
  int height = 10;
  double error_threshold = 0.2;  ///< a cell counts when S_t - P_(t-1) exceeds this ("significantly greater");
                                 ///< the model's (docs/model.md) 0.3 lost the decoy too early
                                 ///(docs/reproduction.md)
  double center_col = 19.5;      ///< the map centre
  double center_row = 4.5;
  double stay_put_cells = 0.5;  ///< the centroid "stayed put" when it moved less than this
  double centred_cells = 1.0;   ///< ... and is "not centred" when farther than this from the centre
  // Several banks (derived from the senses, not keys): P is more than the camera image.
  Fusion fusion = Fusion::kCamera;            ///< `signal.fusion`
  int cells = 400;                            ///< cells of P (a map's size)
  int camera_offset = 0;                      ///< the camera bank's first cell in P (fusion "camera")
  double column_rad = 0.0523598775598298873;  ///< one camera column's angle (fov / width): a fused
                                              ///< bearing's unit, so that the paper's cell rules apply to it
  std::vector<double> cell_bearing_rad;       ///< fusion "bearing": per cell of P its bearing (NaN: none)
  std::vector<float> cell_weight;             ///< fusion "bearing": per cell of P its bank's weight
  /// fusion "bearing", made by set_fusion_cells: the cells' distinct (bearing, weight) pairs ("slots": a
  /// camera column's ten cells share one), each one's weight x sine and weight x cosine of its bearing, and
  /// per cell of P its slot (the last slot, of weight 0, for a cell without a bearing).
  std::vector<double> slot_wsin, slot_wcos, slot_weight;
  std::vector<int> cell_slot;
};

/// The map route's config keys (`signal.fusion`, `signal.error_threshold`, `signal.stay_put_cells`,
/// `signal.centred_cells`).
template <class V>
void visit_keys(CentroidParams& cp, core::Keys<V>& v) {
  v.key("signal.fusion", cp.fusion,
        "the map route over several banks: " + core::names_of(choices(cp.fusion)) +
            " (camera: the paper's 2-D centroid on the camera bank; bearing: the weighted mean bearing of "
            "the cells above threshold in every predicted bank)");
  v.key("signal.error_threshold", cp.error_threshold, "a cell counts when S_t - P_(t-1) exceeds this",
        core::closed(0, 1));
  v.key("signal.stay_put_cells", cp.stay_put_cells, "centroid moved less than this: it stayed put (cells)",
        core::closed(0, 1024));
  v.key("signal.centred_cells", cp.centred_cells, "centroid within this of the centre: centred (cells)",
        core::closed(0, 1024));
}

/// The centroid of `weights` (width x height, non-negative); absent when all are zero.
Centroid weighted_centroid(std::span<const float> weights, int width, int height);

/// Makes the slots of the bearing fusion from cell_bearing_rad and cell_weight.
void set_fusion_cells(CentroidParams& params);

/// The fused bearing centroid (docs/beyond.md): the weighted circular mean of the bearings of the cells of
/// `map` (P's layout) above `threshold`, each weighing its bank's weight (times its value, kMagnitude), as
/// a Centroid in camera columns from the centre; `cells` gets how many with a bearing counted.
/// `slot_sums` (params.slot_weight.size() zeros) is scratch, left zero again. Never allocates.
Centroid bearing_centroid(const CentroidParams& params, std::span<const float> map, float threshold,
                          bool magnitude, long long& cells, std::span<double> slot_sums);
/// The same with its own scratch (it allocates: for tests and one-off calls).
Centroid bearing_centroid(const CentroidParams& params, std::span<const float> map, float threshold,
                          bool magnitude, long long& cells);

/// Euclidean distance of a centroid from the map centre, in cells.
double distance_from_center(const CentroidParams& params, const Centroid& c);

/// The paper's r rule: -1 without a centroid now; +1 when there was none before and is one now; else +1
/// closer to the centre, -1 farther, 0 equal. `had_previous` false (first map of a leg) gives 0.
int centroid_reinforcement(const CentroidParams& params, bool had_previous, const Centroid& prev,
                           const Centroid& now);

/// The paper's tau rule: 100 without a centroid now; 50 when it stayed put and is not centred; else 0.
double centroid_temperature(const CentroidParams& params, bool had_previous, const Centroid& prev,
                            const Centroid& now);

/// What a cell of the map weighs in the centroid: 1 when it exceeds the threshold ("significantly
/// greater", the paper's binary weighting), or its own value then ("weighting a value by the magnitude").
enum class Weighting { kCount, kMagnitude };

/// Whose rule turns two centroids into r and tau: the internal rule of experiment 2, or experiment 1's
/// external rule (no learning unless this map and the previous one both have a centroid, tau fixed at 0).
enum class CentroidRule { kInternal, kExternal };

/// The shared map route: a map in, r and tau out, remembering the previous centroid of the leg.
class CentroidRoute {
 public:
  /// `threshold` is compared in float: a cell holding exactly float(threshold) does not count.
  CentroidRoute(const CentroidParams& params, float threshold, Weighting weighting, CentroidRule rule)
      : params_(params),
        threshold_(threshold),
        weighting_(weighting),
        rule_(rule),
        slot_sums_(params.slot_weight.size(), 0.0) {}

  /// Forgets the previous centroid (a leg start).
  void reset();
  /// Step 3 on this step's map (width x height): its centroid against the previous one.
  Feedback follow(std::span<const float> map);
  /// The previous centroid and whether there is one, for checkpoints.
  void save(core::ByteWriter& out) const;
  std::string restore(core::ByteReader& in);

  const CentroidParams& params() const { return params_; }
  float threshold() const { return threshold_; }

 private:
  CentroidParams params_;
  float threshold_;
  Weighting weighting_;
  CentroidRule rule_;
  bool had_previous_ = false;
  Centroid prev_;
  std::vector<double> slot_sums_;  ///< the bearing fusion's scratch
};

}  // namespace autotelic::learn
