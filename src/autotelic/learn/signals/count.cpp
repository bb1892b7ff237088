#include "autotelic/learn/signals/count.hpp"

#include <cmath>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/features.hpp"

namespace autotelic::learn {
namespace {

class CountSignal final : public Signal {
 public:
  CountSignal(const CentroidParams& centroid, const CountSignalParams& params,
              const ComparisonParams& comparison, std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        hash_(make(params.inputs, params.bits, seed)),
        counts_(make_code_counts(params.bits)) {}

  void reset() override {}  // the counts are over the whole run [Tang et al. 2017], the baseline spans legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // Step 3: how rarely S_t's code was seen, this visit counted, against the baseline.
    const std::uint32_t n = count_visit(counts_, simhash(hash_, in.s));
    return route_.follow(count_interest(n), map);
  }

  std::string_view name() const override { return "count"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    save_counts(counts_, out);
  }
  std::string restore(core::ByteReader& in) override {
    ScalarRoute route = route_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    if (std::string e = restore_counts(counts_, in); !e.empty()) return e;
    route_ = route;
    return "";
  }

 private:
  // The projection follows from the seed alone and never changes, so the state leaves it out.
  static SimHash make(int inputs, int bits, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kCount);
    return make_simhash(inputs, bits, init);
  }

  ScalarRoute route_;
  float threshold_;
  SimHash hash_;
  CodeCounts counts_;
};

}  // namespace

double count_interest(std::uint32_t n) {
  AUTOTELIC_ASSERT(n >= 1);
  return 1.0 / std::sqrt(static_cast<double>(n));
}

std::unique_ptr<Signal> make_count_signal(const CentroidParams& centroid, const CountSignalParams& params,
                                          const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<CountSignal>(centroid, params, comparison, seed);
}

}  // namespace autotelic::learn
