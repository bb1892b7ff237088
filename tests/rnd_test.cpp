// The rnd signal (learn/signals/rnd.hpp): random network distillation through the Signal interface. The
// networks themselves are tested in rnd_net_test.cpp.

#include "autotelic/learn/signals/rnd.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

SignalParams warmup(int steps) {
  SignalParams p = params_at_0_3();
  p.rnd.warmup_steps = steps;
  return p;
}

struct Rnd {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Rnd(const SignalParams& p, std::uint64_t seed = 1) : signal(make_signal("rnd", p, seed)) {}
  Feedback step(const std::vector<float>& s) { return signal->step({s, kNothing, kNothing, 4}, map); }
};

// Where the target's weights lie in the signal's saved state: after the comparison (1 + 8 + 8 bytes), the
// step count (8) and the net's three sizes (3 x 4); as many floats as the target has.
constexpr std::size_t kTargetAt = 17 + 8 + 12;
std::size_t target_bytes(const RndParams& p) {
  return sizeof(float) *
         static_cast<std::size_t>(p.inputs * p.hidden + p.hidden + p.hidden * p.outputs + p.outputs);
}

}  // namespace

TEST(RndSignal, TheWarmUpGivesNoReinforcementAndNoInterest) {
  Rnd rnd(params_at_0_3());  // the default warm-up: 1000 steps
  Rng rng(4);
  for (int t = 0; t < 1000; ++t) {
    const Feedback fb = rnd.step(random_image(rng));
    ASSERT_EQ(fb.r, 0) << t;
    ASSERT_EQ(fb.interest, 0.0) << t;
  }
  int reinforced = 0;
  for (int t = 0; t < 100; ++t) {
    const Feedback fb = rnd.step(random_image(rng));
    EXPECT_GT(fb.interest, 0.0) << t;
    reinforced += fb.r != 0;
  }
  EXPECT_GT(reinforced, 50);
}

TEST(RndSignal, TheTargetNeverChangesAndThePredictorLearns) {
  const SignalParams p = warmup(10);
  Rnd rnd(p, 7);
  Rng init(7, Stream::kSignal);
  const RndNet fresh = make_rnd(p.rnd.net, init);
  ByteWriter fresh_out;
  save_rnd(fresh, fresh_out);
  const std::size_t n = target_bytes(p.rnd.net);
  const std::string target = fresh_out.bytes().substr(12, n), predictor = fresh_out.bytes().substr(12 + n, n);
  ASSERT_EQ(saved(*rnd.signal).substr(kTargetAt, n), target);
  Rng rng(5);
  for (int t = 0; t < 300; ++t) rnd.step(random_image(rng));
  const std::string after = saved(*rnd.signal);
  EXPECT_EQ(after.substr(kTargetAt, n), target);
  EXPECT_NE(after.substr(kTargetAt + n, n), predictor);
}

TEST(RndSignal, InterestFallsOnARepeatedImageAndStaysHighOnNewOnes) {
  Rnd rnd(warmup(200));
  Rng rng(6);
  for (int t = 0; t < 200; ++t) rnd.step(random_image(rng));
  const std::vector<float> again = random_image(rng);
  const double first = rnd.step(again).interest;
  double repeated = 0.0, fresh = 0.0;
  for (int t = 0; t < 2000; ++t) {
    const double a = rnd.step(again).interest;
    const double f = rnd.step(random_image(rng)).interest;
    if (t >= 1900) {
      repeated += a / 100;
      fresh += f / 100;
    }
  }
  EXPECT_LT(repeated, first / 4);
  EXPECT_GT(fresh, 4 * repeated);
}

TEST(RndSignal, SameSeedSameInterestsAndDifferentSeedDifferent) {
  auto interests = [](std::uint64_t seed) {
    Rnd rnd(warmup(5), seed);
    Rng rng(3);  // the same images for every seed
    std::vector<double> out;
    for (int t = 0; t < 50; ++t) out.push_back(rnd.step(random_image(rng)).interest);
    return out;
  };
  EXPECT_EQ(interests(11), interests(11));
  const std::vector<double> a = interests(11), b = interests(12);
  for (int t = 5; t < 50; ++t) EXPECT_NE(a[t], b[t]) << t;
}

TEST(RndSignal, TauIsTheBoredomRuleEvenInTheWarmUp) {
  Rnd rnd(params_at_0_3());
  EXPECT_EQ(rnd.step(kNothing).tau, 100.0);
  EXPECT_EQ(rnd.step(square(10, 2)).tau, 0.0);
}

TEST(RndSignal, WritesTheErrorMap) {
  Rnd rnd(params_at_0_3());
  rnd.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, rnd.map);
  EXPECT_FLOAT_EQ(rnd.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(rnd.signal->map_info().kind, MapKind::kError);
}
