#include "autotelic/learn/reward.hpp"

#include <algorithm>
#include <cmath>

namespace autotelic::learn {

namespace {

// Adds x to the running statistics; their standard deviation, or 0 while it is below the least spread.
double running_spread(RewardScale& scale, double rate, double x) {
  ++scale.count;
  const double a = std::max(rate, 1.0 / static_cast<double>(scale.count));
  const double d = x - scale.mean;
  scale.mean += a * d;
  // The exponentially weighted variance (West 1979): v <- (1 - a) (v + a d^2).
  scale.variance = (1.0 - a) * (scale.variance + a * d * d);
  const double sd = std::sqrt(scale.variance);
  return sd > kMinRelativeSpread * (1.0 + std::abs(scale.mean)) ? sd : 0.0;
}

}  // namespace

double scaled_reward(RewardScale& scale, double rate, double interest) {
  const double sd = running_spread(scale, rate, interest);
  return sd > 0.0 ? interest / sd : 0.0;
}

double scale_reward(RewardScaling scaling, const RewardScaleParams& params, RewardScale& scale, double r) {
  switch (scaling) {
    case RewardScaling::kNone:
      return r;
    case RewardScaling::kInterestStd:
      return scaled_reward(scale, params.rate, r);
    case RewardScaling::kReturnStd: {
      scale.discounted_return = params.gamma * scale.discounted_return + r;
      const double sd = running_spread(scale, params.rate, scale.discounted_return);
      return sd > 0.0 ? r / sd : 0.0;
    }
  }
  return r;
}

void begin_episode(RewardScale& scale) { scale.discounted_return = 0.0; }

double signal_reward(Route route, const Feedback& fb, RewardScaling scaling, const RewardScaleParams& params,
                     RewardScale& scale) {
  switch (route) {
    case Route::kMap:
      return fb.r;
    case Route::kMixed:
      return fb.reward;
    case Route::kScalar:
      return scale_reward(scaling, params, scale, fb.interest);
  }
  return fb.r;
}

}  // namespace autotelic::learn
