#include "autotelic/learn/signals/drives.hpp"

#include <cmath>
#include <cstdint>

namespace autotelic::learn {
namespace {

class DrivesSignal final : public Signal {
 public:
  DrivesSignal(const CentroidParams& centroid, const DrivesSignalParams& params,
               const ComparisonParams& comparison)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        level_(params.reward == DrivesReward::kLevel) {}

  void reset() override { has_previous_ = false; }  // W_(t-1) belongs to the leg; the baseline spans legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    const bool first = !has_previous_;
    const double change = first ? 0.0 : in.wellbeing - wellbeing_prev_;
    has_previous_ = true;
    wellbeing_prev_ = in.wellbeing;
    // step 3: the level, or the change since the previous step seen (none at a leg's first: no r)
    if (level_) return route_.follow(in.wellbeing, map);
    return first ? route_.hold(0.0, map) : route_.follow(change, map);
  }

  std::string_view name() const override { return "drives"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    out.put<std::uint8_t>(has_previous_ ? 1 : 0);
    out.put(wellbeing_prev_);
  }
  std::string restore(core::ByteReader& in) override {
    if (std::string e = route_.restore(in); !e.empty()) return e;
    std::uint8_t has = 0;
    double w = 0.0;
    if (!in.get(has) || !in.get(w)) return "truncated drives state";
    if (has > 1 || !std::isfinite(w)) return "bad drives state";
    has_previous_ = has == 1;
    wellbeing_prev_ = w;
    return "";
  }

 private:
  ScalarRoute route_;
  float threshold_;  ///< the boredom rule's: a cell of E_t above it is left to learn
  bool level_;
  bool has_previous_ = false;    ///< a step was seen since the leg started
  double wellbeing_prev_ = 0.0;  ///< W of that step
};

}  // namespace

std::unique_ptr<Signal> make_drives_signal(const CentroidParams& centroid, const DrivesSignalParams& params,
                                           const ComparisonParams& comparison) {
  return std::make_unique<DrivesSignal>(centroid, params, comparison);
}

}  // namespace autotelic::learn
