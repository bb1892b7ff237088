#include "autotelic/learn/signals/ride.hpp"

#include <cmath>
#include <utility>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/features.hpp"

namespace autotelic::learn {
namespace {

class RideSignal final : public Signal {
 public:
  RideSignal(const CentroidParams& centroid, const IcmParams& icm, const RideSignalParams& params,
             const ComparisonParams& comparison, std::uint64_t seed)
      : RideSignal(centroid, icm, params, comparison, core::Rng(seed, core::Stream::kRide)) {}

  void reset() override {}  // the counts span the trial's legs; the networks span trials
  void begin_trial() override { clear_counts(counts_); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    icm_observe(net_, in.s_prev, in.level_prev, in.s);
    double impact = 0.0;  // ||phi_t - phi_(t-1)||, in double, in increasing feature order
    for (std::size_t i = 0; i < net_.phi.size(); ++i) {
      const double d = static_cast<double>(net_.phi[i]) - static_cast<double>(net_.phi_prev[i]);
      impact += d * d;
    }
    const std::uint32_t visits = count_visit(counts_, simhash(hash_, net_.phi));
    const double interest = std::sqrt(impact) / std::sqrt(static_cast<double>(visits));
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "ride"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    save_icm(net_, out);
    save_counts(counts_, out);
  }
  std::string restore(core::ByteReader& in) override {
    // Into copies, the counts last (their restore changes nothing when it fails): all or nothing.
    ScalarRoute route = route_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    IcmNet net = net_;
    if (std::string e = restore_icm(net, in); !e.empty()) return e;
    if (std::string e = restore_counts(counts_, in); !e.empty()) return e;
    route_ = route;
    net_ = std::move(net);
    return "";
  }

 private:
  // `init` draws the networks, then the projection.
  RideSignal(const CentroidParams& centroid, const IcmParams& icm, const RideSignalParams& params,
             const ComparisonParams& comparison, core::Rng&& init)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        net_(make_icm(icm, init)),
        hash_(make_simhash(icm.features, params.bits, init)),
        counts_(make_code_counts(params.bits)) {}

  ScalarRoute route_;
  float threshold_;
  IcmNet net_;
  SimHash hash_;       ///< fixed
  CodeCounts counts_;  ///< this trial's visits of each code
};

}  // namespace

std::unique_ptr<Signal> make_ride_signal(const CentroidParams& centroid, const IcmParams& icm,
                                         const RideSignalParams& params, const ComparisonParams& comparison,
                                         std::uint64_t seed) {
  return std::make_unique<RideSignal>(centroid, icm, params, comparison, seed);
}

}  // namespace autotelic::learn
