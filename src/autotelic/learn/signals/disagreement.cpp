#include "autotelic/learn/signals/disagreement.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/mlp.hpp"

namespace autotelic::learn {
namespace {

constexpr int kLevels = 9;  // the motor levels 0..8

std::size_t n(int a) { return static_cast<std::size_t>(a); }

class DisagreementSignal final : public Signal {
 public:
  DisagreementSignal(const CentroidParams& centroid, const DisagreementSignalParams& params,
                     const ComparisonParams& comparison, std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        rate_(params.rate),
        rng_(seed, core::Stream::kDisagreement),
        phi_(make_mlp(params.inputs, kDisagreementEncoderHidden, kDisagreementFeatures, 1.0, rng_)),
        x_(n(kDisagreementFeatures + kLevels)),
        target_(n(kDisagreementFeatures)),
        predictions_(n(params.models) * n(kDisagreementFeatures)),
        dy_(n(kDisagreementFeatures)) {
    for (int m = 0; m < params.models; ++m) {
      models_.push_back(
          make_mlp(kDisagreementFeatures + kLevels, params.hidden, kDisagreementFeatures, 1.0, rng_));
      grads_.push_back(zero_tensors_like(models_.back()));
    }
  }

  void reset() override {}  // the models, the stream and the baseline span legs; phi is fixed

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // Step 3: the models' input phi(S_(t-1)) ++ one-hot(level), their target phi(S_t).
    AUTOTELIC_ASSERT(in.level_prev >= 0 && in.level_prev < kLevels);
    mlp_forward(phi_, in.s_prev);
    std::copy(phi_.y.begin(), phi_.y.end(), x_.begin());
    std::fill(x_.begin() + kDisagreementFeatures, x_.end(), 0.0f);
    x_[n(kDisagreementFeatures + in.level_prev)] = 1.0f;
    mlp_forward(phi_, in.s);
    std::copy(phi_.y.begin(), phi_.y.end(), target_.begin());
    // How much the models disagree on phi(S_t), against the baseline, before they learn.
    for (std::size_t m = 0; m < models_.size(); ++m) {
      mlp_forward(models_[m], x_);
      std::copy(models_[m].y.begin(), models_[m].y.end(),
                predictions_.begin() + m * n(kDisagreementFeatures));
    }
    const double interest =
        ensemble_variance(predictions_, static_cast<int>(models_.size()), kDisagreementFeatures);
    train();
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "disagreement"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    for (std::uint64_t w : rng_.state()) out.put(w);
    out.put<std::int32_t>(static_cast<std::int32_t>(models_.size()));
    for (const Mlp& model : models_) save_mlp(model, out);
  }
  std::string restore(core::ByteReader& in) override {
    ScalarRoute route = route_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    std::array<std::uint64_t, 4> state{};
    for (std::uint64_t& w : state) {
      if (!in.get(w)) return "truncated disagreement random state";
    }
    if (state == std::array<std::uint64_t, 4>{}) return "bad disagreement random state (all zero)";
    std::int32_t count = 0;
    if (!in.get(count)) return "truncated disagreement model count";
    if (count != static_cast<std::int32_t>(models_.size())) return "disagreement ensemble of another size";
    std::vector<Mlp> models = models_;
    for (Mlp& model : models) {
      if (std::string e = restore_mlp(model, in); !e.empty()) return "disagreement forward model: " + e;
    }
    route_ = route;
    rng_.set_state(state);
    for (std::size_t m = 0; m < models_.size(); ++m) models_[m].w = std::move(models[m].w);
    return "";
  }

 private:
  // Each model's bootstrap: a Bernoulli(1/2) draw per model per step decides whether it learns this
  // transition [Pathak et al. 2019], by one SGD step on (1/2) sum over features of (prediction - phi_t)^2.
  void train() {
    for (std::size_t m = 0; m < models_.size(); ++m) {
      if (rng_.uniform() >= 0.5) continue;
      const float* y = &predictions_[m * n(kDisagreementFeatures)];
      for (std::size_t j = 0; j < n(kDisagreementFeatures); ++j) dy_[j] = y[j] - target_[j];
      mlp_backward(models_[m], x_, dy_, grads_[m]);
      mlp_sgd_step(models_[m], grads_[m], rate_, x_);
    }
  }

  ScalarRoute route_;
  float threshold_;
  float rate_;
  core::Rng rng_;  ///< the features and models at the start, then the bootstrap draws
  Mlp phi_;        ///< the fixed random features: it follows from the seed, so the state leaves it out
  std::vector<Mlp> models_;
  std::vector<MlpTensors> grads_;  ///< zero between steps (mlp_sgd_step zeroes them)
  // Scratch, sized once.
  std::vector<float> x_;            ///< phi(S_(t-1)) ++ one-hot(level_prev)
  std::vector<float> target_;       ///< phi(S_t)
  std::vector<float> predictions_;  ///< models x features
  std::vector<float> dy_;           ///< features
};

}  // namespace

double ensemble_variance(std::span<const float> predictions, int models, int features) {
  AUTOTELIC_ASSERT(models >= 1 && features >= 1 && predictions.size() == n(models) * n(features));
  double total = 0.0;
  for (int j = 0; j < features; ++j) {
    double mean = 0.0;
    for (int m = 0; m < models; ++m) mean += predictions[n(m) * n(features) + n(j)];
    mean /= models;
    double var = 0.0;
    for (int m = 0; m < models; ++m) {
      const double d = predictions[n(m) * n(features) + n(j)] - mean;
      var += d * d;
    }
    total += var / models;
  }
  return total / features;
}

std::unique_ptr<Signal> make_disagreement_signal(const CentroidParams& centroid,
                                                 const DisagreementSignalParams& params,
                                                 const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<DisagreementSignal>(centroid, params, comparison, seed);
}

}  // namespace autotelic::learn
