// Learning progress over sliding histories of errors (learn/signals/progress.hpp): the running sums against
// a two-pass computation, and a history saved and restored.

#include "autotelic/learn/signals/progress.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

using autotelic::core::ByteReader;
using autotelic::core::ByteWriter;
using autotelic::core::Rng;
using namespace autotelic::learn;

namespace {

constexpr double kSumTol = 1e-9;  // running sums of floats in double against a fresh two-pass sum

// mean(e[window .. window + theta)) - mean(e[0 .. theta)) of `history` (oldest first), newest first.
double two_pass_progress(const std::vector<float>& history, ProgressWindow w) {
  const int n = static_cast<int>(history.size());
  auto e = [&](int k) { return static_cast<double>(history[n - 1 - k]); };  // k back from the newest
  double newest = 0.0, older = 0.0;
  for (int k = 0; k < w.theta; ++k) newest += e(k);
  for (int k = w.window; k < w.window + w.theta; ++k) older += e(k);
  return older / w.theta - newest / w.theta;
}

std::vector<float> random_errors(int count, Rng& rng) {
  std::vector<float> e(count);
  for (float& v : e) v = static_cast<float>(rng.uniform(0.0, 4.0));
  return e;
}

std::string saved(const ProgressHistories& h) {
  ByteWriter out;
  h.save(out);
  return out.bytes();
}

}  // namespace

TEST(ProgressHistories, ProgressIsTheTwoPassFallOfTheMeanOverLongRandomSequences) {
  const ProgressWindow windows[] = {{10, 20}, {1, 1}, {3, 7}, {20, 5}, {7, 3}, {1, 30}};
  for (const ProgressWindow w : windows) {
    constexpr int kCount = 3;
    ProgressHistories h(w, kCount);
    Rng rng(17);
    std::vector<std::vector<float>> history(kCount);
    for (int t = 0; t < 2000; ++t) {
      const std::vector<float> e = random_errors(kCount, rng);
      h.push(e);
      for (int i = 0; i < kCount; ++i) history[i].push_back(e[i]);
      if (t + 1 < w.length()) continue;
      for (int i = 0; i < kCount; ++i) {
        ASSERT_NEAR(h.progress(i), two_pass_progress(history[i], w), kSumTol)
            << "window " << w.window << " theta " << w.theta << " step " << t << " history " << i;
      }
    }
  }
}

TEST(ProgressHistories, NoProgressUntilFull) {
  const ProgressWindow w{4, 6};
  ProgressHistories h(w, 2);
  std::vector<float> out(2, -1.0f);
  for (int t = 0; t < w.length() - 1; ++t) {
    const float e[] = {10.0f - t, 3.0f};  // falling fast: progress would show at once
    h.push(e, out);
    EXPECT_FALSE(h.full()) << t;
    EXPECT_EQ(h.progress(0), 0.0) << t;
    EXPECT_EQ(out[0], 0.0f) << t;
    EXPECT_EQ(h.filled(), t + 1);
  }
  const float last[] = {0.0f, 3.0f};
  h.push(last, out);
  EXPECT_TRUE(h.full());
  EXPECT_GT(h.progress(0), 0.0);
  EXPECT_EQ(out[0], static_cast<float>(h.progress(0)));
  EXPECT_EQ(out[1], 0.0f);  // constant: no progress
}

TEST(ProgressHistories, AFallingErrorShowsItsFallAndARisingOneANegativeProgress) {
  const ProgressWindow w{2, 3};
  ProgressHistories h(w, 2);
  for (int t = 0; t < w.length(); ++t) {
    const float e[] = {static_cast<float>(10 - t), static_cast<float>(t)};
    h.push(e);
  }
  // Newest first 6, 7, 8, 9, 10: mean(e[2..5)) - mean(e[0..3)) = 9 - 7 for the falling one.
  EXPECT_NEAR(h.progress(0), 2.0, kSumTol);
  EXPECT_NEAR(h.progress(1), -2.0, kSumTol);
}

TEST(ProgressHistories, SaveAndRestoreGiveIdenticalLaterProgress) {
  const ProgressWindow w{10, 20};
  constexpr int kCount = 5;
  for (const int before : {0, 7, 29, 30, 47, 301}) {
    ProgressHistories a(w, kCount);
    Rng rng(5);
    for (int t = 0; t < before; ++t) a.push(random_errors(kCount, rng));
    const std::string bytes = saved(a);
    ProgressHistories b(w, kCount);
    ByteReader in(bytes);
    ASSERT_EQ(b.restore(in), "") << before;
    EXPECT_EQ(in.remaining(), 0u);
    EXPECT_EQ(saved(b), bytes) << before;
    for (int t = 0; t < 100; ++t) {
      const std::vector<float> e = random_errors(kCount, rng);
      a.push(e);
      b.push(e);
      EXPECT_EQ(a.filled(), b.filled());
      for (int i = 0; i < kCount; ++i) ASSERT_EQ(a.progress(i), b.progress(i)) << before << " " << t;
    }
    EXPECT_EQ(saved(a), saved(b)) << before;
  }
}

TEST(ProgressHistories, TruncatedOrBadBytesAreAnError) {
  const ProgressWindow w{3, 4};
  ProgressHistories a(w, 2);
  Rng rng(9);
  for (int t = 0; t < 12; ++t) a.push(random_errors(2, rng));
  const std::string bytes = saved(a);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ProgressHistories b(w, 2);
    ByteReader in(std::string_view(bytes).substr(0, n));
    EXPECT_NE(b.restore(in), "") << n << " of " << bytes.size();
  }
  std::string bad = bytes;
  bad[0] = 100;  // head beyond the ring
  ProgressHistories b(w, 2);
  ByteReader in(bad);
  EXPECT_NE(b.restore(in), "");
}
