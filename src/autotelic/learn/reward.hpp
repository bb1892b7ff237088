#pragma once
// The reward rule several learners and the envs share (docs/how-to/learners.md, docs/python.md): how a
// signal's feedback becomes a reward R_t, and the named scalings of a reward.
//   "none"          the reward itself
//   "interest-std"  the reward over the running standard deviation of the rewards themselves: the
//                   actor-critic's and the mix's rule for a scalar-route signal's interest (ac.reward_norm
//                   "std")
//   "return-std"    the reward over the running standard deviation of the discounted return
//                   G_t = gamma G_(t-1) + r_t (G restarts at 0 with each episode), as Gymnasium's
//                   NormalizeReward and PPO's reward scaling do [Engstrom et al. 2020, "Implementation
//                   matters in deep RL"]
// Both spreads are exponential running statistics with rate max(rate, 1 / n) for the n-th value (the first
// values get a plain average), and a spread below kMinRelativeSpread * (1 + |mean|) gives a reward of 0.

#include <span>

#include "autotelic/core/choices.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::learn {

/// A named scaling of a reward (see the file's comment).
enum class RewardScaling {
  kNone,
  kInterestStd,
  kReturnStd,
};

/// Their names ("none", "interest-std", "return-std"), for the envs' reward_scale.
inline constexpr core::Named<RewardScaling> kRewardScalingNames[] = {
    {RewardScaling::kNone, "none"},
    {RewardScaling::kInterestStd, "interest-std"},
    {RewardScaling::kReturnStd, "return-std"}};
constexpr std::span<const core::Named<RewardScaling>> choices(RewardScaling) { return kRewardScalingNames; }

/// How a scalar-route signal's interest becomes the actor-critic's reward (the config's `ac.reward_norm`).
enum class RewardNorm {
  kStd,   ///< "std": RewardScaling::kInterestStd
  kNone,  ///< "none": RewardScaling::kNone
};

inline constexpr core::Named<RewardNorm> kRewardNormNames[] = {{RewardNorm::kStd, "std"},
                                                               {RewardNorm::kNone, "none"}};
constexpr std::span<const core::Named<RewardNorm>> choices(RewardNorm) { return kRewardNormNames; }

/// The scaling `ac.reward_norm` names.
constexpr RewardScaling scaling_of(RewardNorm norm) {
  return norm == RewardNorm::kStd ? RewardScaling::kInterestStd : RewardScaling::kNone;
}

/// The running statistics of one scaled reward: the mean and variance of what is scaled (the reward for
/// "interest-std", the discounted return for "return-std"), and that return.
struct RewardScale {
  long long count = 0;
  double mean = 0.0;
  double variance = 0.0;
  double discounted_return = 0.0;  ///< G_t ("return-std" only; 0 at an episode's start)
};

/// The constants of a scaling.
struct RewardScaleParams {
  double rate = 0.01;  ///< rate of the running mean and variance
  double gamma = 0.9;  ///< "return-std": the return's discount
};

/// Below this spread, relative to 1 + |mean|, what is scaled has not varied: the reward is 0 (a nearly
/// constant value would otherwise give a huge one).
inline constexpr double kMinRelativeSpread = 1e-6;

/// "interest-std": adds `interest` to the statistics, then returns interest / their standard deviation (0
/// while it is below kMinRelativeSpread * (1 + |mean|)).
double scaled_reward(RewardScale& scale, double rate, double interest);

/// Reward `r` scaled by `scaling` (updating `scale`, except for "none", which returns r).
double scale_reward(RewardScaling scaling, const RewardScaleParams& params, RewardScale& scale, double r);

/// An episode starts: the discounted return restarts at 0 (the running spread is kept).
void begin_episode(RewardScale& scale);

/// R_t of a signal's feedback: a map-route signal's r; a scalar-route signal's interest, scaled by
/// `scaling`; a mix's own weighted sum of its parts' rewards (each made by this same rule).
double signal_reward(Route route, const Feedback& fb, RewardScaling scaling, const RewardScaleParams& params,
                     RewardScale& scale);

}  // namespace autotelic::learn
