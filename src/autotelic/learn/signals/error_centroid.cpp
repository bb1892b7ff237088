#include "autotelic/learn/signals/error_centroid.hpp"

#include <cstddef>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

class ErrorCentroid final : public Signal {
 public:
  ErrorCentroid(const CentroidParams& params, Weighting weighting)
      : route_(params, static_cast<float>(params.error_threshold), weighting, CentroidRule::kInternal),
        name_(weighting == Weighting::kCount ? "error-centroid" : "error-magnitude-centroid") {}

  void reset() override { route_.reset(); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    // Step 2: E_t = S_t - P_(t-1) (docs/model.md, Reinforcement); step 3: its centroid against the last one.
    error_map(in, map);
    return route_.follow(map);
  }

  std::string_view name() const override { return name_; }
  MapInfo map_info() const override { return {MapKind::kError, route_.threshold()}; }
  void save(core::ByteWriter& out) const override { route_.save(out); }
  std::string restore(core::ByteReader& in) override { return route_.restore(in); }

 private:
  CentroidRoute route_;
  std::string_view name_;
};

}  // namespace

std::unique_ptr<Signal> make_error_centroid(const CentroidParams& params, Weighting weighting) {
  return std::make_unique<ErrorCentroid>(params, weighting);
}

}  // namespace autotelic::learn
