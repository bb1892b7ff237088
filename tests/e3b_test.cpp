// The e3b signal (learn/signals/e3b.hpp): the elliptical episodic bonus on hand-made features, and the
// signal on its own ICM networks through the Signal interface.

#include "autotelic/learn/signals/e3b.hpp"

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

constexpr double kRelTol = 1e-12;  // double rounding of a few dozen rank-1 updates

double norm2(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += static_cast<double>(x) * x;
  return s;
}

struct E3b {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit E3b(const SignalParams& p = params_at_0_3(), std::uint64_t seed = 1)
      : signal(make_signal("e3b", p, seed)) {}
  Feedback step(const std::vector<float>& s_prev, int level, const std::vector<float>& s) {
    return signal->step({s, kNothing, s_prev, level}, map);
  }
};

std::string saved(const EllipticalBonus& b) {
  ByteWriter out;
  save_elliptical(b, out);
  return out.bytes();
}

bool same(const Feedback& a, const Feedback& b) {
  return a.r == b.r && a.tau == b.tau && a.interest == b.interest;
}

}  // namespace

TEST(EllipticalBonus, AFeatureSeenNTimesGetsItsNormOverRidgePlusNTimesItsNorm) {
  for (const double ridge : {0.1, 1.0, 3.0}) {
    EllipticalBonus b = make_elliptical_bonus(4, ridge);
    const std::vector<float> phi = {1.0f, -2.0f, 0.5f, 0.0f};  // |phi|^2 = 5.25
    for (int n = 0; n < 20; ++n) {
      const double expected = 5.25 / (ridge + n * 5.25);
      EXPECT_NEAR(elliptical_bonus(b, phi), expected, kRelTol * expected) << ridge << " " << n;
      elliptical_add(b, phi);
    }
  }
}

TEST(EllipticalBonus, AnOrthogonalFeatureKeepsItsFreshBonus) {
  EllipticalBonus b = make_elliptical_bonus(3, 0.1);
  const std::vector<float> x = {1.0f, 1.0f, 0.0f}, y = {1.0f, -1.0f, 2.0f};  // x . y = 0
  for (int n = 0; n < 5; ++n) elliptical_add(b, x);
  EXPECT_NEAR(elliptical_bonus(b, y), 6.0 / 0.1, kRelTol * 60.0);
  EXPECT_NEAR(elliptical_bonus(b, x), 2.0 / (0.1 + 5 * 2.0), kRelTol);
}

TEST(EllipticalBonus, TwoFeaturesMatchTheInverseOfTheirTwoByTwoCovariance) {
  // C = ridge I + a a^T + c c^T on the plane: C^-1 by hand from its determinant.
  EllipticalBonus b = make_elliptical_bonus(2, 0.5);
  const std::vector<float> a = {1.0f, 0.0f}, c = {1.0f, 1.0f}, q = {0.5f, -1.5f};
  elliptical_add(b, a);
  elliptical_add(b, c);
  const double c00 = 0.5 + 1 + 1, c01 = 1, c11 = 0.5 + 1, det = c00 * c11 - c01 * c01;
  const double expected = (c11 * 0.25 - 2 * c01 * 0.5 * -1.5 + c00 * 2.25) / det;
  EXPECT_NEAR(elliptical_bonus(b, q), expected, kRelTol * expected);
}

TEST(EllipticalBonus, ResetForgetsEveryFeature) {
  EllipticalBonus b = make_elliptical_bonus(4, 0.1);
  const std::string fresh = saved(b);
  const std::vector<float> phi = {0.3f, 0.1f, -0.7f, 2.0f};
  for (int n = 0; n < 7; ++n) elliptical_add(b, phi);
  EXPECT_NE(saved(b), fresh);
  elliptical_reset(b);
  EXPECT_EQ(saved(b), fresh);
  EXPECT_NEAR(elliptical_bonus(b, phi), norm2(phi) / 0.1, kRelTol * norm2(phi) / 0.1);
}

