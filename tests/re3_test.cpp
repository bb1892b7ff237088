// The re3 signal (learn/signals/re3.hpp): log(1 + the distance of a fixed random encoding of the image to its
// k-th nearest kept one), through the Signal interface. The memory itself is tested in features_test.cpp.

#include "autotelic/learn/signals/re3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/features.hpp"
#include "autotelic/learn/mlp.hpp"
#include "signal_test_support.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using autotelic::core::Stream;
using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

SignalParams with(int k, int memory) {
  SignalParams p = params_at_0_3();
  p.re3.k = k;
  p.re3.memory = memory;
  return p;
}

struct Re3 {
  std::unique_ptr<Signal> signal;
  std::vector<float> map = std::vector<float>(kWidth * kHeight);
  explicit Re3(const SignalParams& p = params_at_0_3(), std::uint64_t seed = 1)
      : signal(make_signal("re3", p, seed)) {}
  Feedback step(const std::vector<float>& s) { return signal->step({s, kNothing, kNothing, 4}, map); }
};

// A memory of three known encodings in the plane: (0, 0), (3, 4) and (6, 8), 0, 5 and 10 from the origin.
VectorMemory three_known() {
  VectorMemory m = make_vector_memory(2, 10);
  for (const std::vector<float>& v :
       {std::vector<float>{3, 4}, std::vector<float>{0, 0}, std::vector<float>{6, 8}})
    memory_add(m, v);
  return m;
}

}  // namespace

TEST(Re3Interest, IsTheLogOfOnePlusTheDistanceToTheKthNearest) {
  VectorMemory m = three_known();
  std::vector<float> scratch(5);
  const std::vector<float> origin = {0, 0};
  EXPECT_EQ(re3_interest(m, origin, 1, scratch), 0.0);
  EXPECT_EQ(re3_interest(m, origin, 2, scratch), std::log1p(5.0));
  EXPECT_EQ(re3_interest(m, origin, 3, scratch), std::log1p(10.0));
  EXPECT_EQ(re3_interest(m, std::vector<float>{6, 8}, 2, scratch), std::log1p(5.0));
}

TEST(Re3Interest, WithFewerThanKStoredIsTheFarthestAndWithNoneZero) {
  VectorMemory m = three_known();
  std::vector<float> scratch(5);
  EXPECT_EQ(re3_interest(m, std::vector<float>{0, 0}, 5, scratch), std::log1p(10.0));
  memory_clear(m);
  EXPECT_EQ(re3_interest(m, std::vector<float>{0, 0}, 3, scratch), 0.0);
}

TEST(Re3Signal, ReadsItsSeedsEncoderAgainstTheEncodingsBefore) {
  // The same encoder drawn by hand from the re3 stream, the same memory kept by hand.
  const SignalParams p = with(3, 20);
  Re3 re3(p, 7);
  Rng init(7, Stream::kRe3), rng(8);
  Mlp encoder = make_mlp(kWidth * kHeight, kRe3EncoderHidden, p.re3.features, 1.0, init);
  VectorMemory m = make_vector_memory(p.re3.features, 20);
  std::vector<float> scratch(3);
  for (int t = 0; t < 60; ++t) {
    const std::vector<float> s = sparse_image(rng);
    mlp_forward(encoder, s);
    const double expected = re3_interest(m, encoder.y, 3, scratch);
    memory_add(m, encoder.y);
    ASSERT_EQ(re3.step(s).interest, expected) << t;
    if (t == 0) {
      EXPECT_EQ(expected, 0.0);
    } else {
      EXPECT_GT(expected, 0.0);
    }
  }
}

TEST(Re3Signal, AnImageSeenOnceBeforeIsAtDistanceZeroForKOne) {
  Re3 re3(with(1, 100));
  EXPECT_EQ(re3.step(square(10, 2)).interest, 0.0);  // an empty memory
  EXPECT_GT(re3.step(square(30, 6)).interest, 0.0);
  EXPECT_EQ(re3.step(square(10, 2)).interest, 0.0);
}

