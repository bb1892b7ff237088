// The signals by name (learn/signals/registry.hpp), and what every signal owes the interface.

#include "autotelic/learn/signals/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

TEST(MakeSignal, UnknownNameGivesNull) { EXPECT_EQ(make_signal("error-centroids", SignalParams{}), nullptr); }

TEST(MakeSignal, MakesEveryListedSignal) {
  const std::string names = signal_names();
  EXPECT_EQ(
      names,
      "error-centroid, error-magnitude-centroid, visual-centroid, progress-centroid, prediction-error, "
      "learning-progress, rnd, external-score, drives, icm, e3b, ride, episodic, count, re3, disagreement, "
      "mix");
  for (const char* name :
       {"error-centroid", "error-magnitude-centroid", "visual-centroid", "progress-centroid",
        "prediction-error", "learning-progress", "rnd", "external-score", "drives", "icm", "e3b", "ride",
        "episodic", "count", "re3", "disagreement", "mix"}) {
    const auto signal = make_signal(name, SignalParams{});
    ASSERT_NE(signal, nullptr) << name;
    EXPECT_EQ(signal->name(), name);
  }
}

TEST(MakeSignal, UsesTheGivenThreshold) {
  SignalParams p;
  p.centroid.error_threshold = 0.5;
  const auto signal = make_signal("error-centroid", p);
  std::vector<float> map(kWidth * kHeight);
  EXPECT_FALSE(signal->step({grid({{5, 5}}, 0.45f), kNothing, kNothing, 4}, map).centroid.present);
  EXPECT_TRUE(signal->step({grid({{5, 5}}, 0.55f), kNothing, kNothing, 4}, map).centroid.present);
}

TEST(Signal, StepDoesNotAllocate) {
  SignalParams p = params_at_0_3();
  p.rnd.warmup_steps = 1;  // rnd's training steps too
  for (const SignalEntry& e : signal_registry()) {
    const std::unique_ptr<Signal> signal = e.make(p, 1);
    std::vector<float> map(kWidth * kHeight);
    const std::vector<float> a = square(30, 2), b = square(25, 3);
    const long before = autotelic::testing_support::allocations();
    for (int t = 0; t < 40; ++t) {  // past progress-centroid's and learning-progress's full histories
      signal->step({a, kNothing, b, t % 9}, map);
      signal->step({b, a, a, 4}, map);
    }
    signal->reset();
    signal->step({kNothing, b, b, 4}, map);
    EXPECT_EQ(autotelic::testing_support::allocations(), before) << e.name;
  }
}

TEST(MakeSignal, TheRegistryListsEachNameOnceWithASummary) {
  std::string joined;
  for (const SignalEntry& e : signal_registry()) {
    EXPECT_FALSE(e.summary.empty()) << e.name;
    joined += (joined.empty() ? "" : ", ") + std::string(e.name);
  }
  EXPECT_EQ(joined, signal_names());
}

TEST(Signal, EveryStateSurvivesSaveAndRestoreBitForBit) {
  for (const SignalEntry& e : signal_registry()) {
    Driver a(std::string(e.name).c_str());
    const std::vector<float> s1 = square(30, 2), s2 = square(25, 3), s3 = square(22, 4);
    a.step(s1);
    a.step(s2, s1);
    autotelic::core::ByteWriter out;
    a.signal->save(out);
    Driver b(std::string(e.name).c_str());
    autotelic::core::ByteReader in(out.bytes());
    ASSERT_EQ(b.signal->restore(in), "") << e.name;
    const Feedback fa = a.step(s3, s2), fb = b.step(s3, s2);
    EXPECT_EQ(fa.r, fb.r) << e.name;
    EXPECT_EQ(fa.tau, fb.tau) << e.name;
    EXPECT_EQ(a.map, b.map) << e.name;
  }
}

