#include "autotelic/learn/signals/visual_centroid.hpp"

#include <algorithm>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

class VisualCentroid final : public Signal {
 public:
  explicit VisualCentroid(const CentroidParams& params)
      : route_(params, 0.0f, Weighting::kCount, CentroidRule::kExternal) {}

  void reset() override { route_.reset(); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    AUTOTELIC_ASSERT(map.size() == in.s.size());
    std::copy(in.s.begin(), in.s.end(), map.begin());  // step 2: the image is the map
    return route_.follow(map);
  }

  std::string_view name() const override { return "visual-centroid"; }
  MapInfo map_info() const override { return {MapKind::kImage, 0.0}; }
  void save(core::ByteWriter& out) const override { route_.save(out); }
  std::string restore(core::ByteReader& in) override { return route_.restore(in); }

 private:
  CentroidRoute route_;
};

}  // namespace

std::unique_ptr<Signal> make_visual_centroid(const CentroidParams& params) {
  return std::make_unique<VisualCentroid>(params);
}

}  // namespace autotelic::learn
