#include "autotelic/experiment/toml_value.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/config.hpp"

using autotelic::experiment::format_value;
using autotelic::experiment::set_value_toml;
using autotelic::experiment::toml_string;

TEST(TomlString, EscapesQuoteBackslashAndEveryControlCharacter) {
  EXPECT_EQ(toml_string("plain"), "\"plain\"");
  EXPECT_EQ(toml_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(toml_string("\b\t\n\f\r"), "\"\\b\\t\\n\\f\\r\"");
  EXPECT_EQ(toml_string(std::string("\x00\x01\x1f\x7f", 4)), "\"\\u0000\\u0001\\u001F\\u007F\"");
  EXPECT_EQ(toml_string("caf\xc3\xa9"), "\"caf\xc3\xa9\"");  // UTF-8 stays as it is
}

// Every ASCII character, the controls among them, in a config's string value: the file reads back.
TEST(TomlString, EveryAsciiCharacterReadsBackThroughAConfig) {
  std::string all;
  for (int ch = 0; ch < 128; ++ch) all += static_cast<char>(ch);
  const std::string text = "[run]\ninit_network = " + toml_string(all) + "\n";
  const autotelic::experiment::ConfigResult r = autotelic::experiment::load_config_text(text, "all.toml", {});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.run.init_network, all);
}

// Random strings of ASCII (controls, quotes and backslashes often) and two-byte UTF-8: each one written by
// to_toml reads back unchanged, as a --set value too.
TEST(TomlString, ManyRandomStringsReadBackThroughToTomlAndSet) {
  constexpr int kCases = 300;
  constexpr int kMaxLength = 24;
  const char kOften[] = {'"', '\\', '\n', '\t', '\r', '\x01', '\x7f', '\'', '=', '#'};
  autotelic::core::Rng rng(7);
  for (int n = 0; n < kCases; ++n) {
    std::string text;
    const int length = static_cast<int>(rng.uniform() * kMaxLength);
    for (int i = 0; i < length; ++i) {
      const double pick = rng.uniform();
      if (pick < 0.3) {
        text += kOften[static_cast<int>(rng.uniform() * sizeof kOften)];
      } else if (pick < 0.9) {
        text += static_cast<char>(static_cast<int>(rng.uniform() * 128));
      } else {
        text += "\xc3\xa9";  // e acute
      }
    }
    autotelic::experiment::Config c;
    c.run.init_network = text;
    const autotelic::experiment::ConfigResult back =
        autotelic::experiment::load_config_text(autotelic::experiment::to_toml(c), "random.toml", {});
    ASSERT_TRUE(back.ok()) << n << ": " << back.errors.front();
    EXPECT_EQ(back.config.run.init_network, text) << n;
    const autotelic::experiment::ConfigResult set =
        autotelic::experiment::config_from_overrides({"run.init_network=" + toml_string(text)});
    ASSERT_TRUE(set.ok()) << n << ": " << set.errors.front();
    EXPECT_EQ(set.config.run.init_network, text) << n;
  }
}

TEST(FormatValue, NumbersKeepADecimalPointAndListsAreArraysOfStrings) {
  EXPECT_EQ(format_value(2.0), "2.0");
  EXPECT_EQ(format_value(0.1f), "0.1");
  EXPECT_EQ(format_value(1e300), "1e+300");
  EXPECT_EQ(format_value(7), "7");
  EXPECT_EQ(format_value(true), "true");
  EXPECT_EQ(format_value(std::vector<std::string>{"camera", "so\"nar"}), "[\"camera\", \"so\\\"nar\"]");
}

TEST(SetValueToml, ATomlValueIsWrittenInItsOneFormAndAnythingElseIsAString) {
  EXPECT_EQ(set_value_toml("1e3"), "1000.0");
  EXPECT_EQ(set_value_toml("7"), "7");
  EXPECT_EQ(set_value_toml("true"), "true");
  EXPECT_EQ(set_value_toml("'a'"), "\"a\"");
  EXPECT_EQ(set_value_toml("[\"camera\", 'sonar']"), "[\"camera\", \"sonar\"]");
  EXPECT_EQ(set_value_toml("camera"), "\"camera\"");
  EXPECT_EQ(set_value_toml("a\"b"), "\"a\\\"b\"");
  EXPECT_EQ(set_value_toml("1979-05-27"), "\"1979-05-27\"");  // a date is no config value: kept as text
  EXPECT_EQ(set_value_toml("1\nw = 2"), "\"1\\nw = 2\"");
}
