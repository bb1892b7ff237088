// The signals by name (learn/signals/registry.hpp), and what every signal owes the interface.

#include "autotelic/learn/signals/registry.hpp"

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "signal_test_support.hpp"

using namespace autotelic::learn;
using namespace autotelic::signal_testing;

namespace {

TEST(MakeSignal, UnknownNameGivesNull) { EXPECT_EQ(make_signal("error-centroids", SignalParams{}), nullptr); }

TEST(MakeSignal, MakesEveryListedSignal) {
  const std::string names = signal_names();
  EXPECT_EQ(names, "error-centroid, error-magnitude-centroid, visual-centroid");
  for (const char* name : {"error-centroid", "error-magnitude-centroid", "visual-centroid"}) {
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
  for (const char* name : {"error-centroid", "error-magnitude-centroid", "visual-centroid"}) {
    Driver d(name);
    const std::vector<float> a = square(30, 2), b = square(25, 3);
    const long before = autotelic::testing_support::allocations();
    d.step(a);
    d.step(b, a);
    d.signal->reset();
    d.step(kNothing, b);
    EXPECT_EQ(autotelic::testing_support::allocations(), before) << name;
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

}  // namespace
