// The episodic signal (learn/signals/episodic.hpp): NGU's episodic novelty on the ICM encoder's features.
// The ICM networks themselves are tested in icm_net_test.cpp.

#include "autotelic/learn/signals/episodic.hpp"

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

struct Episodic {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Episodic(const EpisodicSignalParams& p = {}, const IcmParams& icm = {}, std::uint64_t seed = 1)
      : signal(make_episodic_signal(params_at_0_3().centroid, icm, p, params_at_0_3().comparison, seed)) {}
  Feedback step(const std::vector<float>& s_prev, const std::vector<float>& s, int level = 4) {
    return signal->step({s, kNothing, s_prev, level}, map);
  }
};

}  // namespace

TEST(EpisodicInterest, TheInverseKernelByHand) {
  const EpisodicSignalParams p;  // eps = c = 0.001
  // Nothing remembered: 1 / sqrt(c).
  EXPECT_DOUBLE_EQ(episodic_interest({}, 0, 0.0, p), 1.0 / std::sqrt(0.001));
  // One neighbour at distance 0 (K = 1) and one at the mean distance (K = eps / (1 + eps)).
  const std::vector<float> d2 = {0.0f, 2.0f};
  const double sum = 1.0 + 0.001 / (1.0 + 0.001);
  EXPECT_DOUBLE_EQ(episodic_interest(d2, 2, 2.0, p), 1.0 / std::sqrt(sum + 0.001));
  // Only the first `found` distances count.
  EXPECT_DOUBLE_EQ(episodic_interest(d2, 1, 2.0, p), 1.0 / std::sqrt(1.0 + 0.001));
  // A mean of 0 (every distance so far 0) takes d^2 / d_m^2 as 0: K = 1.
  EXPECT_DOUBLE_EQ(episodic_interest(d2, 2, 0.0, p), 1.0 / std::sqrt(2.0 + 0.001));
  // Far neighbours give little: K = eps / (100 + eps) each.
  const std::vector<float> far = {100.0f, 100.0f, 100.0f};
  EXPECT_DOUBLE_EQ(episodic_interest(far, 3, 1.0, p), 1.0 / std::sqrt(3 * 0.001 / (100.0 + 0.001) + 0.001));
}

TEST(EpisodicSignal, AViewMetAgainInTheTrialIsLessInterestingAndATrialStartForgetsIt) {
  Episodic e;
  Rng rng(3);
  const std::vector<float> a = random_image(rng), b = random_image(rng);
  const Feedback first = e.step(a, b);
  EXPECT_DOUBLE_EQ(first.interest, 1.0 / std::sqrt(0.001));  // the leg's memory is empty
  double last = first.interest;
  for (int t = 0; t < 20; ++t) last = e.step(a, b).interest;
  EXPECT_LT(last, 0.5 * first.interest);
  e.signal->begin_trial();
  EXPECT_DOUBLE_EQ(e.step(a, b).interest, 1.0 / std::sqrt(0.001));
}

TEST(EpisodicSignal, ALegStartKeepsTheTrialsMemory) {
  Episodic e;
  Rng rng(3);
  const std::vector<float> a = random_image(rng), b = random_image(rng);
  const double first = e.step(a, b).interest;
  for (int t = 0; t < 20; ++t) e.step(a, b);
  e.signal->reset();  // the second leg: b's features are in the memory
  EXPECT_LT(e.step(a, b).interest, 0.5 * first);
}

TEST(EpisodicSignal, InterestIsFiniteAndPositiveOnRandomImages) {
  Episodic e;
  Rng rng(5);
  std::vector<float> prev = random_image(rng);
  for (int t = 0; t < 600; ++t) {
    if (t % 150 == 0) e.signal->begin_trial();
    const std::vector<float> s = random_image(rng);
    const Feedback fb = e.step(prev, s, static_cast<int>(rng.uniform() * 9));
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GT(fb.interest, 0.0) << t;
    ASSERT_LE(fb.interest, 1.0 / std::sqrt(0.001) + 1e-9) << t;
    ASSERT_TRUE(fb.r >= -1 && fb.r <= 1);
    prev = s;
  }
}

TEST(EpisodicSignal, ItsStepDoesNotAllocate) {
  EpisodicSignalParams p;
  p.memory = 50;  // full: the ring replaces the oldest
  Episodic e(p);
  Rng rng(6);
  std::vector<std::vector<float>> images;
  for (int i = 0; i < 8; ++i) images.push_back(random_image(rng));
  for (int t = 0; t < 60; ++t) e.step(images[t % 8], images[(t + 1) % 8]);
  const long before = autotelic::testing_support::allocations();
  for (int t = 0; t < 100; ++t) e.step(images[t % 8], images[(t + 3) % 8], t % 9);
  e.signal->begin_trial();
  e.step(images[0], images[1]);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(EpisodicSignal, RestoringItsStateContinuesTheSameSteps) {
  Episodic a;
  Rng rng(8);
  std::vector<std::vector<float>> images;
  for (int i = 0; i < 12; ++i) images.push_back(random_image(rng));
  for (int t = 0; t < 40; ++t) a.step(images[t % 12], images[(t + 5) % 12], t % 9);
  const std::string state = saved(*a.signal);
  Episodic b;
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

TEST(EpisodicSignal, RestoreRefusesTruncatedBytesAndKeepsItsState) {
  Episodic a;
  Rng rng(9);
  std::vector<float> prev = random_image(rng);
  for (int t = 0; t < 20; ++t) {  // a state unlike a fresh signal's: trained networks, a memory, counts
    const std::vector<float> s = random_image(rng);
    a.step(prev, s, t % 9);
    prev = s;
  }
  const std::string state = saved(*a.signal);
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, state.size() / 2, state.size() - 1}) {
    Episodic b;
    const std::string before = saved(*b.signal);
    ByteReader in(std::string_view(state).substr(0, cut));
    EXPECT_NE(b.signal->restore(in), "") << cut;
    EXPECT_EQ(saved(*b.signal), before) << cut;
  }
}
