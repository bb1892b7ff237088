#pragma once
// "mix" (docs/how-to/drives.md: mixing signals): `learning.signal = "mix"` with `[signal.mix]`, a table of
// signal names to weights w_i. Every part sees the same SignalInput and keeps its own state and route.
// - CRBP: r = the sign of sum_i w_i r_i, tau = the largest tau_i.
// - actor-critic: Feedback::reward = R_t = sum_i w_i R_i, where R_i is what the actor-critic takes from
//   part i alone: its r on the map route, on the scalar route its interest over a running standard
//   deviation of that part's interest (ac.reward_norm "std", rate ac.reward_rate; the interest itself for
//   "none"). One running spread per part, kept in the mix's state.
// - interest: sum_i w_i interest_i; Feedback::part_interest holds each part's.
// - map: the first map-route part's map (and its map_info), else E_t.
// Parts are in name order (the table's, sorted), which is also the order of their state in save().

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/actor_critic.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::learn {

struct SignalParams;

/// The mix's constants: the parts (a key `signal.mix.NAME` each) and, not keys, the actor-critic's reward
/// rule, which agent::make_learner copies in from `ac.reward_norm` and `ac.reward_rate`.
struct MixParams {
  std::map<std::string, double> parts;  ///< signal name -> weight (finite, >= 0), in name order
  RewardNorm reward_norm = ActorCriticParams{}.reward_norm;  ///< how a scalar part's interest is scaled
  double reward_rate = ActorCriticParams{}.reward_rate;      ///< rate of its running mean and variance
};

/// The mix's keys: signal.mix.NAME, one per part.
inline constexpr std::string_view kMixPrefix = "signal.mix.";

/// The mix's parts, one key each (signal.mix.NAME), in name order; the config adds a part where a file or
/// --set names one, so that a default config lists none.
template <class V>
void visit_keys(MixParams& p, core::Keys<V>& v) {
  for (auto& [name, weight] : p.parts) {
    v.key(std::string(kMixPrefix) + name, weight,
          "mix: the weight of signal " + name + " (learning.signal = \"mix\")", core::closed(0, 1000));
  }
}

/// The mix of `params.mix.parts`, each part made by make_signal from `params` and `seed`; nullptr when a
/// part is unknown, is "mix" itself, or there are more than kMaxMixParts. Without parts it is a mix of
/// nothing (r 0, tau 0, interest 0, E_t as its map), which a config refuses (experiment::validate).
std::unique_ptr<Signal> make_mix(const SignalParams& params, std::uint64_t seed);

}  // namespace autotelic::learn