TEST(EllipticalBonus, RestoreRefusesTruncatedBytesAndOtherSizes) {
  EllipticalBonus b = make_elliptical_bonus(4, 0.1), other = make_elliptical_bonus(5, 0.1);
  elliptical_add(b, std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f});
  const std::string bytes = saved(b);
  EllipticalBonus fresh = make_elliptical_bonus(4, 0.1);
  const std::string before = saved(fresh);
  for (std::size_t cut :
       {std::size_t{0}, std::size_t{3}, std::size_t{4}, std::size_t{50}, bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(restore_elliptical(fresh, in), "") << cut;
    EXPECT_EQ(saved(fresh), before) << cut;
  }
  ByteReader wrong(bytes);
  EXPECT_NE(restore_elliptical(other, wrong), "");
  ByteReader right(bytes);
  ASSERT_EQ(restore_elliptical(fresh, right), "");
  EXPECT_EQ(saved(fresh), bytes);
}

TEST(E3bSignal, TheInterestIsTheBonusOfTheFeaturesBeforeTheyJoinTheTrial) {
  const SignalParams p = params_at_0_3();
  E3b e3b(p, 3);
  Rng init(3, Stream::kE3b), rng(4);
  IcmNet mirror = make_icm(p.icm.net, init);  // the signal's own networks, drawn as it draws them
  EllipticalBonus bonus = make_elliptical_bonus(p.icm.net.features, p.e3b.ridge);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 60; ++t) {
    const std::vector<float> s = sparse_image(rng);
    icm_observe(mirror, s_prev, t % 9, s);
    const double expected = elliptical_bonus(bonus, mirror.phi);
    if (t == 0) {
      EXPECT_NEAR(expected, norm2(mirror.phi) / 0.1, kRelTol * expected);
    }
    elliptical_add(bonus, mirror.phi);
    ASSERT_EQ(e3b.step(s_prev, t % 9, s).interest, expected) << t;
    s_prev = s;
  }
}

TEST(E3bSignal, TheBonusLiesBetweenZeroAndTheFreshBonusOverManyRandomImages) {
  const SignalParams p = params_at_0_3();
  E3b e3b(p, 5);
  Rng init(5, Stream::kE3b), rng(6);
  IcmNet mirror = make_icm(p.icm.net, init);  // gives each step's phi
  std::vector<float> s_prev = sparse_image(rng);
  int reinforced = 0;
  for (int t = 0; t < 3000; ++t) {
    if (t % 1000 == 0) e3b.signal->begin_trial();  // trials of a thousand steps
    const std::vector<float> s = sparse_image(rng);
    const int level = static_cast<int>(rng.uniform() * 9);
    icm_observe(mirror, s_prev, level, s);
    const double fresh = norm2(mirror.phi) / p.e3b.ridge;
    const Feedback fb = e3b.step(s_prev, level, s);
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GT(fb.interest, 0.0) << t;
    ASSERT_LE(fb.interest, fresh * (1 + kRelTol)) << t;
    reinforced += fb.r != 0;
    s_prev = s;
  }
  EXPECT_GT(reinforced, 1500);
}

TEST(E3bSignal, ATrialStartForgetsTheTrialsFeaturesButNotTheNetworks) {
  const SignalParams p = params_at_0_3();
  E3b e3b(p, 7);
  Rng init(7, Stream::kE3b), rng(8);
  IcmNet mirror = make_icm(p.icm.net, init);  // trained alongside, never reset
  const std::vector<float> a = sparse_image(rng);
  double first = 0.0, last = 0.0;
  for (int t = 0; t < 30; ++t) {
    icm_observe(mirror, a, 4, a);
    last = e3b.step(a, 4, a).interest;
    if (t == 0) first = last;
  }
  EXPECT_LT(last, first / 10);  // the same view over and over within a trial
  e3b.signal->begin_trial();
  icm_observe(mirror, a, 4, a);
  // A fresh C, and phi(a) from the networks trained over the last trial.
  const double expected = norm2(mirror.phi) / p.e3b.ridge;
  EXPECT_NEAR(e3b.step(a, 4, a).interest, expected, kRelTol * expected);
}

