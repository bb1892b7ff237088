#include "autotelic/experiment/config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

using autotelic::experiment::Config;
using autotelic::experiment::config_from_overrides;
using autotelic::experiment::ConfigResult;
using autotelic::experiment::KeyInfo;
using autotelic::experiment::list_keys;
using autotelic::experiment::load_config;
using autotelic::experiment::Range;
using autotelic::experiment::validate;

namespace {

std::string data(const std::string& name) { return std::string(AUTOTELIC_TEST_DATA) + "/" + name; }

// The one error of a result, or a failure naming how many there were.
std::string only_error(const ConfigResult& r) {
  EXPECT_EQ(r.errors.size(), 1u);
  return r.errors.empty() ? "" : r.errors.front();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The shortest text that reads back as `v`, as a user would type it ("10.000000000000002", "-5e-324").
std::string shortest(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// How a range is written in messages and `autotelic keys`: "[0, 10]", "(0, 1]", "[0, inf)".
std::string range_text(const Range& r, bool integer) {
  auto end = [&](double b) {
    if (std::isinf(b)) return std::string(b < 0 ? "-inf" : "inf");
    return integer ? std::to_string(static_cast<long long>(b)) : shortest(b);
  };
  std::string s = r.lo_open ? "(" : "[";
  s += end(r.lo);
  s += ", ";
  s += end(r.hi);
  s += r.hi_open ? ")" : "]";
  return s;
}

// A key's default reads as a number (its TOML text, not its declared type).
bool default_is_numeric(const KeyInfo& k) {
  const std::string& d = k.default_value;
  if (d.empty() || d == "true" || d == "false" || d.front() == '"') return false;
  char* end = nullptr;
  std::strtod(d.c_str(), &end);
  return *end == '\0';
}

// The one body of `config` named `name`.
const autotelic::sim::BodyParams& body(const Config& config, const std::string& name) {
  for (const auto& b : config.world.bodies) {
    if (b.name == name) return b;
  }
  ADD_FAILURE() << "no body " << name;
  return config.world.bodies.front();
}

// The first error that mentions `key` ("" if none does).
std::string error_about(const ConfigResult& r, const std::string& key) {
  for (const auto& e : r.errors) {
    if (contains(e, key)) return e;
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsAreValid) { EXPECT_TRUE(validate(Config{}).empty()); }

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string e = only_error(load_config(data("unknown_key.toml"), {}));
  EXPECT_TRUE(contains(e, "unknown_key.toml:5:")) << e;
  EXPECT_TRUE(contains(e, "world.wall_radus_m")) << e;
}

TEST(Config, WrongTypeNamesFileLineAndKey) {
  const std::string e = only_error(load_config(data("wrong_type.toml"), {}));
  EXPECT_TRUE(contains(e, "wrong_type.toml:2:")) << e;
  EXPECT_TRUE(contains(e, "run.trials")) << e;
  EXPECT_TRUE(contains(e, "integer")) << e;
}

TEST(Config, NegativeRadiusIsRejectedWithItsLine) {
  // Refused as it is read, so the decoy's path, which no longer fits either, is not a second error.
  const std::string e = only_error(load_config(data("negative_radius.toml"), {}));
  EXPECT_EQ(e, data("negative_radius.toml") + ":3: world.wall_radius_m: -1 is out of range (0, 1000]");
}

TEST(Config, DecoyOutsideTheWallIsRejected) {
  const std::string e = only_error(load_config(data("decoy_outside.toml"), {}));
  EXPECT_TRUE(contains(e, "decoy_outside.toml:2:")) << e;
  EXPECT_TRUE(contains(e, "decoy.path_radius_m")) << e;
}

TEST(Config, ZeroStepsIsRejected) {
  const std::string e = only_error(load_config(data("zero_steps.toml"), {}));
  EXPECT_TRUE(contains(e, "world.max_leg_steps")) << e;
  const std::string t = only_error(load_config(data("tiny_handcoded.toml"), {"run.trials=0"}));
  EXPECT_TRUE(contains(t, "--set run.trials=0")) << t;
}

TEST(Config, MalformedTomlNamesTheLine) {
  const std::string e = only_error(load_config(data("malformed.toml"), {}));
  EXPECT_TRUE(contains(e, "malformed.toml:3:")) << e;
  EXPECT_TRUE(contains(e, "malformed TOML")) << e;
}

TEST(Config, MissingFileIsAnError) {
  const std::string e = only_error(load_config(data("no_such_file.toml"), {}));
  EXPECT_EQ(e, data("no_such_file.toml") + ": no such config file");
}

// std::ifstream opens a directory and reads nothing: the defaults used to run.
TEST(Config, DirectoryIsRefusedByName) {
  const std::string dir = std::string(AUTOTELIC_TEST_DATA);
  EXPECT_EQ(only_error(load_config(dir, {})), dir + ": is a directory, not a TOML config file");
}

TEST(Config, DeviceIsRefusedByName) {
  EXPECT_EQ(only_error(load_config("/dev/null", {})),
            "/dev/null: not a regular file, not a TOML config file");
}

TEST(Config, BinaryGarbageIsMalformedTomlNamingTheFile) {
  const std::string e = only_error(load_config(data("binary_garbage.toml"), {}));
  EXPECT_TRUE(contains(e, data("binary_garbage.toml") + ":1: malformed TOML")) << e;
}

TEST(Config, UnreadableFileIsRefusedByName) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads a file whatever its mode";
  const std::string path = testing::TempDir() + "/unreadable.toml";
  std::ofstream(path) << "[run]\ntrials = 3\n";
  std::filesystem::permissions(path, std::filesystem::perms::none);
  const std::string e = only_error(load_config(path, {}));
  EXPECT_EQ(e.rfind(path + ": cannot read the config", 0), 0u) << e;
}

TEST(Config, SetOverridesTheFile) {
  const ConfigResult r = load_config(data("tiny_handcoded.toml"), {"world.wall_radius_m=2.5", "run.seed=9"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_DOUBLE_EQ(r.config.world.wall_radius_m, 2.5);
  EXPECT_EQ(r.config.run.seed, 9u);
  EXPECT_EQ(r.config.run.controller, "handcoded");
}

TEST(Config, SetTakesBareStrings) {
  const ConfigResult r = load_config(data("tiny_handcoded.toml"), {"learning.signal=visual-centroid"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.learning.signal, "visual-centroid");
}

TEST(Config, BadSetIsRejected) {
  const auto f = data("tiny_handcoded.toml");
  EXPECT_TRUE(contains(only_error(load_config(f, {"novalue"})), "expected key=value"));
  EXPECT_TRUE(contains(only_error(load_config(f, {"world.nope=1"})), "unknown key 'world.nope'"));
  EXPECT_TRUE(contains(only_error(load_config(f, {"world.wall_radius_m=abc"})), "expected a number"));
  EXPECT_TRUE(contains(only_error(load_config(f, {"run.controller=robot"})), "run.controller"));
}

TEST(Config, AnUnknownKeyNamesTheNearestKnownOne) {
  const auto f = data("tiny_handcoded.toml");
  EXPECT_EQ(only_error(load_config(f, {"learning.sigal=x"})),
            "--set learning.sigal=x: unknown key 'learning.sigal' (`autotelic keys` lists them all); did you "
            "mean 'learning.signal'?");
  EXPECT_TRUE(contains(only_error(load_config(f, {"run.trial=3"})), "; did you mean 'run.trials'?"));
  EXPECT_TRUE(
      contains(only_error(load_config(f, {"body.decoy.gry=0.5"})), "did you mean 'body.decoy.gray'?"));
  EXPECT_TRUE(
      contains(only_error(load_config(f, {"body.decoi.gray=0.5"})), "did you mean 'body.decoy.gray'?"));
  EXPECT_EQ(only_error(load_config(f, {"world.nope=1"})),
            "--set world.nope=1: unknown key 'world.nope' (`autotelic keys` lists them all)");
}

TEST(Config, AnUnknownKeyInAFileKeepsItsFileAndLineAndNamesTheNearest) {
  EXPECT_EQ(only_error(autotelic::experiment::load_config_text("[run]\ntrials = 2\n\n[learning]\nsigal = 1\n",
                                                               "c.toml", {})),
            "c.toml:5: unknown key 'learning.sigal' (`autotelic keys` lists them all); did you mean "
            "'learning.signal'?");
  EXPECT_EQ(only_error(autotelic::experiment::load_config_text("[lerning]\nsignal = 1\n", "c.toml", {})),
            "c.toml:1: unknown table [lerning] (`autotelic keys` lists them all); did you mean [learning]?");
}

TEST(Config, IntegerIsAcceptedForANumberButNotTheOtherWay) {
  const auto f = data("tiny_handcoded.toml");
  EXPECT_TRUE(load_config(f, {"world.wall_radius_m=3"}).ok());
  EXPECT_FALSE(load_config(f, {"run.trials=2.5"}).ok());
}

// A string key's value is written as a TOML basic string: a quote, a backslash, a newline, a tab or another
// control character in it reads back unchanged (a bare newline would end the string and break the file).
TEST(Config, AStringWithAQuoteABackslashAndControlCharactersReadsBackFromToToml) {
  Config c;
  c.run.init_network =
      "runs/a \"b\" \\ c\nd\te\x01"
      "f\x7f/network.bin";
  ASSERT_TRUE(validate(c).empty());
  const std::string text = autotelic::experiment::to_toml(c);
  EXPECT_TRUE(contains(text, "init_network = \"runs/a \\\"b\\\" \\\\ c\\nd\\te\\u0001f\\u007F/network.bin\""))
      << text;
  const ConfigResult back = autotelic::experiment::load_config_text(text, "config.toml", {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(back.config.run.init_network, c.run.init_network);
  EXPECT_EQ(autotelic::experiment::to_toml(back.config), text);
}

// file_lines: where in the file each key it sets is, for messages that point into a config.toml.
TEST(Config, FileLinesGiveTheLineOfEachKeyTheFileSetsAndNoneForAnOverride) {
  const ConfigResult r = autotelic::experiment::load_config_text(
      "[run]\ntrials = 3\n\n[record]\ntrials = \"last\"\n\n[decoy]\ngray = 0.5\n", "c.toml",
      {"world.dt_s=0.2", "run.trials=4"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.file_lines,
            (std::map<std::string, int>{
                {"run.trials", 2}, {"record.trials", 5}, {"decoy.gray", 8}, {"body.decoy.gray", 8}}));
}

TEST(Config, ResolvedTomlReadsBackToTheSameConfig) {
  ConfigResult r = load_config(data("tiny_handcoded.toml"),
                               {"network.momentum=0.9", "decoy.gray=0.7", "stationary_decoy.enabled=true"});
  ASSERT_TRUE(r.ok());
  const std::string text = autotelic::experiment::to_toml(r.config);
  const std::string path = testing::TempDir() + "/resolved.toml";
  std::ofstream(path) << text;
  const ConfigResult back = load_config(path, {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(autotelic::experiment::to_toml(back.config), text);
  EXPECT_FLOAT_EQ(back.config.network.momentum, 0.9f);
  EXPECT_TRUE(body(back.config, "stationary_decoy").enabled);
}

TEST(Config, ImageSizeSetsTheNetworkBanks) {
  const ConfigResult r = load_config(data("tiny_handcoded.toml"), {"camera.width=20", "camera.rays=80"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.network.state, 200);
  EXPECT_EQ(r.config.network.prediction, 200);
  EXPECT_DOUBLE_EQ(r.config.signal.centroid.center_col, 9.5);
}

TEST(Config, EveryErrorIsReportedNotJustTheFirst) {
  const ConfigResult r = load_config(data("tiny_handcoded.toml"), {"nope.a=1", "world.zzz=2"});
  EXPECT_EQ(r.errors.size(), 2u);
}

// Found by config_fuzz: an integer no double holds exactly used to throw out of the parser.
TEST(Config, HugeIntegerForANumberIsAnOutOfRangeErrorNotACrash) {
  const ConfigResult r = load_config(data("huge_integer.toml"), {});
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(contains(error_about(r, "decoy.path_radius_m"), "huge_integer.toml:2:"));
}

TEST(Config, EveryNumericKeyHasARangeAndNoOtherKeyHasOne) {
  int numeric = 0, ranged = 0;
  for (const KeyInfo& k : list_keys()) {
    const bool is_numeric = default_is_numeric(k);
    EXPECT_EQ(is_numeric, k.type == "number" || k.type == "integer") << k.name;
    EXPECT_EQ(k.range.has_value(), is_numeric) << k.name;
    numeric += is_numeric;
    ranged += k.range.has_value();
  }
  EXPECT_EQ(ranged, numeric);
  EXPECT_GE(numeric, 40);  // the key list itself must not have gone missing
}

TEST(Config, EveryDefaultLiesInItsRange) {
  for (const KeyInfo& k : list_keys()) {
    if (!k.range) continue;
    EXPECT_TRUE(k.range->contains(std::strtod(k.default_value.c_str(), nullptr))) << k.name;
  }
}

// For each finite end of each range, the nearest value outside is refused with the key, the value as typed
// and the range; the end itself (when closed) passes the key's own check.
TEST(Config, EveryRangeIsEnforcedJustOutsideEachEnd) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int ends = 0, ranged = 0;
  for (const KeyInfo& k : list_keys()) {
    if (!k.range) continue;
    ++ranged;
    const bool integer = k.type == "integer";
    for (const bool low : {true, false}) {
      const double end = low ? k.range->lo : k.range->hi;
      if (!std::isfinite(end)) continue;
      const bool open = low ? k.range->lo_open : k.range->hi_open;
      const double outside = open      ? end
                             : integer ? end + (low ? -1 : 1)
                                       : std::nextafter(end, low ? -kInf : kInf);
      const std::string text = integer ? std::to_string(static_cast<long long>(outside)) : shortest(outside);
      const std::string set = k.name + "=" + text;
      const std::string e = only_error(config_from_overrides({set}));
      EXPECT_EQ(e, "--set " + set + ": " + k.name + ": " + text + " is out of range " +
                       range_text(*k.range, integer));
      if (!open) {
        const std::string at =
            k.name + "=" + (integer ? std::to_string(static_cast<long long>(end)) : shortest(end));
        for (const std::string& other : config_from_overrides({at}).errors)
          EXPECT_FALSE(contains(other, "out of range")) << at << ": " << other;
      }
      ++ends;
    }
  }
  EXPECT_GE(ends, ranged);  // every range has at least one finite end
}

TEST(Config, HugeLearningRatesWeightRangeAndFlatSpotAreRefused) {
  for (const std::string key : {"learning.eta_reward", "learning.eta_punish", "learning.eta_predict",
                                "network.init_range", "network.flat_spot", "learning.alpha_max"}) {
    const std::string e = only_error(config_from_overrides({key + "=1e300"}));
    EXPECT_EQ(e.rfind("--set " + key + "=1e300: " + key + ": 1e+300 is out of range [0, ", 0), 0u) << e;
  }
  EXPECT_EQ(only_error(config_from_overrides({"learning.eta_predict=1e300"})),
            "--set learning.eta_predict=1e300: learning.eta_predict: 1e+300 is out of range [0, 10]");
}

TEST(Config, OutOfRangeInAFileNamesFileAndLine) {
  EXPECT_EQ(only_error(load_config(data("huge_eta.toml"), {})),
            data("huge_eta.toml") + ":2: learning.eta_predict: 1e+300 is out of range [0, 10]");
}

TEST(Config, IntegerBeyondItsFieldIsOutOfRangeNotWrapped) {
  EXPECT_EQ(only_error(config_from_overrides({"run.trials=1000000000000"})),
            "--set run.trials=1000000000000: run.trials: 1000000000000 is out of range [1, 100000000]");
  EXPECT_EQ(only_error(config_from_overrides({"run.seed=-1"})),
            "--set run.seed=-1: run.seed: -1 is out of range [0, inf)");
}

// A value inside its range as written but not once narrowed to its float field.
TEST(Config, ValueThatNarrowsOutOfItsRangeIsRefused) {
  EXPECT_EQ(only_error(config_from_overrides({"body.decoy.gray_lo=1e-50"})),
            "--set body.decoy.gray_lo=1e-50: body.decoy.gray_lo: 0 is out of range (0, 1]");
}

TEST(Config, AnAliasOutOfRangeIsNamedAsWritten) {
  EXPECT_EQ(only_error(config_from_overrides({"decoy.gray=2"})),
            "--set decoy.gray=2: decoy.gray: 2 is out of range [0, 1]");
}

TEST(Config, ValidateChecksTheRangesOfAConfigBuiltInCode) {
  Config c;
  c.learning.eta_predict = 1e30f;
  c.network.momentum = 1.0f;
  c.world.dt_s = std::nan("");
  const std::vector<std::string> e = validate(c);
  const std::vector<std::string> want = {"world.dt_s: nan is out of range (0, 10]",
                                         "network.momentum: 1 is out of range [0, 1)",
                                         "learning.eta_predict: 1e+30 is out of range [0, 10]"};
  EXPECT_EQ(e, want);
}

TEST(Config, CrossKeyChecksStayBesideTheRanges) {
  EXPECT_EQ(only_error(config_from_overrides({"camera.width=7"})),
            "camera.rays: must be a multiple of camera.width (7) (got 160)");
  EXPECT_TRUE(contains(only_error(config_from_overrides({"learning.signal=nope"})), "error-centroid"));
  EXPECT_TRUE(contains(only_error(config_from_overrides({"record.trials=\"zz\""})), "record.trials"));
}

TEST(Config, DescribeKeysShowsEachRange) {
  const std::string d = autotelic::experiment::describe_keys();
  EXPECT_TRUE(contains(d, "learning.eta_predict (number, default 0.1, range [0, 10]): ")) << d;
  EXPECT_TRUE(contains(d, "run.trials (integer, default 10, range [1, 100000000]): ")) << d;
  EXPECT_TRUE(contains(d, "network.momentum (number, default 0.0, range [0, 1)): ")) << d;
  EXPECT_TRUE(contains(d, "run.controller (string, default \"learner\"): ")) << d;
}

TEST(Config, MarkdownKeysAreTheSameKeysInTheSameOrderAsATablePerGroup) {
  const std::string md = autotelic::experiment::describe_keys_markdown();
  EXPECT_EQ(md.rfind("# Config keys\n\n", 0), 0u) << md.substr(0, 80);
  EXPECT_TRUE(contains(md, "generated by `autotelic keys --markdown`"));
  EXPECT_EQ(md, autotelic::experiment::describe_keys_markdown());
  const std::vector<KeyInfo> keys = list_keys();
  std::size_t at = 0;
  for (const KeyInfo& k : keys) {  // every key once, in list_keys' order within its group
    const std::size_t row = md.find("\n| `" + k.name + "` | " + k.type + " | ", 0);
    ASSERT_NE(row, std::string::npos) << k.name;
    EXPECT_EQ(md.find("\n| `" + k.name + "` | ", row + 1), std::string::npos) << k.name;
    if (autotelic::experiment::key_group(k.name) == "learning") {
      EXPECT_GT(row, at) << k.name;
      at = row;
    }
  }
  EXPECT_TRUE(
      contains(md,
               "\n## run\n\n| key | type | default | range | meaning |\n| --- | --- | --- | --- | --- |\n"
               "| `run.seed` | integer | `1` | [0, "));
  EXPECT_TRUE(contains(md, "\n## body.decoy\n"));
  EXPECT_TRUE(contains(md, "| `run.controller` | string | `\"learner\"` |  | "));
  EXPECT_TRUE(contains(md, "| `learning.eta_predict` | number | `0.1` | [0, 10] | step 6 learning rate"));
}

TEST(Config, MarkdownKeysRowsHaveFiveCellsWithEveryPipeInACellEscaped) {
  const std::string md = autotelic::experiment::describe_keys_markdown();
  std::size_t rows = 0, escaped = 0;
  std::size_t start = 0;
  while (start < md.size()) {
    const std::size_t end = md.find('\n', start);
    const std::string line = md.substr(start, end - start);
    start = end + 1;
    if (line.rfind("| `", 0) != 0) continue;
    ++rows;
    int bars = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] != '|') continue;
      if (i > 0 && line[i - 1] == '\\') {
        ++escaped;
      } else {
        ++bars;
      }
    }
    EXPECT_EQ(bars, 6) << line;
  }
  EXPECT_EQ(rows, list_keys().size());
  std::size_t pipes_in_keys = 0;
  for (const KeyInfo& k : list_keys()) {
    for (const std::string* t : {&k.name, &k.default_value, &k.doc})
      pipes_in_keys += std::count(t->begin(), t->end(), '|');
  }
  EXPECT_EQ(escaped, pipes_in_keys);
}

TEST(Config, KeyGroupIsTheTableOrTheBody) {
  EXPECT_EQ(autotelic::experiment::key_group("learning.signal"), "learning");
  EXPECT_EQ(autotelic::experiment::key_group("sense.sonar.weight"), "sense");
  EXPECT_EQ(autotelic::experiment::key_group("body.decoy.gray"), "body.decoy");
  EXPECT_EQ(autotelic::experiment::key_group("senses"), "senses");
}

namespace {

// The only error of a config whose text is the paper's world plus `bodies` ([[body]] tables).
std::string body_error(const std::string& bodies) {
  return only_error(autotelic::experiment::load_config_text(bodies, "bodies.toml", {}));
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Bodies, BodyTablesAddBodiesAndSetTheirKeys) {
  const ConfigResult r = autotelic::experiment::load_config_text(
      "[[body]]\nname = \"tv\"\nshape = \"panel\"\nbehaviour = \"flicker\"\nx_m = 1.8\n"
      "[[body]]\nname = \"decoy\"\nspeed_mps = 0.3\n",
      "b.toml", {"body.tv.gray_lo=0.3"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const auto& bodies = r.config.world.bodies;
  ASSERT_EQ(bodies.size(), 3u);  // the paper's two and the new one
  EXPECT_EQ(bodies[2].name, "tv");
  EXPECT_EQ(bodies[2].shape, autotelic::sim::Shape::kPanel);
  EXPECT_EQ(bodies[2].behaviour, autotelic::sim::Behaviour::kFlicker);
  EXPECT_FLOAT_EQ(bodies[2].gray_lo, 0.3f);
  EXPECT_DOUBLE_EQ(bodies[0].wall_follow.speed_mps, 0.3);  // the decoy, by its name
}

TEST(Bodies, ThePapersKeysAreNamesOfTheDecoysBodyKeys) {
  const ConfigResult a = config_from_overrides({"decoy.speed_mps=0.31"});
  const ConfigResult b = config_from_overrides({"body.decoy.speed_mps=0.31"});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(autotelic::experiment::to_toml(a.config), autotelic::experiment::to_toml(b.config));
  EXPECT_FALSE(has(autotelic::experiment::to_toml(a.config), "[decoy]"));  // written once, as [[body]]
}

TEST(Bodies, TheResolvedConfigReadsBackTheSameBodies) {
  const ConfigResult r = autotelic::experiment::load_config_text(
      "[[body]]\nname = \"walker\"\nbehaviour = \"random-walk\"\nx_m = -0.9\nturn_sigma_deg = 4.0\n",
      "w.toml", {});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const std::string text = autotelic::experiment::to_toml(r.config);
  const ConfigResult back = autotelic::experiment::load_config_text(text, "config.toml", {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(autotelic::experiment::to_toml(back.config), text);
}

TEST(Bodies, KeysListEveryBodyField) {
  int decoy = 0;
  for (const KeyInfo& k : list_keys()) decoy += k.name.rfind("body.decoy.", 0) == 0;
  EXPECT_GE(decoy, 20);
}

TEST(Bodies, UnknownShapeOrBehaviourListsTheValidOnes) {
  const std::string shape = body_error("[[body]]\nname = \"x\"\nshape = \"cube\"\nx_m = 1.0\n");
  EXPECT_TRUE(has(shape, "body.x.shape")) << shape;
  EXPECT_TRUE(has(shape, "pioneer, panel")) << shape;
  const std::string behaviour = body_error("[[body]]\nname = \"x\"\nbehaviour = \"dance\"\nx_m = 1.0\n");
  EXPECT_TRUE(has(behaviour, "body.x.behaviour")) << behaviour;
  EXPECT_TRUE(has(behaviour, "wall-follow, stationary, orbit, random-walk, flicker")) << behaviour;
}

TEST(Bodies, TwoBodiesCarryingLegsAreRefused) {
  const std::string e = body_error(
      "[[body]]\nname = \"second\"\nbehaviour = \"wall-follow\"\ncarries_legs = true\npath_radius_m = 1.2\n");
  EXPECT_TRUE(has(e, "body.second.carries_legs")) << e;
  EXPECT_TRUE(has(e, "at most one")) << e;
}

TEST(Bodies, ABodyOutsideTheWallOrOnTheRobotIsRefused) {
  const std::string outside = body_error("[[body]]\nname = \"far\"\nx_m = 1.9\n");
  EXPECT_TRUE(has(outside, "body.far.x_m")) << outside;
  EXPECT_TRUE(has(outside, "inside the wall")) << outside;
  const std::string on_robot = body_error("[[body]]\nname = \"near\"\nx_m = 0.2\n");
  EXPECT_TRUE(has(on_robot, "body.near.x_m")) << on_robot;
  EXPECT_TRUE(
      autotelic::experiment::load_config_text("[[body]]\nname = \"ok\"\nx_m = 1.0\n", "ok.toml", {}).ok());
}

TEST(Bodies, AppearingAfterVanishingIsRefused) {
  const std::string e =
      body_error("[[body]]\nname = \"late\"\nx_m = 1.0\nappear_trial = 9\nvanish_trial = 4\n");
  EXPECT_TRUE(has(e, "body.late.appear_trial")) << e;
}

TEST(Bodies, FlickerWithLoAboveHiIsRefused) {
  const std::string e = body_error(
      "[[body]]\nname = \"tv\"\nbehaviour = \"flicker\"\nx_m = 1.0\ngray_lo = 0.8\ngray_hi = 0.2\n");
  EXPECT_TRUE(has(e, "body.tv.gray_lo")) << e;
}

TEST(Bodies, DuplicateMissingOrBadNamesAreRefused) {
  const std::string dup =
      body_error("[[body]]\nname = \"a\"\nx_m = 1.0\n[[body]]\nname = \"a\"\nx_m = -1.0\n");
  EXPECT_TRUE(has(dup, "body.a")) << dup;
  EXPECT_TRUE(has(dup, "same name")) << dup;
  EXPECT_TRUE(has(body_error("[[body]]\nx_m = 1.0\n"), "needs a name"));
  EXPECT_TRUE(has(body_error("[[body]]\nname = \"a.b\"\nx_m = 1.0\n"), "not a body name"));
  EXPECT_TRUE(has(body_error("body = 3\n"), "[[body]]"));
}

TEST(Bodies, SetOfAnUnknownBodyNamesTheBodies) {
  const std::string e = only_error(config_from_overrides({"body.nobody.gray=0.5"}));
  EXPECT_TRUE(has(e, "no body is named \"nobody\"")) << e;
  EXPECT_TRUE(has(e, "decoy, stationary_decoy")) << e;
}

TEST(Signals, AnUnknownSignalListsEveryRegisteredName) {
  const std::string e = only_error(config_from_overrides({"learning.signal=novelty"}));
  EXPECT_TRUE(contains(e, "learning.signal")) << e;
  EXPECT_TRUE(contains(e, "unknown signal \"novelty\"")) << e;
  for (const char* name : {"error-centroid", "error-magnitude-centroid", "visual-centroid",
                           "progress-centroid", "prediction-error", "learning-progress", "rnd"}) {
    EXPECT_TRUE(contains(e, name)) << name << ": " << e;
  }
}

TEST(Signals, EveryRegisteredSignalIsAValidChoice) {
  for (const char* name : {"progress-centroid", "prediction-error", "learning-progress", "rnd"}) {
    const ConfigResult r = config_from_overrides({std::string("learning.signal=") + name});
    EXPECT_TRUE(r.errors.empty()) << name << ": " << (r.errors.empty() ? "" : r.errors.front());
    EXPECT_EQ(r.config.learning.signal, name);
  }
}

TEST(Signals, TheSignalKeysSetTheirParameters) {
  const ConfigResult r = config_from_overrides(
      {"signal.progress_window=5", "signal.progress_theta=6", "signal.progress_threshold=0.1",
       "signal.lp_window=7", "signal.lp_theta=8", "signal.lp_regions=global", "signal.comparison_rate=0.5",
       "signal.comparison_dead_zone=2", "signal.comparison_tau_rule=constant", "signal.comparison_tau=25",
       "signal.rnd_rate=0.5", "signal.rnd_warmup_steps=3", "signal.rnd_hidden=9", "signal.rnd_outputs=4",
       "signal.rnd_clip=2"});
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  const auto& s = r.config.signal;
  EXPECT_EQ(s.progress.window.window, 5);
  EXPECT_EQ(s.progress.window.theta, 6);
  EXPECT_EQ(s.progress.threshold, 0.1);
  EXPECT_EQ(s.learning_progress.window.window, 7);
  EXPECT_EQ(s.learning_progress.window.theta, 8);
  EXPECT_EQ(s.learning_progress.regions, autotelic::learn::LpRegions::kGlobal);
  EXPECT_EQ(s.comparison.rate, 0.5);
  EXPECT_EQ(s.comparison.dead_zone, 2.0);
  EXPECT_EQ(s.comparison.tau_rule, autotelic::learn::TauRule::kConstant);
  EXPECT_EQ(s.comparison.tau, 25.0);
  EXPECT_EQ(s.rnd.net.rate, 0.5f);
  EXPECT_EQ(s.rnd.warmup_steps, 3);
  EXPECT_EQ(s.rnd.net.hidden, 9);
  EXPECT_EQ(s.rnd.net.outputs, 4);
  EXPECT_EQ(s.rnd.net.clip, 2.0);
  EXPECT_EQ(s.rnd.net.inputs, r.config.network.state);  // the image, not a key
}

TEST(Signals, CountRe3AndDisagreementReadTheirKeysAndTheCameraSize) {
  const ConfigResult r = config_from_overrides(
      {"camera.width=20", "camera.height=5", "learning.signal=disagreement", "signal.count_bits=10",
       "signal.re3_features=8", "signal.re3_k=5", "signal.re3_memory=50", "signal.disagreement_models=3",
       "signal.disagreement_hidden=7", "signal.disagreement_rate=0.25"});
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  const auto& s = r.config.signal;
  EXPECT_EQ(s.count.bits, 10);
  EXPECT_EQ(s.re3.features, 8);
  EXPECT_EQ(s.re3.k, 5);
  EXPECT_EQ(s.re3.memory, 50);
  EXPECT_EQ(s.disagreement.models, 3);
  EXPECT_EQ(s.disagreement.hidden, 7);
  EXPECT_EQ(s.disagreement.rate, 0.25f);
  for (int inputs : {s.count.inputs, s.re3.inputs, s.disagreement.inputs}) EXPECT_EQ(inputs, 100);
  for (const std::string set :
       {"signal.count_bits=0", "signal.count_bits=25", "signal.re3_k=0", "signal.re3_memory=0",
        "signal.re3_features=0", "signal.disagreement_models=1", "signal.disagreement_hidden=0",
        "signal.disagreement_rate=-1"}) {
    const std::string e = only_error(config_from_overrides({set}));
    EXPECT_NE(e.find(set.substr(0, set.find('='))), std::string::npos) << e;
  }
}

TEST(Signals, OutOfRangeSignalParametersNameTheirKey) {
  for (const std::string set :
       {"signal.progress_window=0", "signal.progress_theta=0", "signal.progress_threshold=-0.1",
        "signal.lp_window=0", "signal.lp_theta=1001", "signal.comparison_rate=2",
        "signal.comparison_dead_zone=-1", "signal.comparison_tau=101", "signal.rnd_warmup_steps=-1",
        "signal.rnd_hidden=0", "signal.rnd_rate=-1"}) {
    const std::string key = set.substr(0, set.find('='));
    const std::string e = only_error(config_from_overrides({set}));
    EXPECT_TRUE(contains(e, key + ": ")) << set << ": " << e;
    EXPECT_TRUE(contains(e, "out of range")) << set << ": " << e;
  }
}

TEST(Signals, ABadRegionsOrTauRuleListsTheValidOnes) {
  const std::string regions = only_error(config_from_overrides({"signal.lp_regions=pixels"}));
  EXPECT_EQ(regions,
            "--set signal.lp_regions=pixels: signal.lp_regions: must be one of motor-view, global (got "
            "\"pixels\")");
  const std::string rule = only_error(config_from_overrides({"signal.comparison_tau_rule=warm"}));
  EXPECT_EQ(rule,
            "--set signal.comparison_tau_rule=warm: signal.comparison_tau_rule: must be one of boredom, "
            "constant (got \"warm\")");
}

// Every key that names one of a few choices says which, and takes a listed choice only whole: neither a
// piece of one nor the list itself.
TEST(Config, AKeyOfChoicesListsThemAndTakesOnlyAWholeOne) {
  EXPECT_EQ(only_error(config_from_overrides({"run.controller=robot"})),
            "--set run.controller=robot: run.controller: must be one of learner, handcoded, forager (got "
            "\"robot\")");
  EXPECT_EQ(only_error(config_from_overrides({"learning.context_on_skip=drop"})),
            "--set learning.context_on_skip=drop: learning.context_on_skip: must be one of keep, hidden (got "
            "\"drop\")");
  for (const char* bad : {"signal.lp_regions=motor", "signal.lp_regions=motor-view, global",
                          "signal.lp_regions=", "run.controller=learner, handcoded", "run.controller=hand"}) {
    EXPECT_FALSE(only_error(config_from_overrides({bad})).empty()) << bad;
  }
  for (const char* good :
       {"signal.lp_regions=global", "signal.lp_regions=motor-view", "run.controller=handcoded",
        "learning.context_on_skip=hidden", "signal.comparison_tau_rule=constant"}) {
    EXPECT_TRUE(config_from_overrides({good}).errors.empty()) << good;
  }
}

TEST(Learners, AnUnknownLearnerListsTheLearners) {
  EXPECT_EQ(only_error(config_from_overrides({"learning.learner=bogus"})),
            "--set learning.learner=bogus: learning.learner: must be one of crbp, actor-critic, ppo (got "
            "\"bogus\")");
}

TEST(Learners, BadSamplingOrRewardNormListsTheChoices) {
  EXPECT_EQ(only_error(config_from_overrides({"ac.sampling=coin"})),
            "--set ac.sampling=coin: ac.sampling: must be one of unit, tau (got \"coin\")");
  EXPECT_EQ(only_error(config_from_overrides({"ac.reward_norm=max"})),
            "--set ac.reward_norm=max: ac.reward_norm: must be one of std, none (got \"max\")");
}

TEST(Learners, EveryAcKeyIsListedWithARangeOrItsChoices) {
  std::vector<std::string> names;
  for (const KeyInfo& k : list_keys()) {
    if (k.name.rfind("ac.", 0) == 0) names.push_back(k.name);
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"ac.gamma", "ac.lambda", "ac.eta_actor", "ac.eta_critic", "ac.entropy",
                                      "ac.reward_norm", "ac.reward_rate", "ac.sampling"}));
  for (const char* bad : {"ac.gamma=1.5", "ac.lambda=-0.1", "ac.eta_actor=11", "ac.eta_critic=-1",
                          "ac.entropy=-1", "ac.reward_rate=0"}) {
    EXPECT_TRUE(contains(only_error(config_from_overrides({bad})), "out of range")) << bad;
  }
}

TEST(Learners, TheActorCriticGetsAValueUnitAndReadsBack) {
  const ConfigResult r = config_from_overrides(
      {"learning.learner=actor-critic", "ac.gamma=0.95", "ac.sampling=tau", "ac.reward_norm=none"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.network.value, 1);
  EXPECT_EQ(r.config.learning.learner, "actor-critic");
  EXPECT_EQ(r.config.learning.ac.sampling, autotelic::learn::AcSampling::kTau);
  const ConfigResult back =
      autotelic::experiment::load_config_text(autotelic::experiment::to_toml(r.config), "config.toml", {});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(autotelic::experiment::to_toml(back.config), autotelic::experiment::to_toml(r.config));
  EXPECT_EQ(config_from_overrides({}).config.network.value, 0);  // crbp: the paper's network
}

TEST(Drives, TheRewardKeyIsListedAndTakesItsChoices) {
  const auto keys = list_keys();
  const auto it =
      std::find_if(keys.begin(), keys.end(), [](const KeyInfo& k) { return k.name == "drives.reward"; });
  ASSERT_NE(it, keys.end());
  EXPECT_EQ(it->default_value, "\"change\"");
  EXPECT_TRUE(contains(it->doc, "change, level")) << it->doc;
  const ConfigResult r = config_from_overrides({"learning.signal=drives", "drives.reward=level"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.signal.drives.reward, autotelic::learn::DrivesReward::kLevel);
  EXPECT_EQ(only_error(config_from_overrides({"drives.reward=mood"})),
            "--set drives.reward=mood: drives.reward: must be one of change, level (got \"mood\")");
}

// [signal.mix] in a file: its parts in name order, whatever the file's order, and read back from to_toml.
TEST(Mix, ATableOfPartsSetsTheWeightsAndReadsBack) {
  const ConfigResult r = autotelic::experiment::load_config_text(
      "[learning]\nsignal = \"mix\"\n[signal.mix]\nerror-centroid = 1.0\ndrives = 0.5\n", "mix.toml", {});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const auto& parts = r.config.signal.mix.parts;
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts.begin()->first, "drives");
  EXPECT_EQ(parts.begin()->second, 0.5);
  EXPECT_EQ(parts.rbegin()->first, "error-centroid");
  const std::string text = autotelic::experiment::to_toml(r.config);
  EXPECT_TRUE(contains(text, "mix.drives = 0.5")) << text;
  const ConfigResult back = autotelic::experiment::load_config_text(text, "config.toml", {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(back.config.signal.mix.parts, parts);
  EXPECT_EQ(autotelic::experiment::to_toml(back.config), text);
}

TEST(Mix, SetAddsAPartOrChangesItsWeight) {
  const ConfigResult r = autotelic::experiment::load_config_text(
      "[learning]\nsignal = \"mix\"\n[signal]\nmix.drives = 1.0\n", "mix.toml",
      {"signal.mix.drives=0.25", "signal.mix.external-score=2"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.signal.mix.parts,
            (std::map<std::string, double>{{"drives", 0.25}, {"external-score", 2.0}}));
}

TEST(Mix, AMixWithoutPartsIsRefused) {
  EXPECT_EQ(
      only_error(config_from_overrides({"learning.signal=mix"})),
      "--set learning.signal=mix: learning.signal: \"mix\" needs a [signal.mix] table of signal names to "
      "weights (signal.mix.NAME = weight)");
  const ConfigResult empty =
      autotelic::experiment::load_config_text("[learning]\nsignal = \"mix\"\n[signal.mix]\n", "mix.toml", {});
  EXPECT_TRUE(contains(only_error(empty), "learning.signal: \"mix\" needs a [signal.mix]"))
      << only_error(empty);
}

TEST(Mix, AnUnknownPartOrTheMixItselfIsRefusedByItsKey) {
  const std::string unknown = only_error(
      autotelic::experiment::load_config_text("[signal.mix]\ndrives = 1\nnovelty = 1\n", "m.toml", {}));
  EXPECT_TRUE(contains(unknown, "m.toml:3: signal.mix.novelty: unknown signal \"novelty\"")) << unknown;
  EXPECT_TRUE(contains(unknown, "external-score")) << unknown;  // the known ones are listed
  const std::string itself = only_error(config_from_overrides({"learning.signal=mix", "signal.mix.mix=1"}));
  EXPECT_EQ(itself, "--set signal.mix.mix=1: signal.mix.mix: a mix cannot be a part of itself");
}

TEST(Mix, ANegativeOrNonFiniteWeightIsRefusedByItsKey) {
  for (const char* set : {"signal.mix.drives=-0.5", "signal.mix.drives=inf", "signal.mix.drives=nan",
                          "signal.mix.drives=1001", "signal.mix.drives=heavy"}) {
    const std::string e = only_error(config_from_overrides({"learning.signal=mix", set}));
    EXPECT_TRUE(contains(e, std::string("--set ") + set + ": signal.mix.drives: ")) << set << ": " << e;
  }
  const std::string e = only_error(autotelic::experiment::load_config_text(
      "[learning]\nsignal = \"mix\"\n[signal.mix]\ndrives = -1.0\n", "m.toml", {}));
  EXPECT_EQ(e, "m.toml:4: signal.mix.drives: -1 is out of range [0, 1000]");
}

TEST(Mix, MoreThanTheMostPartsIsRefused) {
  std::vector<std::string> sets = {"learning.signal=mix"};
  for (const auto& e : autotelic::learn::signal_registry()) {
    if (e.name != "mix") sets.push_back("signal.mix." + std::string(e.name) + "=1");
  }
  ASSERT_GT(sets.size() - 1, static_cast<std::size_t>(autotelic::learn::kMaxMixParts));
  const std::string e = only_error(config_from_overrides(sets));
  EXPECT_EQ(e, "signal.mix: has " + std::to_string(sets.size() - 1) + " parts; at most 8");
}

TEST(Mix, EveryWeightZeroIsRefused) {
  const std::string e =
      only_error(config_from_overrides({"learning.signal=mix", "signal.mix.drives=0", "signal.mix.rnd=0"}));
  EXPECT_EQ(e, "signal.mix: every weight is 0: the mix would never reinforce");
}

TEST(Mix, APartThatReadsTheCameraAloneIsRefusedWithOtherSensesByItsKey) {
  const std::string e = only_error(config_from_overrides(
      {"senses=camera,sonar", "learning.signal=mix", "signal.mix.drives=1", "signal.mix.rnd=1"}));
  EXPECT_TRUE(contains(e, "signal.mix.rnd: \"rnd\" reads the camera image alone")) << e;
}

TEST(Mix, PartsMayBeGivenForAnotherSignal) {
  // A sweep over learning.signal may keep one [signal.mix] for its mix runs.
  const ConfigResult r = config_from_overrides({"signal.mix.drives=1"});
  EXPECT_TRUE(r.ok()) << r.errors.front();
}

// The camera-only rules ask the registries' flags: a signal that counts lit cells (visual-centroid), fused
// by bearing with a bank that always reads something (the sonar ring), is refused, alone or as a mix's part.
TEST(Senses, ALitCellSignalFusedByBearingWithThePredictedSonarIsRefusedAloneAndInAMix) {
  const std::string why =
      "\"visual-centroid\" counts every cell above 0, and every sonar reads the wall: fused by bearing, the "
      "ring would always outweigh the camera (use signal.fusion = \"camera\")";
  EXPECT_EQ(only_error(config_from_overrides({"senses=[\"camera\", \"sonar\"]", "signal.fusion=bearing",
                                              "learning.signal=visual-centroid"})),
            "--set learning.signal=visual-centroid: learning.signal: " + why);
  EXPECT_EQ(only_error(config_from_overrides({"senses=[\"camera\", \"sonar\"]", "signal.fusion=bearing",
                                              "learning.signal=mix", "signal.mix.visual-centroid=1"})),
            "--set signal.mix.visual-centroid=1: signal.mix.visual-centroid: " + why);
  EXPECT_TRUE(config_from_overrides({"senses=[\"camera\", \"sonar\"]", "signal.fusion=bearing",
                                     "sense.sonar.predict=false", "learning.signal=visual-centroid"})
                  .ok());
}

// A mix whose drives part weighs something reads the well-being; with the drives off it is warned of.
TEST(Mix, ADrivesPartOfWeightAboveZeroWithTheDrivesOffIsWarnedOf) {
  const ConfigResult warned =
      config_from_overrides({"learning.signal=mix", "signal.mix.error-centroid=1", "signal.mix.drives=0.5"});
  ASSERT_TRUE(warned.ok()) << warned.errors.front();
  ASSERT_EQ(warned.warnings.size(), 1u);
  EXPECT_EQ(warned.warnings.front().rfind("drives.enabled: the drives signal reads well-being", 0), 0u);
  EXPECT_TRUE(
      config_from_overrides({"learning.signal=mix", "signal.mix.error-centroid=1", "signal.mix.drives=0"})
          .warnings.empty());
  EXPECT_TRUE(config_from_overrides({"learning.signal=mix", "signal.mix.error-centroid=1",
                                     "signal.mix.drives=0.5", "drives.enabled=true"})
                  .warnings.empty());
}

// A body's shape and behaviour are choices like the others, refused in their own words.
TEST(Bodies, AnUnknownShapeOrBehaviourIsRefusedNamingTheKnownOnes) {
  EXPECT_EQ(only_error(config_from_overrides({"body.decoy.shape=cube"})),
            "--set body.decoy.shape=cube: body.decoy.shape: unknown shape \"cube\" (known: pioneer, panel, "
            "food)");
  EXPECT_EQ(only_error(config_from_overrides({"body.decoy.behaviour=dance"})),
            "--set body.decoy.behaviour=dance: body.decoy.behaviour: unknown behaviour \"dance\" (known: "
            "wall-follow, stationary, orbit, random-walk, flicker)");
}