TEST(Re3Signal, KeepsOnlyTheLastEncodings) {
  Re3 re3(with(1, 1));
  re3.step(square(10, 2));
  const double apart = re3.step(square(30, 6)).interest;  // against the first
  EXPECT_GT(apart, 0.0);
  EXPECT_EQ(re3.step(square(10, 2)).interest, apart);  // the first forgotten: against the second
}

TEST(Re3Signal, TheMemorySpansLegs) {
  Re3 re3(with(1, 100));
  re3.step(square(10, 2));
  re3.signal->reset();
  EXPECT_EQ(re3.step(square(10, 2)).interest, 0.0);
}

TEST(Re3Signal, InterestIsFiniteAndNonNegativeOnManyRandomImages) {
  Re3 re3;
  Rng rng(9);
  double sum = 0.0;
  for (int t = 0; t < 3000; ++t) {  // past the memory's 1000: the ring turns
    const Feedback fb = re3.step(sparse_image(rng));
    ASSERT_TRUE(std::isfinite(fb.interest)) << t;
    ASSERT_GE(fb.interest, 0.0) << t;
    sum += fb.interest;
  }
  EXPECT_GT(sum, 0.0);
}

TEST(Re3Signal, StepDoesNotAllocate) {
  Re3 re3(with(3, 50));
  Rng rng(10);
  std::vector<std::vector<float>> images;
  for (int t = 0; t < 120; ++t) images.push_back(sparse_image(rng));
  const long before = autotelic::testing_support::allocations();
  for (const std::vector<float>& s : images) re3.step(s);
  re3.signal->reset();
  re3.step(images[0]);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}

TEST(Re3Signal, ARestoredSignalGoesOnAsTheSavedOne) {
  for (int steps : {2, 80}) {  // the memory part full, then turned round
    const SignalParams p = with(3, 50);
    Re3 a(p, 3);
    Rng rng(11);
    for (int t = 0; t < steps; ++t) a.step(sparse_image(rng));
    const std::string bytes = saved(*a.signal);
    Re3 b(p, 3);
    ByteReader in(bytes);
    ASSERT_EQ(b.signal->restore(in), "") << steps;
    EXPECT_EQ(in.remaining(), 0u);
    EXPECT_EQ(saved(*b.signal), bytes);
    for (int t = 0; t < 100; ++t) {
      const std::vector<float> s = sparse_image(rng);
      const Feedback fa = a.step(s), fb = b.step(s);
      ASSERT_EQ(fa.interest, fb.interest) << t;
      ASSERT_EQ(fa.r, fb.r) << t;
      ASSERT_EQ(fa.tau, fb.tau) << t;
    }
    EXPECT_EQ(saved(*a.signal), saved(*b.signal));
  }
}

TEST(Re3Signal, RestoreRefusesTruncatedBytesAndAnotherMemorySize) {
  const SignalParams p = with(3, 5);
  Re3 a(p);
  a.step(square(10, 2));
  a.step(square(12, 2));
  const std::string bytes = saved(*a.signal);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    Re3 b(p);
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(b.signal->restore(in), "") << n << " of " << bytes.size();
  }
  Re3 other(with(3, 6));
  ByteReader in(bytes);
  EXPECT_NE(other.signal->restore(in), "");
}

TEST(Re3Signal, WritesTheErrorMapOnTheScalarRoute) {
  Re3 re3;
  re3.signal->step({grid({{3, 3}}), grid({{3, 3}}, 0.25f), kNothing, 4}, re3.map);
  EXPECT_FLOAT_EQ(re3.map[3 * kWidth + 3], 0.75f);
  EXPECT_EQ(re3.signal->map_info().kind, MapKind::kError);
  EXPECT_EQ(re3.signal->route(), Route::kScalar);
  EXPECT_TRUE(find_signal("re3")->camera_only);
}

TEST(Re3Signal, ReadsAnImageOfTheCamerasSize) {
  SignalParams p = params_at_0_3();
  p.re3.inputs = 100;  // a 20 x 5 camera
  const std::unique_ptr<Signal> signal = make_signal("re3", p, 1);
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
