#include "autotelic/learn/signals/external_score.hpp"

namespace autotelic::learn {
namespace {

class ExternalScore final : public Signal {
 public:
  ExternalScore(const CentroidParams& centroid, const ComparisonParams& params)
      : route_(params, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)) {}

  void reset() override {}  // the baseline spans legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);                               // step 2: E_t, for the boredom tau and the pictures
    return route_.follow(in.external_score, map);     // step 3: the score against the baseline
  }

  std::string_view name() const override { return "external-score"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override { route_.save(out); }
  std::string restore(core::ByteReader& in) override { return route_.restore(in); }

 private:
  ScalarRoute route_;
  float threshold_;
};

}  // namespace

std::unique_ptr<Signal> make_external_score(const CentroidParams& centroid, const ComparisonParams& params) {
  return std::make_unique<ExternalScore>(centroid, params);
}

}  // namespace autotelic::learn
