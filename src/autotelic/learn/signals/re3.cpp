#include "autotelic/learn/signals/re3.hpp"

#include <cmath>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/mlp.hpp"

namespace autotelic::learn {
namespace {

class Re3Signal final : public Signal {
 public:
  Re3Signal(const CentroidParams& centroid, const Re3SignalParams& params, const ComparisonParams& comparison,
            std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        k_(params.k),
        encoder_(make(params.inputs, params.features, seed)),
        memory_(make_vector_memory(params.features, params.memory)),
        scratch_(static_cast<std::size_t>(params.k)) {}

  void reset() override {}  // the memory spans legs, as a replay buffer spans episodes, and the baseline too

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // Step 3: how far y_t = f(S_t) lies from its k-th nearest kept encoding, against the baseline; then
    // y_t is kept.
    mlp_forward(encoder_, in.s);
    const double interest = re3_interest(memory_, encoder_.y, k_, scratch_);
    memory_add(memory_, encoder_.y);
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "re3"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    save_memory(memory_, out);
  }
  std::string restore(core::ByteReader& in) override {
    ScalarRoute route = route_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    if (std::string e = restore_memory(memory_, in); !e.empty()) return e;
    route_ = route;
    return "";
  }

 private:
  // The encoder follows from the seed alone and is never trained, so the state leaves it out.
  static Mlp make(int inputs, int features, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kRe3);
    return make_mlp(inputs, kRe3EncoderHidden, features, 1.0, init);
  }

  ScalarRoute route_;
  float threshold_;
  int k_;
  Mlp encoder_;
  VectorMemory memory_;
  std::vector<float> scratch_;  ///< k: nearest_d2's output
};

}  // namespace

double re3_interest(VectorMemory& memory, std::span<const float> y, int k, std::span<float> scratch) {
  const int found = nearest_d2(memory, y, k, scratch);
  if (found == 0) return 0.0;
  // The found distances are ascending: the last is the k-th nearest, or the farthest of fewer than k.
  return std::log1p(std::sqrt(static_cast<double>(scratch[static_cast<std::size_t>(found - 1)])));
}

std::unique_ptr<Signal> make_re3_signal(const CentroidParams& centroid, const Re3SignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<Re3Signal>(centroid, params, comparison, seed);
}

}  // namespace autotelic::learn
