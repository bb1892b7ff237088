#pragma once
// Shared scenes for tests and benchmarks: the paper's three configs (configs/*.toml), the homeostasis world
// and a tiny learner run (tests/data/tiny_learner.toml), each read and validated once per process.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "autotelic/experiment/config.hpp"

namespace autotelic::scenes {

/// The config `path` names; aborts with its errors when it does not load (a broken scene is a broken build).
inline experiment::Config load_scene(const std::string& path) {
  const experiment::ConfigResult r = experiment::load_config(path, {});
  if (!r.ok()) {
    for (const std::string& e : r.errors) std::fprintf(stderr, "scene %s: %s\n", path.c_str(), e.c_str());
    std::abort();
  }
  return r.config;
}

/// configs/paper-internal.toml: experiment 2, the error centroid.
inline const experiment::Config& paper_internal() {
  static const experiment::Config c = load_scene(std::string(AUTOTELIC_CONFIGS) + "/paper-internal.toml");
  return c;
}

/// configs/paper-external.toml: experiment 1, the visual centroid.
inline const experiment::Config& paper_external() {
  static const experiment::Config c = load_scene(std::string(AUTOTELIC_CONFIGS) + "/paper-external.toml");
  return c;
}

/// configs/handcoded.toml: the hand-coded tracker.
inline const experiment::Config& handcoded() {
  static const experiment::Config c = load_scene(std::string(AUTOTELIC_CONFIGS) + "/handcoded.toml");
  return c;
}

/// configs/homeostasis.toml: a mobile robot with food and drives (docs/how-to/drives.md).
inline const experiment::Config& homeostasis() {
  static const experiment::Config c = load_scene(std::string(AUTOTELIC_CONFIGS) + "/homeostasis.toml");
  return c;
}

/// tests/data/tiny_learner.toml: a learner for 3 trials, seed 1, nothing recorded beyond the defaults.
inline const experiment::Config& tiny() {
  static const experiment::Config c =
      load_scene(std::string(AUTOTELIC_CONFIGS) + "/../tests/data/tiny_learner.toml");
  return c;
}

/// `base` with `trials` trials and seed `seed`.
inline experiment::Config with(const experiment::Config& base, int trials, std::uint64_t seed) {
  experiment::Config c = base;
  c.run.trials = trials;
  c.run.seed = seed;
  return c;
}

}  // namespace autotelic::scenes
