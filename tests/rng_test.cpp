#include "autotelic/core/rng.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

using autotelic::core::Rng;
using autotelic::core::Stream;

TEST(Rng, SameSeedAndStreamGiveSameSequence) {
  Rng a(42, Stream::kMotor), b(42, Stream::kMotor);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StreamsOfOneSeedDiffer) {
  Rng a(42, Stream::kMotor), b(42, Stream::kNetworkInit);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += a.next_u64() == b.next_u64();
  EXPECT_EQ(equal, 0);
}

TEST(Rng, SwappedSeedAndStreamDoNotCollide) {
  Rng a(1, Stream::kMotor), b(2, Stream::kNetworkInit);
  EXPECT_NE(a.next_u64(), b.next_u64());
}

// Golden values pin the generator: a change here changes every run's results.
TEST(Rng, GoldenFirstDraws) {
  Rng r(0);
  EXPECT_EQ(r.next_u64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(r.next_u64(), 0xbf6e1f784956452aULL);
}

TEST(Rng, UniformMomentsMatchTheUnitInterval) {
  Rng r(7, Stream::kWorld);
  const int n = 200000;
  double sum = 0, sum_sq = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    sum += u;
    sum_sq += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double kTol = 0.005;
  EXPECT_NEAR(sum / n, 0.5, kTol);
  EXPECT_NEAR(sum_sq / n, 1.0 / 3.0, kTol);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
}

// normal() works out only the cosine; its value must be the bits of normal_pair's first, which the paper's
// runs and every random walker were made with.
TEST(Rng, NormalIsTheFirstOfAPairToTheBit) {
  Rng a(11, Stream::kWorld), b(11, Stream::kWorld);
  for (int i = 0; i < 1000000; ++i) {
    double x = 0.0, y = 0.0;
    a.normal_pair(x, y);
    const double n = b.normal();
    ASSERT_EQ(std::bit_cast<std::uint64_t>(n), std::bit_cast<std::uint64_t>(x)) << "draw " << i;
  }
  EXPECT_EQ(a.next_u64(), b.next_u64());
}
