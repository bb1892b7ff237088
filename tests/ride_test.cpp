// The ride signal (learn/signals/ride.hpp): the ICM features' change over the leg's visit count of their
// SimHash code. The ICM networks are tested in icm_net_test.cpp, SimHash and the counts in features_test.cpp.

#include "autotelic/learn/signals/ride.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

IcmParams frozen() {  // rate 0: the encoder stays as drawn, so the features of an image never change
  IcmParams p;
  p.rate = 0.0f;
  return p;
}

struct Ride {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Ride(const IcmParams& icm = {}, const RideSignalParams& p = {}, std::uint64_t seed = 1)
      : signal(make_ride_signal(params_at_0_3().centroid, icm, p, params_at_0_3().comparison, seed)) {}
  Feedback step(const std::vector<float>& s_prev, const std::vector<float>& s, int level = 4) {
    return signal->step({s, kNothing, s_prev, level}, map);
  }
};

}  // namespace

TEST(RideSignal, NoChangeNoInterest) {
  Ride r;
  Rng rng(2);
  const std::vector<float> a = random_image(rng);
  EXPECT_EQ(r.step(a, a).interest, 0.0);
}

TEST(RideSignal, TheNthVisitInATrialGetsTheImpactOverRootN) {
  Ride r(frozen());
  Rng rng(3);
  const std::vector<float> a = random_image(rng), b = random_image(rng);
  const double impact = r.step(a, b).interest;  // the first visit of b's code: n = 1
  ASSERT_GT(impact, 0.0);
  for (int n = 2; n <= 9; ++n) EXPECT_NEAR(r.step(a, b).interest, impact / std::sqrt(n), 1e-12 * impact) << n;
  r.signal->begin_trial();  // a trial start empties the counts
  EXPECT_NEAR(r.step(a, b).interest, impact, 1e-12 * impact);
}

TEST(RideSignal, ALegStartKeepsTheTrialsCounts) {
  Ride r(frozen());
  Rng rng(3);
  const std::vector<float> a = random_image(rng), b = random_image(rng);
  const double impact = r.step(a, b).interest;
  r.signal->reset();  // the second leg: the second visit
  EXPECT_NEAR(r.step(a, b).interest, impact / std::sqrt(2.0), 1e-12 * impact);
}

TEST(RideSignal, InterestIsFiniteAndNonNegativeOnRandomImages) {
  Ride r;
  Rng rng(5);
  std::vector<float> prev = random_image(rng);
  for (int t = 0; t < 600; ++t) {
    if (t % 150 == 0) r.signal->begin_trial();
    const std::vector<float> s = random_image(rng);
    const Feedback fb = r.step(prev, s, static_cast<int>(rng.uniform() * 9));
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
    prev = s;
  }
}

TEST(RideSignal, ItsStepDoesNotAllocate) {
  Ride r;
  Rng rng(6);
  std::vector<std::vector<float>> images;
  for (int i = 0; i < 8; ++i) images.push_back(random_image(rng));
  r.step(images[0], images[1]);
  const long before = autotelic::testing_support::allocations();
  for (int t = 0; t < 100; ++t) r.step(images[t % 8], images[(t + 3) % 8], t % 9);
  r.signal->begin_trial();
  r.step(images[0], images[1]);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(RideSignal, RestoringItsStateContinuesTheSameSteps) {
  Ride a;
  Rng rng(8);
  std::vector<std::vector<float>> images;
  for (int i = 0; i < 12; ++i) images.push_back(random_image(rng));
  for (int t = 0; t < 40; ++t) a.step(images[t % 12], images[(t + 5) % 12], t % 9);
  const std::string state = saved(*a.signal);
  Ride b;
  ByteReader in(state);
  ASSERT_EQ(b.signal->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(*b.signal), state);
  for (int t = 0; t < 30; ++t) {
    const Feedback fa = a.step(images[t % 12], images[(t + 7) % 12], (t + 2) % 9);
    const Feedback fb = b.step(images[t % 12], images[(t + 7) % 12], (t + 2) % 9);
    ASSERT_EQ(fa.r, fb.r) << t;
    ASSERT_EQ(fa.interest, fb.interest) << t;
  }
  EXPECT_EQ(saved(*a.signal), saved(*b.signal));
}

TEST(RideSignal, RestoreRefusesTruncatedBytesAndKeepsItsState) {
  Ride a;
  Rng rng(9);
  std::vector<float> prev = random_image(rng);
  for (int t = 0; t < 20; ++t) {  // a state unlike a fresh signal's: trained networks, a memory, counts
    const std::vector<float> s = random_image(rng);
    a.step(prev, s, t % 9);
    prev = s;
  }
  const std::string state = saved(*a.signal);
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, state.size() / 2, state.size() - 1}) {
    Ride b;
    const std::string before = saved(*b.signal);
    ByteReader in(std::string_view(state).substr(0, cut));
    EXPECT_NE(b.signal->restore(in), "") << cut;
    EXPECT_EQ(saved(*b.signal), before) << cut;
  }
}
