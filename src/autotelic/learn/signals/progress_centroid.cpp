#include "autotelic/learn/signals/progress_centroid.hpp"

#include <vector>

namespace autotelic::learn {
namespace {

class ProgressCentroid final : public Signal {
 public:
  ProgressCentroid(const CentroidParams& centroid, const ProgressCentroidParams& params)
      : route_(centroid, static_cast<float>(params.threshold), Weighting::kCount, CentroidRule::kInternal),
        histories_(params.window, centroid.cells),
        squared_(static_cast<std::size_t>(centroid.cells)) {}

  // A leg start forgets the previous centroid; the pixels' histories span legs (learning goes on).
  void reset() override { route_.reset(); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    const std::size_t n = squared_.size();
    AUTOTELIC_ASSERT(in.s.size() == n && in.p_prev.size() == n && map.size() == n);
    // Step 2: each pixel files its squared error (S_t - P_(t-1))^2; its progress is the map.
    for (std::size_t i = 0; i < n; ++i) {
      const float e = in.s[i] - in.p_prev[i];
      squared_[i] = e * e;
    }
    histories_.push(squared_, map);
    // Step 3: the paper's centroid rule over the cells whose progress exceeds the threshold.
    return route_.follow(map);
  }

  std::string_view name() const override { return "progress-centroid"; }
  MapInfo map_info() const override { return {MapKind::kProgress, route_.threshold()}; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    histories_.save(out);
  }
  std::string restore(core::ByteReader& in) override {
    if (std::string e = route_.restore(in); !e.empty()) return e;
    return histories_.restore(in);
  }

 private:
  CentroidRoute route_;
  ProgressHistories histories_;
  std::vector<float> squared_;
};

}  // namespace

std::unique_ptr<Signal> make_progress_centroid(const CentroidParams& centroid,
                                               const ProgressCentroidParams& params) {
  return std::make_unique<ProgressCentroid>(centroid, params);
}

}  // namespace autotelic::learn
