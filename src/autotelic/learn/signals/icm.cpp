#include "autotelic/learn/signals/icm.hpp"

#include <string>

#include "autotelic/core/rng.hpp"

namespace autotelic::learn {
namespace {

class IcmSignal final : public Signal {
 public:
  IcmSignal(const CentroidParams& centroid, const IcmSignalParams& params, const ComparisonParams& comparison,
            std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        net_(make(params.net, seed)) {}

  void reset() override {}  // the networks and the baseline span legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // Step 3: how badly the forward model foresaw phi(S_t) from phi(S_(t-1)) and the level taken, against
    // the baseline; then the three networks learn the transition.
    const IcmLosses losses = icm_observe(net_, in.s_prev, in.level_prev, in.s);
    return route_.follow(losses.forward, map);
  }

  std::string_view name() const override { return "icm"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    save_icm(net_, out);
  }
  std::string restore(core::ByteReader& in) override {
    ScalarRoute route = route_;  // both or neither
    if (std::string e = route.restore(in); !e.empty()) return e;
    if (std::string e = restore_icm(net_, in); !e.empty()) return e;
    route_ = route;
    return "";
  }

 private:
  static IcmNet make(const IcmParams& params, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kIcm);
    return make_icm(params, init);
  }

  ScalarRoute route_;
  float threshold_;
  IcmNet net_;
};

}  // namespace

std::unique_ptr<Signal> make_icm_signal(const CentroidParams& centroid, const IcmSignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<IcmSignal>(centroid, params, comparison, seed);
}

}  // namespace autotelic::learn
