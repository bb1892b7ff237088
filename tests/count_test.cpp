// The count signal (learn/signals/count.hpp): 1 / sqrt(visits) of the image's SimHash code, through the
// Signal interface. SimHash and the counts themselves are tested in features_test.cpp.

#include "autotelic/learn/signals/count.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/features.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

struct Count {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Count(const SignalParams& p = params_at_0_3(), std::uint64_t seed = 1)
      : signal(make_signal("count", p, seed)) {}
  Feedback step(const std::vector<float>& s) { return signal->step({s, kNothing, kNothing, 4}, map); }
};

}  // namespace

TEST(CountSignal, TheInterestIsOneOverTheRootOfTheVisits) {
  EXPECT_EQ(count_interest(1), 1.0);
  EXPECT_EQ(count_interest(4), 0.5);
  EXPECT_EQ(count_interest(100), 0.1);
}

TEST(CountSignal, AnImageSeenForTheFourthTimeGivesAHalf) {
  Count count;
  const std::vector<float> s = square(10, 2);
  EXPECT_EQ(count.step(s).interest, 1.0);
  EXPECT_EQ(count.step(s).interest, 1.0 / std::sqrt(2.0));
  EXPECT_EQ(count.step(s).interest, 1.0 / std::sqrt(3.0));
  EXPECT_EQ(count.step(s).interest, 0.5);
}

TEST(CountSignal, TheCountsSpanLegs) {
  Count count;
  const std::vector<float> s = square(20, 5);
  count.step(s);
  count.signal->reset();
  count.step(s);
  count.step(s);
  count.signal->reset();
  EXPECT_EQ(count.step(s).interest, 0.5);
}

TEST(CountSignal, CountsTheCodesOfItsSeedsProjection) {
  // The same projection drawn by hand from the count stream, the same counts kept by hand.
  SignalParams p = params_at_0_3();
  p.count.bits = 6;  // few enough codes that many images share one
  Count count(p, 9);
  Rng init(9, Stream::kCount), rng(10);
  const SimHash h = make_simhash(kWidth * kHeight, 6, init);
  CodeCounts n = make_code_counts(6);
  int shared = 0;
  for (int t = 0; t < 500; ++t) {
    const std::vector<float> s = sparse_image(rng);
    const std::uint32_t visits = count_visit(n, simhash(h, s));
    shared += visits > 1;
    ASSERT_EQ(count.step(s).interest, 1.0 / std::sqrt(static_cast<double>(visits))) << t;
  }
  EXPECT_GT(shared, 400);
}

TEST(CountSignal, InterestIsInZeroToOneOnManyRandomImages) {
  Count count;
  Rng rng(11);
  int below_one = 0;
  for (int t = 0; t < 2000; ++t) {
    const Feedback fb = count.step(sparse_image(rng));
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GT(fb.interest, 0.0) << t;
    ASSERT_LE(fb.interest, 1.0) << t;
    below_one += fb.interest < 1.0;
  }
  EXPECT_GT(below_one, 0);  // 2000 images on 65536 codes: some share one
}

TEST(CountSignal, RareCodesAreRewardedAndFrequentOnesPunished) {
  SignalParams p = params_at_0_3();
  p.comparison.rate = 0.1;
  Count count(p);
  const std::vector<float> often = square(10, 2);
  for (int t = 0; t < 50; ++t) count.step(often);
  EXPECT_EQ(count.step(square(30, 6)).r, 1);  // a new code: 1, far above a baseline near 1 / sqrt(50)
  EXPECT_EQ(count.step(often).r, -1);
}

TEST(CountSignal, StepDoesNotAllocate) {
  Count count;
  Rng rng(12);
  std::vector<std::vector<float>> images;
  for (int t = 0; t < 100; ++t) images.push_back(sparse_image(rng));
  const long before = autotelic::testing_support::allocations();
  for (const std::vector<float>& s : images) count.step(s);
  count.signal->reset();
  count.step(images[0]);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(CountSignal, ARestoredSignalGoesOnAsTheSavedOne) {
  Count a(params_at_0_3(), 3);
  Rng rng(13);
  std::vector<std::vector<float>> images;
  for (int t = 0; t < 30; ++t) images.push_back(sparse_image(rng));
  for (int t = 0; t < 300; ++t) a.step(images[static_cast<std::size_t>(rng.uniform() * 30)]);
  const std::string bytes = saved(*a.signal);
  Count b(params_at_0_3(), 3);
  ByteReader in(bytes);
  ASSERT_EQ(b.signal->restore(in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(saved(*b.signal), bytes);
  for (int t = 0; t < 100; ++t) {
    const std::vector<float>& s = images[static_cast<std::size_t>(rng.uniform() * 30)];
    const Feedback fa = a.step(s), fb = b.step(s);
    ASSERT_EQ(fa.interest, fb.interest) << t;
    ASSERT_EQ(fa.r, fb.r) << t;
    ASSERT_EQ(fa.tau, fb.tau) << t;
  }
  EXPECT_EQ(saved(*a.signal), saved(*b.signal));
}

TEST(CountSignal, RestoreRefusesTruncatedBytes) {
  Count a;
  a.step(square(10, 2));
  a.step(square(12, 2));
  const std::string bytes = saved(*a.signal);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    Count b;
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(b.signal->restore(in), "") << n << " of " << bytes.size();
  }
}

TEST(CountSignal, RestoreRefusesTheCountsOfAnotherCodeLength) {
  Count a;
  a.step(square(10, 2));
  SignalParams p = params_at_0_3();
  p.count.bits = 8;
  Count b(p);
  const std::string bytes = saved(*a.signal);
  ByteReader in(bytes);
  EXPECT_NE(b.signal->restore(in), "");
}

TEST(CountSignal, WritesTheErrorMapOnTheScalarRoute) {
  Count count;
  count.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, count.map);
  EXPECT_FLOAT_EQ(count.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(count.signal->map_info().kind, MapKind::kError);
  EXPECT_EQ(count.signal->route(), Route::kScalar);
  EXPECT_TRUE(find_signal("count")->camera_only);
}

TEST(CountSignal, ReadsAnImageOfTheCamerasSize) {
  SignalParams p = params_at_0_3();
  p.count.inputs = 100;  // a 20 x 5 camera
  const std::unique_ptr<Signal> signal = make_signal("count", p, 1);
  Rng rng(14);
  std::vector<float> s(100), s_prev(100), p_prev(100, 0.0f), map(100);
  for (int t = 0; t < 20; ++t) {
    s_prev = s;
    for (float& v : s) v = static_cast<float>(rng.uniform());
    const Feedback fb = signal->step({s, p_prev, s_prev, t % 9}, map);
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
  }
  EXPECT_EQ(map, s);
}
