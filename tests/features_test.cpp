// What the field's curiosity signals share (learn/features.hpp): SimHash codes, visit counts of codes, and a
// ring memory of vectors with the squared distances to a query's nearest ones.

#include "autotelic/learn/features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using namespace autotelic::learn;

namespace {

// A projection written by hand: 2 bits on 3 values, rows (1, -1, 0) and (0, 0, 1).
SimHash tiny_hash() {
  SimHash h;
  h.dim = 3;
  h.bits = 2;
  h.a = {1.0f, -1.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  return h;
}

std::vector<float> random_vector(Rng& rng, int dim) {
  std::vector<float> v(static_cast<std::size_t>(dim));
  for (float& x : v) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  return v;
}

// The squared distance as nearest_d2 documents it: in float, in increasing index order.
float d2_of(const std::vector<float>& q, const std::vector<float>& v) {
  float s = 0.0f;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const float d = q[i] - v[i];
    s += d * d;
  }
  return s;
}

template <class T, class Save>
std::string saved(const T& t, Save save) {
  ByteWriter out;
  save(t, out);
  return out.bytes();
}

std::string saved_counts(const CodeCounts& c) { return saved(c, save_counts); }
std::string saved_memory(const VectorMemory& m) { return saved(m, save_memory); }

}  // namespace

TEST(SimHash, SetsTheBitsOfTheRowsWithAPositiveDotProduct) {
  const SimHash h = tiny_hash();
  EXPECT_EQ(simhash(h, std::vector<float>{2, 1, 5}), 3u);   // 1 > 0 and 5 > 0
  EXPECT_EQ(simhash(h, std::vector<float>{1, 2, 1}), 2u);   // -1, then 1
  EXPECT_EQ(simhash(h, std::vector<float>{3, 1, -1}), 1u);  // 2, then -1
  EXPECT_EQ(simhash(h, std::vector<float>{1, 2, -1}), 0u);  // -1 and -1
}

TEST(SimHash, AZeroDotProductGivesA0Bit) { EXPECT_EQ(simhash(tiny_hash(), std::vector<float>{1, 1, 0}), 0u); }

TEST(SimHash, TheProjectionIsDrawnInStorageOrder) {
  Rng init(3), again(3);
  const SimHash h = make_simhash(5, 4, init);
  ASSERT_EQ(h.a.size(), 20u);
  for (float v : h.a) EXPECT_EQ(v, static_cast<float>(again.normal()));
}

TEST(SimHash, CodesStayWithinTheirBitsAndNearVectorsShareMostBits) {
  Rng init(4), rng(5);
  const SimHash h = make_simhash(40, 12, init);
  int differing_bits = 0;
  for (int t = 0; t < 200; ++t) {
    std::vector<float> x = random_vector(rng, 40), y = x;
    for (float& v : y) v += static_cast<float>(rng.uniform(-0.01, 0.01));
    const std::uint32_t a = simhash(h, x), b = simhash(h, y);
    ASSERT_LT(a, 1u << 12);
    differing_bits += std::popcount(a ^ b);
  }
  EXPECT_LT(differing_bits, 200 * 12 / 20);  // the angle between x and y is about 1 degree
}

TEST(CodeCounts, CountVisitReturnsTheCountThisVisitIncluded) {
  CodeCounts c = make_code_counts(4);
  EXPECT_EQ(count_visit(c, 5), 1u);
  EXPECT_EQ(count_visit(c, 5), 2u);
  EXPECT_EQ(count_visit(c, 9), 1u);
  EXPECT_EQ(count_visit(c, 5), 3u);
  EXPECT_EQ(c.n[5], 3u);
  EXPECT_EQ(c.n[9], 1u);
  EXPECT_EQ(c.touched, (std::vector<std::uint32_t>{5, 9}));
}

TEST(CodeCounts, SaturatesAtTheLargestCount) {
  CodeCounts c = make_code_counts(2);
  constexpr std::uint32_t kMax = std::numeric_limits<std::uint32_t>::max();
  count_visit(c, 1);
  c.n[1] = kMax - 1;
  EXPECT_EQ(count_visit(c, 1), kMax);
  EXPECT_EQ(count_visit(c, 1), kMax);
}

TEST(CodeCounts, ClearResetsTheTouchedCodesAndCountingStartsAgain) {
  CodeCounts c = make_code_counts(3);
  count_visit(c, 2);
  count_visit(c, 2);
  count_visit(c, 7);
  clear_counts(c);
  EXPECT_EQ(c.n, std::vector<std::uint32_t>(8, 0));
  EXPECT_TRUE(c.touched.empty());
  EXPECT_EQ(count_visit(c, 7), 1u);
  EXPECT_EQ(c.touched, (std::vector<std::uint32_t>{7}));
}

