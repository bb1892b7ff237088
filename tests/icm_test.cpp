// The icm signal (learn/signals/icm.hpp): the intrinsic curiosity module through the Signal interface. The
// networks themselves are tested in icm_net_test.cpp.

#include "autotelic/learn/signals/icm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

// A bright bar 3 columns wide, its left column at `col`.
std::vector<float> bar(int col) {
  std::vector<float> g(kWidth * kHeight, 0.0f);
  for (int row = 0; row < kHeight; ++row) {
    for (int c = col; c < col + 3; ++c) g[row * kWidth + c] = 1.0f;
  }
  return g;
}

struct Icm {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Icm(const SignalParams& p = params_at_0_3(), std::uint64_t seed = 1)
      : signal(make_signal("icm", p, seed)) {}
  Feedback step(const std::vector<float>& s_prev, int level, const std::vector<float>& s) {
    return signal->step({s, kNothing, s_prev, level}, map);
  }
};

bool same(const Feedback& a, const Feedback& b) {
  return a.r == b.r && a.tau == b.tau && a.interest == b.interest;
}

}  // namespace

TEST(IcmSignal, TheInterestIsTheForwardModelsMissBeforeItLearns) {
  const SignalParams p = params_at_0_3();
  Icm icm(p, 3);
  Rng init(3, Stream::kIcm), rng(4);
  IcmNet mirror = make_icm(p.icm.net, init);  // the signal's own networks, drawn as it draws them
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 30; ++t) {
    const std::vector<float> s = sparse_image(rng);
    const int level = t % 9;
    const double expected = icm_observe(mirror, s_prev, level, s).forward;
    ASSERT_EQ(icm.step(s_prev, level, s).interest, expected) << t;
    s_prev = s;
  }
  ByteWriter out;
  save_icm(mirror, out);
  EXPECT_NE(saved(*icm.signal).find(out.bytes()), std::string::npos);  // the same networks after
}

TEST(IcmSignal, TheLevelTakenIsPartOfTheTransition) {
  Icm a, b;
  const std::vector<float> s_prev = bar(10), s = bar(12);
  EXPECT_NE(a.step(s_prev, 2, s).interest, b.step(s_prev, 6, s).interest);
}

TEST(IcmSignal, InterestFallsOnATransitionSeenAgainAndAgain) {
  Icm icm;
  const double first = icm.step(bar(10), 6, bar(12)).interest;
  double last = 0.0;  // slowly: the forward model's step is beta x the rate
  for (int t = 0; t < 1500; ++t) last = icm.step(bar(10), 6, bar(12)).interest;
  EXPECT_LT(last, first / 10);
}

TEST(IcmSignal, TheInterestIsFiniteAndNotNegativeOverManyRandomTransitions) {
  Icm icm;
  Rng rng(5);
  std::vector<float> s_prev = sparse_image(rng);
  int reinforced = 0;
  for (int t = 0; t < 2000; ++t) {
    const std::vector<float> s = sparse_image(rng);
    const Feedback fb = icm.step(s_prev, static_cast<int>(rng.uniform() * 9), s);
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
    reinforced += fb.r != 0;
    if (t % 300 == 299) icm.signal->reset();
    s_prev = s;
  }
  EXPECT_GT(reinforced, 1000);  // the scalar route turns it into reinforcement
}

