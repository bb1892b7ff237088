// record.trials' little language (experiment/trial_spec.hpp) and the config key that carries it.

#include "autotelic/experiment/trial_spec.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autotelic/experiment/config.hpp"

using namespace autotelic::experiment;

namespace {

std::vector<int> trials_of(const std::string& spec, int trials) {
  std::vector<int> out;
  const std::string e = parse_recorded_trials(spec, trials, out);
  EXPECT_EQ(e, "") << spec;
  return out;
}

std::string error_of(const std::string& spec, int trials) {
  std::vector<int> out;
  return parse_recorded_trials(spec, trials, out);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(RecordedTrials, KeywordsNumbersAndRangesAreSortedAndUnique) {
  EXPECT_EQ(trials_of("first,mid,last", 2000), (std::vector<int>{1, 1000, 2000}));
  EXPECT_EQ(trials_of("first,mid,last", 3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(trials_of(" last , 44,1, 40-42 ", 2000), (std::vector<int>{1, 40, 41, 42, 44, 2000}));
  EXPECT_EQ(trials_of("1,1,first", 5), (std::vector<int>{1}));
  EXPECT_EQ(trials_of("mid-last", 10), (std::vector<int>{5, 6, 7, 8, 9, 10}));
  EXPECT_TRUE(trials_of("", 10).empty());
  EXPECT_TRUE(trials_of("none", 10).empty());
}

TEST(RecordedTrials, NumbersPastTheRunAreLeftOut) {
  EXPECT_EQ(trials_of("first,44,last", 10), (std::vector<int>{1, 10}));
  EXPECT_EQ(trials_of("8-60", 10), (std::vector<int>{8, 9, 10}));
}

TEST(RecordedTrials, MalformedItemsAreErrors) {
  for (const char* bad : {"0", "x", "1,,2", "5-2", "-3", "1.5", "first-", "1-2-3"}) {
    EXPECT_NE(error_of(bad, 100), "") << bad;
  }
  EXPECT_TRUE(contains(error_of("1-2000", 2000), "more than"));
}

TEST(RecordedTrials, ConfigKeyAcceptsTextIntegerOrArrayAndNamesItselfInErrors) {
  EXPECT_TRUE(config_from_overrides({"record.trials=1,44,last"}).ok());
  EXPECT_EQ(config_from_overrides({"record.trials=44"}).config.record.trials.text, "44");
  EXPECT_EQ(config_from_overrides({"record.trials=[1, \"last\"]"}).config.record.trials.text, "1,last");
  const ConfigResult bad = config_from_overrides({"record.trials=1,zero"});
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_TRUE(contains(bad.errors[0], "record.trials")) << bad.errors[0];
  EXPECT_TRUE(contains(bad.errors[0], "zero")) << bad.errors[0];
  const ConfigResult wrong = config_from_overrides({"record.trials=true"});
  ASSERT_FALSE(wrong.ok());
  EXPECT_TRUE(contains(wrong.errors[0], "record.trials")) << wrong.errors[0];
}

TEST(RecordedTrials, ResolvedConfigReadsBackTheSameList) {
  const ConfigResult c = config_from_overrides({"record.trials=[2, 3]"});
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(contains(to_toml(c.config), "[record]\ntrials = \"2,3\""));
}