TEST(CodeCounts, ClearTouchesOnlyTheCodesSeen) {
  CodeCounts c = make_code_counts(3);
  count_visit(c, 1);
  c.n[6] = 5;  // a counter set behind the table's back: not among the touched, so a clear leaves it
  clear_counts(c);
  EXPECT_EQ(c.n[1], 0u);
  EXPECT_EQ(c.n[6], 5u);
}

TEST(CodeCounts, SaveAndRestoreRoundTrip) {
  CodeCounts a = make_code_counts(6);
  Rng rng(8);
  for (int t = 0; t < 300; ++t) count_visit(a, static_cast<std::uint32_t>(rng.uniform() * 64));
  const std::string bytes = saved_counts(a);
  CodeCounts b = make_code_counts(6);
  ByteReader in(bytes);
  ASSERT_EQ(restore_counts(b, in), "");
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(b.n, a.n);
  EXPECT_EQ(b.touched, a.touched);
  EXPECT_EQ(saved_counts(b), bytes);
  for (std::uint32_t code = 0; code < 64; ++code) EXPECT_EQ(count_visit(b, code), count_visit(a, code));
}

TEST(CodeCounts, RestoreRefusesTruncatedBytesAndLeavesTheTableAlone) {
  CodeCounts a = make_code_counts(4);
  for (std::uint32_t code : {3u, 3u, 8u, 15u}) count_visit(a, code);
  const std::string bytes = saved_counts(a);
  CodeCounts b = make_code_counts(4);
  count_visit(b, 1);
  const std::string before = saved_counts(b);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(restore_counts(b, in), "") << n;
    EXPECT_EQ(saved_counts(b), before) << n;
  }
}

TEST(CodeCounts, RestoreRefusesOtherBitsAndBadCounts) {
  auto restored = [](int bits, std::int32_t saved_bits,
                     std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> entries,
                     std::uint64_t listed) {
    ByteWriter out;
    out.put<std::int32_t>(saved_bits);
    out.put<std::uint64_t>(listed);
    for (auto [code, count] : entries) {
      out.put(code);
      out.put(count);
    }
    CodeCounts c = make_code_counts(bits);
    ByteReader in(out.bytes());
    return restore_counts(c, in);
  };
  EXPECT_EQ(restored(3, 3, {{1, 2}, {4, 1}}, 2), "");
  EXPECT_NE(restored(3, 4, {{1, 2}}, 1), "");          // another code length
  EXPECT_NE(restored(3, 3, {{8, 2}}, 1), "");          // a code of 4 bits
  EXPECT_NE(restored(3, 3, {{1, 0}}, 1), "");          // a touched code never counted
  EXPECT_NE(restored(3, 3, {{1, 2}, {1, 3}}, 2), "");  // a code listed twice
  EXPECT_NE(restored(1, 1, {{0, 1}, {1, 1}}, 3), "");  // more codes listed than there are
}

TEST(VectorMemory, ANewVectorReplacesTheOldestWhenFull) {
  VectorMemory m = make_vector_memory(2, 3);
  const std::vector<std::vector<float>> v = {{0, 0}, {1, 0}, {0, 2}, {3, 3}};
  std::vector<float> out(3);
  for (int i = 0; i < 3; ++i) memory_add(m, v[i]);
  EXPECT_EQ(m.size, 3);
  EXPECT_EQ(nearest_d2(m, v[0], 1, out), 1);
  EXPECT_EQ(out[0], 0.0f);
  memory_add(m, v[3]);  // replaces (0, 0)
  EXPECT_EQ(m.size, 3);
  EXPECT_EQ(m.next, 1);
  ASSERT_EQ(nearest_d2(m, v[0], 3, out), 3);
  EXPECT_EQ(out[0], 1.0f);   // (1, 0)
  EXPECT_EQ(out[1], 4.0f);   // (0, 2)
  EXPECT_EQ(out[2], 18.0f);  // (3, 3)
}

TEST(VectorMemory, NearestGivesAtMostWhatIsStored) {
  VectorMemory m = make_vector_memory(1, 5);
  std::vector<float> out(4, -1.0f);
  EXPECT_EQ(nearest_d2(m, std::vector<float>{0}, 4, out), 0);
  memory_add(m, std::vector<float>{2});
  memory_add(m, std::vector<float>{-1});
  ASSERT_EQ(nearest_d2(m, std::vector<float>{0}, 4, out), 2);
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(out[1], 4.0f);
  EXPECT_EQ(out[2], -1.0f);  // beyond what was found: untouched
  memory_clear(m);
  EXPECT_EQ(nearest_d2(m, std::vector<float>{0}, 4, out), 0);
}

