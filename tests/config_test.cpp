#include "autotelic/experiment/config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

using autotelic::run::Config;
using autotelic::run::ConfigResult;
using autotelic::run::load_config;

namespace {

std::string data(const std::string& name) { return std::string(AUTOTELIC_TEST_DATA) + "/" + name; }

// The one error of a result, or a failure naming how many there were.
std::string only_error(const ConfigResult& r) {
  EXPECT_EQ(r.errors.size(), 1u);
  return r.errors.empty() ? "" : r.errors.front();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The first error that mentions `key` ("" if none does).
std::string error_about(const ConfigResult& r, const std::string& key) {
  for (const auto& e : r.errors) {
    if (contains(e, key)) return e;
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsAreValid) { EXPECT_TRUE(autotelic::run::validate(Config{}).empty()); }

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
  // The decoy's path no longer fits either, which is a second error about another key.
  const ConfigResult r = load_config(data("negative_radius.toml"), {});
  const std::string e = error_about(r, "world.wall_radius_m:");
  EXPECT_TRUE(contains(e, "negative_radius.toml:3:")) << e;
  EXPECT_TRUE(contains(e, "must be > 0")) << e;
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
  EXPECT_TRUE(contains(e, "no_such_file.toml")) << e;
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

TEST(Config, IntegerIsAcceptedForANumberButNotTheOtherWay) {
  const auto f = data("tiny_handcoded.toml");
  EXPECT_TRUE(load_config(f, {"world.wall_radius_m=3"}).ok());
  EXPECT_FALSE(load_config(f, {"run.trials=2.5"}).ok());
}

TEST(Config, ResolvedTomlReadsBackToTheSameConfig) {
  ConfigResult r = load_config(data("tiny_handcoded.toml"),
                               {"network.momentum=0.9", "decoy.gray=0.7", "stationary_decoy.enabled=true"});
  ASSERT_TRUE(r.ok());
  const std::string text = autotelic::run::to_toml(r.config);
  const std::string path = testing::TempDir() + "/resolved.toml";
  std::ofstream(path) << text;
  const ConfigResult back = load_config(path, {});
  ASSERT_TRUE(back.ok()) << back.errors.front();
  EXPECT_EQ(autotelic::run::to_toml(back.config), text);
  EXPECT_FLOAT_EQ(back.config.network.momentum, 0.9f);
  EXPECT_TRUE(back.config.world.stationary.enabled);
}

TEST(Config, ImageSizeSetsTheNetworkBanks) {
  const ConfigResult r = load_config(data("tiny_handcoded.toml"), {"camera.width=20", "camera.rays=80"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.network.state, 200);
  EXPECT_EQ(r.config.network.prediction, 200);
  EXPECT_DOUBLE_EQ(r.config.signal.center_col, 9.5);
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