TEST(E3bSignal, ALegStartKeepsTheTrialsFeatures) {
  const SignalParams p = params_at_0_3();
  E3b e3b(p, 7);
  Rng rng(8);
  const std::vector<float> a = sparse_image(rng);
  double first = 0.0;
  for (int t = 0; t < 30; ++t) {
    const double interest = e3b.step(a, 4, a).interest;
    if (t == 0) first = interest;
  }
  e3b.signal->reset();  // the second leg: the view is not new
  EXPECT_LT(e3b.step(a, 4, a).interest, first / 10);
}

TEST(E3bSignal, StepDoesNotAllocate) {
  E3b e3b;
  Rng rng(8);
  const std::vector<float> a = sparse_image(rng), b = sparse_image(rng);
  e3b.step(a, 1, b);
  const long before = autotelic::testing_support::allocations();
  for (int t = 0; t < 20; ++t) e3b.step(t % 2 ? a : b, t % 9, t % 2 ? b : a);
  e3b.signal->begin_trial();
  e3b.step(a, 4, b);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(E3bSignal, RestoreIntoAFreshSignalGivesTheSameFeedbacksAndBytes) {
  E3b a;
  Rng rng(9);
  std::vector<float> s_prev = sparse_image(rng);
  for (int t = 0; t < 50; ++t) {  // mid-trial: C holds 50 features
    const std::vector<float> s = sparse_image(rng);
    a.step(s_prev, t % 9, s);
    s_prev = s;
  }
  const std::string bytes = saved(*a.signal);
  E3b b(params_at_0_3(), 2);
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

TEST(E3bSignal, RestoreRefusesTruncatedBytesAndKeepsItsState) {
  E3b a;
  Rng rng(10);
  const std::vector<float> x = sparse_image(rng), y = sparse_image(rng);
  a.step(x, 6, y);
  a.step(y, 2, x);
  const std::string bytes = saved(*a.signal);
  E3b b(params_at_0_3(), 2);
  const std::string before = saved(*b.signal);
  for (std::size_t cut : {std::size_t{0}, std::size_t{9}, std::size_t{17}, std::size_t{30}, bytes.size() / 2,
                          bytes.size() - 8 * 32 * 32 - 2, bytes.size() - 100, bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    EXPECT_NE(b.signal->restore(in), "") << cut;
    EXPECT_EQ(saved(*b.signal), before) << cut;
  }
}

TEST(E3bSignal, TauIsTheBoredomRuleAndTheMapIsTheError) {
  E3b e3b;
  EXPECT_EQ(e3b.step(kNothing, 4, kNothing).tau, 100.0);
  const Feedback fb = e3b.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, e3b.map);
  EXPECT_EQ(fb.tau, 0.0);
  EXPECT_FLOAT_EQ(e3b.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(e3b.signal->map_info().kind, MapKind::kError);
  EXPECT_EQ(e3b.signal->route(), Route::kScalar);
  EXPECT_EQ(e3b.signal->name(), "e3b");
  const SignalEntry* e = find_signal("e3b");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->camera_only);
}

TEST(E3bSignal, TheRidgeKeySetsTheFreshBonus) {
  SignalParams p = params_at_0_3();
  p.e3b.ridge = 2.0;
  E3b e3b(p, 3);
  Rng init(3, Stream::kE3b), rng(4);
  IcmNet mirror = make_icm(p.icm.net, init);
  const std::vector<float> s_prev = sparse_image(rng), s = sparse_image(rng);
  icm_observe(mirror, s_prev, 0, s);
  const double expected = norm2(mirror.phi) / 2.0;
  EXPECT_NEAR(e3b.step(s_prev, 0, s).interest, expected, kRelTol * expected);
}