TEST(IcmSignal, StepDoesNotAllocate) {
  Icm icm;
  Rng rng(6);
  const std::vector<float> a = sparse_image(rng), b = sparse_image(rng);
  icm.step(a, 1, b);
  const long before = autotelic::testing_support::allocations();
  for (int t = 0; t < 20; ++t) icm.step(t % 2 ? a : b, t % 9, t % 2 ? b : a);
  icm.signal->reset();
  icm.step(a, 4, b);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(IcmSignal, RestoreIntoAFreshSignalGivesTheSameFeedbacksAndBytes) {
  Icm a;
  Rng rng(7);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 50; ++t) {
    const std::vector<float> s = sparse_image(rng);
    a.step(s_prev, t % 9, s);
    s_prev = s;
  }
  const std::string bytes = saved(*a.signal);
  Icm b(params_at_0_3(), 2);  // other networks, overwritten by the restore
  ByteReader in(bytes);
  ASSERT_EQ(b.signal->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(*b.signal), bytes);
  for (int t = 0; t < 50; ++t) {
    const std::vector<float> s = sparse_image(rng);
    ASSERT_TRUE(same(a.step(s_prev, t % 9, s), b.step(s_prev, t % 9, s))) << t;
    ASSERT_EQ(a.map, b.map) << t;
    s_prev = s;
  }
  EXPECT_EQ(saved(*a.signal), saved(*b.signal));
}

TEST(IcmSignal, RestoreRefusesTruncatedBytesAndKeepsItsState) {
  Icm a;
  a.step(bar(10), 6, bar(12));
  a.step(bar(12), 6, bar(14));
  const std::string bytes = saved(*a.signal);
  Icm b(params_at_0_3(), 2);
  const std::string before = saved(*b.signal);
  for (std::size_t cut : {std::size_t{0}, std::size_t{9}, std::size_t{17}, std::size_t{30}, bytes.size() / 2,
                          bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(b.signal->restore(in), "") << cut;
    EXPECT_EQ(saved(*b.signal), before) << cut;
  }
}

TEST(IcmSignal, RestoreRefusesNetworksOfOtherSizes) {
  SignalParams other = params_at_0_3();
  other.icm.net.features = 16;
  Icm a(other), b;
  a.step(bar(10), 6, bar(12));
  const std::string state = saved(*a.signal);  // the reader reads it in place: it must outlive the reader
  ByteReader in(state);
  EXPECT_NE(b.signal->restore(in), "");
}

TEST(IcmSignal, TheNetworksAndTheBaselineSpanLegs) {
  Icm a, b;
  Rng rng(8);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 40; ++t) {
    const std::vector<float> s = sparse_image(rng);
    a.step(s_prev, t % 9, s);
    b.step(s_prev, t % 9, s);
    s_prev = s;
  }
  a.signal->reset();
  EXPECT_EQ(saved(*a.signal), saved(*b.signal));
  const std::vector<float> s = sparse_image(rng);
  EXPECT_TRUE(same(a.step(s_prev, 3, s), b.step(s_prev, 3, s)));
}

TEST(IcmSignal, SameSeedSameInterestsAndDifferentSeedDifferent) {
  auto interests = [](std::uint64_t seed) {
    Icm icm(params_at_0_3(), seed);
    Rng rng(9);  // the same images for every seed
    std::vector<double> out;
    std::vector<float> s_prev = sparse_image(rng);
    for (int t = 0; t < 20; ++t) {
      const std::vector<float> s = sparse_image(rng);
      out.push_back(icm.step(s_prev, t % 9, s).interest);
      s_prev = s;
    }
    return out;
  };
  EXPECT_EQ(interests(11), interests(11));
  const std::vector<double> a = interests(11), b = interests(12);
  for (int t = 0; t < 20; ++t) EXPECT_NE(a[t], b[t]) << t;
}

TEST(IcmSignal, TauIsTheBoredomRuleAndTheMapIsTheError) {
  Icm icm;
  EXPECT_EQ(icm.step(kNothing, 4, kNothing).tau, 100.0);
  const Feedback fb = icm.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, icm.map);
  EXPECT_EQ(fb.tau, 0.0);
  EXPECT_FLOAT_EQ(icm.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(icm.signal->map_info().kind, MapKind::kError);
  EXPECT_EQ(icm.signal->route(), Route::kScalar);
  EXPECT_EQ(icm.signal->name(), "icm");
}

TEST(IcmSignal, TheRegistryMarksItCameraOnly) {
  const SignalEntry* e = find_signal("icm");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->camera_only);
}