TEST(VectorMemory, NearestMatchesABruteForceSortOnRandomCases) {
  Rng rng(21);
  for (int c = 0; c < 200; ++c) {
    const int dim = 1 + static_cast<int>(rng.uniform() * 8);
    const int capacity = 1 + static_cast<int>(rng.uniform() * 30);
    const int added = static_cast<int>(rng.uniform() * 3 * capacity);
    const int k = static_cast<int>(rng.uniform() * (capacity + 3));
    VectorMemory m = make_vector_memory(dim, capacity);
    std::vector<std::vector<float>> all;
    for (int i = 0; i < added; ++i) {
      all.push_back(random_vector(rng, dim));
      memory_add(m, all.back());
    }
    const std::vector<float> q = random_vector(rng, dim);
    std::vector<float> expected;
    for (int i = std::max(0, added - capacity); i < added; ++i) expected.push_back(d2_of(q, all[i]));
    std::sort(expected.begin(), expected.end());
    expected.resize(std::min<std::size_t>(expected.size(), static_cast<std::size_t>(k)));
    std::vector<float> out(static_cast<std::size_t>(k));
    const int found = nearest_d2(m, q, k, out);
    ASSERT_EQ(found, static_cast<int>(expected.size())) << c;
    EXPECT_EQ(std::vector<float>(out.begin(), out.begin() + found), expected) << c;
  }
}

TEST(VectorMemory, SaveAndRestoreRoundTrip) {
  Rng rng(22);
  for (int added : {0, 3, 7, 12}) {
    VectorMemory a = make_vector_memory(4, 7);
    for (int i = 0; i < added; ++i) memory_add(a, random_vector(rng, 4));
    const std::string bytes = saved_memory(a);
    VectorMemory b = make_vector_memory(4, 7);
    ByteReader in(bytes);
    ASSERT_EQ(restore_memory(b, in), "") << added;
    EXPECT_EQ(in.remaining(), 0u);
    EXPECT_EQ(saved_memory(b), bytes);
    const std::vector<float> q = random_vector(rng, 4), v = random_vector(rng, 4);
    memory_add(a, v);
    memory_add(b, v);
    std::vector<float> out_a(7), out_b(7);
    ASSERT_EQ(nearest_d2(a, q, 7, out_a), nearest_d2(b, q, 7, out_b));
    EXPECT_EQ(out_a, out_b);
  }
}

TEST(VectorMemory, RestoreRefusesTruncatedBytesAndOtherSizes) {
  VectorMemory a = make_vector_memory(2, 3);
  memory_add(a, std::vector<float>{1, 2});
  const std::string bytes = saved_memory(a);
  VectorMemory b = make_vector_memory(2, 3);
  const std::string before = saved_memory(b);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(restore_memory(b, in), "") << n;
    EXPECT_EQ(saved_memory(b), before) << n;
  }
  for (auto [dim, capacity] : {std::pair{3, 3}, std::pair{2, 4}}) {
    VectorMemory other = make_vector_memory(dim, capacity);
    ByteReader in(bytes);
    EXPECT_NE(restore_memory(other, in), "") << dim << " x " << capacity;
  }
}

TEST(VectorMemory, RestoreRefusesABadPositionOrANonFiniteVector) {
  auto restored = [](std::int32_t size, std::int32_t next, float value) {
    ByteWriter out;
    for (std::int32_t v : {1, 3, size, next}) out.put<std::int32_t>(v);
    out.put_floats(std::vector<float>{value, 0, 0});
    VectorMemory m = make_vector_memory(1, 3);
    ByteReader in(out.bytes());
    return restore_memory(m, in);
  };
  EXPECT_EQ(restored(1, 1, 0.5f), "");
  EXPECT_EQ(restored(3, 2, 0.5f), "");
  EXPECT_NE(restored(1, 2, 0.5f), "");  // not full, yet the next slot is not after the last
  EXPECT_NE(restored(4, 0, 0.5f), "");
  EXPECT_NE(restored(-1, 0, 0.5f), "");
  EXPECT_NE(restored(3, 3, 0.5f), "");
  EXPECT_NE(restored(1, 1, std::numeric_limits<float>::quiet_NaN()), "");
  EXPECT_NE(restored(1, 1, std::numeric_limits<float>::infinity()), "");
}

TEST(Features, PerStepCallsDoNotAllocate) {
  Rng init(30), rng(31);
  const SimHash h = make_simhash(400, 16, init);
  CodeCounts c = make_code_counts(16);
  VectorMemory m = make_vector_memory(32, 50);
  std::vector<std::vector<float>> xs, ys;
  for (int t = 0; t < 120; ++t) {
    xs.push_back(random_vector(rng, 400));
    ys.push_back(random_vector(rng, 32));
  }
  std::vector<float> out(3);
  const long before = autotelic::testing_support::allocations();
  for (int t = 0; t < 120; ++t) {
    count_visit(c, simhash(h, xs[static_cast<std::size_t>(t)]));
    nearest_d2(m, ys[static_cast<std::size_t>(t)], 3, out);
    memory_add(m, ys[static_cast<std::size_t>(t)]);
  }
  clear_counts(c);
  memory_clear(m);
  EXPECT_EQ(autotelic::testing_support::allocations(), before);
}
