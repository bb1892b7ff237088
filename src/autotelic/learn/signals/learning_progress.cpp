#include "autotelic/learn/signals/learning_progress.hpp"

#include <vector>

#include "autotelic/learn/signals/prediction_error.hpp"

namespace autotelic::learn {
namespace {

constexpr int kLevels = 9;  // motor levels 0..8
constexpr int kThirds = 4;  // none, left, centre, right

class LearningProgress final : public Signal {
 public:
  LearningProgress(const CentroidParams& centroid, const LearningProgressParams& params,
                   const ComparisonParams& comparison)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        width_(centroid.width),
        global_(params.regions == LpRegions::kGlobal) {
    regions_.assign(global_ ? 1 : kLevels * kThirds, ProgressHistories(params.window, 1));
  }

  void reset() override {}  // regions and the baseline span legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // The transition M_(t-1) from S_(t-1) produced S_t: its error goes to that region.
    const int region = global_ ? 0 : in.level_prev * kThirds + view_third(in.s_prev, width_);
    AUTOTELIC_ASSERT(region >= 0 && region < static_cast<int>(regions_.size()));
    ProgressHistories& h = regions_[region];
    const float e = static_cast<float>(squared_error(in.s, in.p_prev));
    h.push(std::span<const float>(&e, 1));
    // Step 3: the region's progress (0 until full) against the baseline.
    return route_.follow(h.progress(0), map);
  }

  std::string_view name() const override { return "learning-progress"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    for (const ProgressHistories& h : regions_) h.save(out);
  }
  std::string restore(core::ByteReader& in) override {
    if (std::string e = route_.restore(in); !e.empty()) return e;
    for (ProgressHistories& h : regions_) {
      if (std::string e = h.restore(in); !e.empty()) return e;
    }
    return "";
  }

 private:
  ScalarRoute route_;
  float threshold_;
  int width_;
  bool global_;
  std::vector<ProgressHistories> regions_;
};

}  // namespace

int view_third(std::span<const float> image, int width) {
  long long count = 0, sum_col = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    if (!(image[i] > 0.0f)) continue;
    ++count;
    sum_col += static_cast<long long>(i % static_cast<std::size_t>(width));
  }
  if (count == 0) return 0;
  // col = sum_col / count < width / 3, compared in integers: 3 sum_col < width count.
  if (3 * sum_col < width * count) return 1;
  if (3 * sum_col < 2 * width * count) return 2;
  return 3;
}

std::unique_ptr<Signal> make_learning_progress(const CentroidParams& centroid,
                                               const LearningProgressParams& params,
                                               const ComparisonParams& comparison) {
  return std::make_unique<LearningProgress>(centroid, params, comparison);
}

}  // namespace autotelic::learn