// Random inputs as a run could give them: sparse images, noisy predictions, any motor level.
struct RandomInputs {
  autotelic::core::Rng rng{99};
  std::vector<float> s = std::vector<float>(kWidth * kHeight), p = s, s_prev = s;
  int level = 4;
  SignalInput next() {
    s_prev = s;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i] = rng.uniform() < 0.2 ? static_cast<float>(rng.uniform()) : 0.0f;
      p[i] = static_cast<float>(rng.uniform(-0.1, 0.6));
    }
    level = static_cast<int>(rng.uniform() * 9);
    return {s, p, s_prev, level};
  }
};

// What every signal is made with here: rnd's warm-up short enough that its predictor trains.
SignalParams restore_params() {
  SignalParams p = params_at_0_3();
  p.rnd.warmup_steps = 50;
  return p;
}

TEST(Signal, EveryStateSurvivesSaveAndRestoreAfterManyRandomSteps) {
  const SignalParams params = restore_params();
  for (const SignalEntry& e : signal_registry()) {
    const std::unique_ptr<Signal> a = e.make(params, 5);
    std::vector<float> map_a(kWidth * kHeight), map_b(kWidth * kHeight);
    RandomInputs inputs;
    for (int t = 0; t < 300; ++t) {
      a->step(inputs.next(), map_a);
      if (t % 97 == 0) a->reset();  // leg starts on the way
    }
    const std::string bytes = saved(*a);
    const std::unique_ptr<Signal> b = e.make(params, 5);
    autotelic::core::ByteReader in(bytes);
    ASSERT_EQ(b->restore(in), "") << e.name;
    EXPECT_EQ(in.remaining(), 0u) << e.name;
    EXPECT_EQ(saved(*b), bytes) << e.name;
    int differing = 0;
    for (int t = 0; t < 200; ++t) {
      const SignalInput in_t = inputs.next();
      const Feedback fa = a->step(in_t, map_a), fb = b->step(in_t, map_b);
      differing += fa.r != fb.r || fa.tau != fb.tau || fa.interest != fb.interest ||
                   fa.centroid.present != fb.centroid.present || fa.centroid.col != fb.centroid.col ||
                   fa.centroid.row != fb.centroid.row || map_a != map_b;
    }
    EXPECT_EQ(differing, 0) << e.name;
    EXPECT_EQ(saved(*a), saved(*b)) << e.name;
  }
}

TEST(Signal, RestoredStateDiffersFromAFreshOne) {
  // The round trip above would pass for a signal that saved nothing; these remember something.
  const SignalParams params = restore_params();
  for (const SignalEntry& e : signal_registry()) {
    const std::unique_ptr<Signal> a = e.make(params, 5), fresh = e.make(params, 5);
    std::vector<float> map(kWidth * kHeight);
    RandomInputs inputs;
    for (int t = 0; t < 300; ++t) a->step(inputs.next(), map);
    EXPECT_NE(saved(*a), saved(*fresh)) << e.name;
  }
}

TEST(Signal, TruncatedStateIsAnErrorNotACrash) {
  const SignalParams params = restore_params();
  for (const SignalEntry& e : signal_registry()) {
    const std::unique_ptr<Signal> a = e.make(params, 5);
    std::vector<float> map(kWidth * kHeight);
    RandomInputs inputs;
    for (int t = 0; t < 100; ++t) a->step(inputs.next(), map);
    const std::string bytes = saved(*a);
    // Every cut of a small state; some 300 cuts, ends included, of a large one (rnd's networks).
    const std::size_t stride = std::max<std::size_t>(1, bytes.size() / 300);
    for (std::size_t n = 0; n < bytes.size(); n += (n + stride < bytes.size() ? stride : 1)) {
      const std::unique_ptr<Signal> b = e.make(params, 5);
      autotelic::core::ByteReader in(std::string_view(bytes).substr(0, n));
      ASSERT_NE(b->restore(in), "") << e.name << ": " << n << " of " << bytes.size() << " bytes";
    }
  }
}

}  // namespace
