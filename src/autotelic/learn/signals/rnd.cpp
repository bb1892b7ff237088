#include "autotelic/learn/signals/rnd.hpp"

#include "autotelic/core/rng.hpp"

namespace autotelic::learn {
namespace {

class RndSignal final : public Signal {
 public:
  RndSignal(const CentroidParams& centroid, const RndSignalParams& params, const ComparisonParams& comparison,
            std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        warmup_steps_(params.warmup_steps),
        net_(make(params.net, seed)) {}

  void reset() override {}  // the networks, the statistics and the baseline span legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    rnd_observe(net_, in.s);
    ++steps_;
    if (steps_ <= static_cast<std::uint64_t>(warmup_steps_)) return route_.hold(0.0, map);
    // Step 3: how badly the predictor matches the target on the normalised S_t, against the baseline;
    // then the predictor learns it.
    rnd_normalise(net_, in.s);
    const double interest = rnd_forward(net_);
    rnd_train(net_);
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "rnd"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    out.put(steps_);
    save_rnd(net_, out);
  }
  std::string restore(core::ByteReader& in) override {
    if (std::string e = route_.restore(in); !e.empty()) return e;
    if (!in.get(steps_)) return "truncated rnd step count";
    return restore_rnd(net_, in);
  }

 private:
  static RndNet make(const RndParams& params, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kSignal);
    return make_rnd(params, init);
  }

  ScalarRoute route_;
  float threshold_;
  int warmup_steps_;
  std::uint64_t steps_ = 0;  ///< steps seen so far (the warm-up counts them)
  RndNet net_;
};

}  // namespace

std::unique_ptr<Signal> make_rnd_signal(const CentroidParams& centroid, const RndSignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<RndSignal>(centroid, params, comparison, seed);
}

}  // namespace autotelic::learn
