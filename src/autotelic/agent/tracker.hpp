#pragma once
// The hand-coded tracker the paper compares against (it scored 0.92): turn toward the visual centroid with a
// speed chosen from its offset; when nothing is seen, turn toward the side where the decoy was last seen.

#include "autotelic/agent/controller.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/core/keys.hpp"

namespace autotelic::agent {

/// The tracker's constants (ours: the paper gives none).
struct TrackerParams {
  double gain = 1.0;      ///< motor levels per cell of centroid offset from the image centre
  int search_levels = 4;  ///< levels from stop used to turn toward where the decoy was last seen
};

/// The hand-coded tracker's config keys (`tracker.*`).
template <class V>
void visit_keys(TrackerParams& t, core::Keys<V>& v) {
  v.key("tracker.gain", t.gain, "hand-coded tracker: motor levels per cell of centroid offset",
        core::open_low(0, 100));
  v.key("tracker.search_levels", t.search_levels, "hand-coded tracker: levels from stop when searching",
        core::closed(0, 4));
}

struct TrackerState {
  bool last_seen_left = true;  ///< side of the image where the decoy was last seen
};

/// The motor level (0 fast left .. 8 fast right) for camera image `s`.
int tracker_level(const TrackerParams& params, TrackerState& state, const core::Image& s);

/// The tracker as a controller.
class TrackerController final : public Controller {
 public:
  explicit TrackerController(const TrackerParams& p) : params_(p) {}
  void begin_leg() override {}
  int decide(const Percept& in, StepInfo&) override { return tracker_level(params_, state_, in.image); }
  void save(core::ByteWriter& out) const override;
  std::string restore(core::ByteReader& in) override;

 private:
  TrackerParams params_;
  TrackerState state_;
};

}  // namespace autotelic::agent
