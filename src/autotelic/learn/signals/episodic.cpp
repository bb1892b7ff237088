#include "autotelic/learn/signals/episodic.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/features.hpp"

namespace autotelic::learn {

double episodic_interest(std::span<const float> d2, int found, double mean_d2,
                         const EpisodicSignalParams& p) {
  double sum = 0.0;
  for (int j = 0; j < found; ++j) {
    const double normalised =
        mean_d2 > 0.0 ? static_cast<double>(d2[static_cast<std::size_t>(j)]) / mean_d2 : 0.0;
    sum += p.eps / (normalised + p.eps);
  }
  return 1.0 / std::sqrt(sum + p.c);
}

namespace {

class EpisodicSignal final : public Signal {
 public:
  EpisodicSignal(const CentroidParams& centroid, const IcmParams& icm, const EpisodicSignalParams& params,
                 const ComparisonParams& comparison, std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        params_(params),
        net_(make(icm, seed)),
        memory_(make_vector_memory(icm.features, params.memory)),
        d2_(static_cast<std::size_t>(params.k), 0.0f) {}

  void reset() override {}  // the memory spans the trial's legs; the networks and d_m^2 span trials
  void begin_trial() override { memory_clear(memory_); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    icm_observe(net_, in.s_prev, in.level_prev, in.s);
    const int found = nearest_d2(memory_, net_.phi, params_.k, d2_);
    for (int j = 0; j < found; ++j) {  // the running mean of the squared neighbour distances
      ++distances_;
      mean_d2_ += (static_cast<double>(d2_[static_cast<std::size_t>(j)]) - mean_d2_) /
                  static_cast<double>(distances_);
    }
    const double interest = episodic_interest(d2_, found, mean_d2_, params_);
    memory_add(memory_, net_.phi);
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "episodic"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    out.put(distances_);
    out.put(mean_d2_);
    save_icm(net_, out);
    save_memory(memory_, out);
  }
  std::string restore(core::ByteReader& in) override {
    // Into copies, the memory last (its restore changes nothing when it fails): all or nothing.
    ScalarRoute route = route_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    std::uint64_t distances = 0;
    double mean_d2 = 0.0;
    if (!in.get(distances) || !in.get(mean_d2)) return "truncated episodic distance mean";
    if (!std::isfinite(mean_d2) || mean_d2 < 0.0) return "bad episodic distance mean";
    IcmNet net = net_;
    if (std::string e = restore_icm(net, in); !e.empty()) return e;
    if (std::string e = restore_memory(memory_, in); !e.empty()) return e;
    route_ = route;
    net_ = std::move(net);
    distances_ = distances;
    mean_d2_ = mean_d2;
    return "";
  }

 private:
  static IcmNet make(const IcmParams& params, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kEpisodic);
    return make_icm(params, init);
  }

  ScalarRoute route_;
  float threshold_;
  EpisodicSignalParams params_;
  IcmNet net_;
  VectorMemory memory_;          ///< this trial's features
  std::vector<float> d2_;        ///< k: the step's nearest squared distances
  std::uint64_t distances_ = 0;  ///< squared neighbour distances seen so far
  double mean_d2_ = 0.0;         ///< their running mean d_m^2
};

}  // namespace

std::unique_ptr<Signal> make_episodic_signal(const CentroidParams& centroid, const IcmParams& icm,
                                             const EpisodicSignalParams& params,
                                             const ComparisonParams& comparison, std::uint64_t seed) {
  return std::make_unique<EpisodicSignal>(centroid, icm, params, comparison, seed);
}

}  // namespace autotelic::learn
