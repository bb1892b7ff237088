#pragma once
// "re3" (docs/how-to/signals.md; the scalar route): random encoders for efficient exploration (Seo et al.
// 2021). A fixed random encoder (learn/mlp.hpp's Mlp, never trained) maps the camera image S_t to
// y_t = f(S_t) of signal.re3_features values; interest_t = log(1 + ||y_t - y^k||), y^k the k-th nearest
// (k = signal.re3_k) of the last signal.re3_memory encodings, the memory spanning legs. The distance is taken
// before y_t is stored. With fewer than k stored, y^k is the farthest stored one; with none, the interest is
// 0. Reinforcement comparison turns the interest into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>
#include <span>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/features.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// re3's constants: k = 3 as Seo et al. 2021, a memory of about three trials of 360 steps.
struct Re3SignalParams {
  int inputs = 400;   ///< the image's cells (not a key: the config sets it from camera.width x camera.height)
  int features = 32;  ///< the encoder's outputs
  int k = 3;          ///< the neighbour whose distance is the interest
  int memory = 1000;  ///< the encodings kept (the last ones, across legs)
};

/// The fixed encoder's hidden units per layer: make_mlp(inputs, kRe3EncoderHidden, features, 1.0) on the re3
/// stream.
inline constexpr int kRe3EncoderHidden = 32;

/// re3's config keys (`signal.re3_*`).
template <class V>
void visit_keys(Re3SignalParams& p, core::Keys<V>& v) {
  v.key("signal.re3_features", p.features, "re3: outputs of the fixed random encoder of the image",
        core::closed(1, 1024));
  v.key("signal.re3_k", p.k, "re3: the interest is log(1 + the distance to the k-th nearest kept encoding)",
        core::closed(1, 1000));
  v.key("signal.re3_memory", p.memory,
        "re3: the last encodings kept for the nearest neighbours (across legs)", core::closed(1, 100000));
}

/// re3's interest for encoding `y` against the encodings in `memory` (which it does not change but for its
/// scratch): log(1 + sqrt(d2)), d2 the squared distance to the k-th nearest stored encoding, or to the
/// farthest when fewer than k are stored; 0 for an empty memory. `scratch` holds at least k floats.
double re3_interest(VectorMemory& memory, std::span<const float> y, int k, std::span<float> scratch);

/// The encoder is drawn from run seed `seed`'s re3 stream (core::Stream::kRe3).
std::unique_ptr<Signal> make_re3_signal(const CentroidParams& centroid, const Re3SignalParams& params,
                                        const ComparisonParams& comparison, std::uint64_t seed);

}  // namespace autotelic::learn
