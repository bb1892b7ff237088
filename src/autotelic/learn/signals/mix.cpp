#include "autotelic/learn/signals/mix.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "autotelic/learn/signals/registry.hpp"

namespace autotelic::learn {
namespace {

struct Part {
  std::unique_ptr<Signal> signal;
  double weight = 0.0;
  std::vector<float> map;  ///< its own map (empty for the part that writes the mix's)
  RewardScale scale;       ///< the running spread of its interest (scalar route, the actor-critic's R_i)
};

class Mix final : public Signal {
 public:
  Mix(std::vector<Part> parts, const SignalParams& params)
      : parts_(std::move(parts)),
        norm_(params.mix.reward_norm),
        rate_(params.mix.reward_rate),
        threshold_(static_cast<float>(params.centroid.error_threshold)) {
    const auto cells = static_cast<std::size_t>(std::max(0, params.centroid.cells));
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (first_map_ < 0 && parts_[i].signal->route() == Route::kMap) {
        first_map_ = static_cast<int>(i);
        continue;  // it writes straight into the mix's map
      }
      parts_[i].map.assign(cells, 0.0f);
    }
  }

  void reset() override {
    for (Part& p : parts_) p.signal->reset();
  }
  void begin_trial() override {
    for (Part& p : parts_) p.signal->begin_trial();
  }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    Feedback fb;
    fb.parts = static_cast<int>(parts_.size());
    double r_sum = 0.0;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      Part& p = parts_[i];
      const bool writes_map = static_cast<int>(i) == first_map_;
      AUTOTELIC_ASSERT(writes_map || p.map.size() == map.size());
      const Feedback part = p.signal->step(in, writes_map ? map : std::span<float>(p.map));
      if (writes_map) fb.centroid = part.centroid;
      r_sum += p.weight * part.r;
      fb.tau = i == 0 ? part.tau : std::max(fb.tau, part.tau);
      fb.interest += p.weight * part.interest;
      fb.part_interest[i] = part.interest;
      fb.reward += p.weight * part_reward(p, part);
    }
    if (first_map_ < 0) error_map(in, map);  // no part has a map of its own: E_t
    fb.r = r_sum > 0.0 ? 1 : r_sum < 0.0 ? -1 : 0;
    return fb;
  }

  std::string_view name() const override { return "mix"; }
  MapInfo map_info() const override {
    if (first_map_ >= 0) return parts_[static_cast<std::size_t>(first_map_)].signal->map_info();
    return {MapKind::kError, threshold_};
  }
  Route route() const override { return Route::kMixed; }

  void save(core::ByteWriter& out) const override {
    out.put<std::uint32_t>(static_cast<std::uint32_t>(parts_.size()));
    for (const Part& p : parts_) {
      p.signal->save(out);
      out.put<std::int64_t>(p.scale.count);
      out.put(p.scale.mean);
      out.put(p.scale.variance);
    }
  }

  std::string restore(core::ByteReader& in) override {
    std::uint32_t n = 0;
    if (!in.get(n)) return "truncated mix";
    if (n != parts_.size()) {
      return "a mix of " + std::to_string(n) + " parts, where the config has " +
             std::to_string(parts_.size());
    }
    for (Part& p : parts_) {
      if (std::string e = p.signal->restore(in); !e.empty()) return std::string(p.signal->name()) + ": " + e;
      std::int64_t count = 0;
      double mean = 0.0, variance = 0.0;
      if (!in.get(count) || !in.get(mean) || !in.get(variance))
        return std::string(p.signal->name()) + ": truncated reward scale";
      if (count < 0 || !std::isfinite(mean) || !std::isfinite(variance) || variance < 0.0)
        return std::string(p.signal->name()) + ": bad reward scale";
      p.scale = {count, mean, variance};
    }
    return "";
  }

 private:
  // R_i, as the actor-critic takes it from a part alone (agent/actor_critic.cpp's reward).
  double part_reward(Part& p, const Feedback& part) const {
    return signal_reward(p.signal->route(), part, scaling_of(norm_), {.rate = rate_}, p.scale);
  }

  std::vector<Part> parts_;
  RewardNorm norm_;
  double rate_;
  float threshold_;     ///< E_t's threshold, for the map_info of a mix without a map-route part
  int first_map_ = -1;  ///< the part whose map is the mix's, or -1
};

}  // namespace

std::unique_ptr<Signal> make_mix(const SignalParams& params, std::uint64_t seed) {
  if (params.mix.parts.size() > static_cast<std::size_t>(kMaxMixParts)) return nullptr;
  std::vector<Part> parts;
  parts.reserve(params.mix.parts.size());
  for (const auto& [name, weight] : params.mix.parts) {  // std::map: in name order
    if (name == "mix") return nullptr;
    std::unique_ptr<Signal> s = make_signal(name, params, seed);
    if (s == nullptr) return nullptr;
    Part p;
    p.signal = std::move(s);
    p.weight = weight;
    parts.push_back(std::move(p));
  }
  return std::make_unique<Mix>(std::move(parts), params);
}

}  // namespace autotelic::learn
