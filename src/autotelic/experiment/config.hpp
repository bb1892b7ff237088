#pragma once
// The run's configuration: one TOML file plus `--set key=value` overrides, parsed once here into a Config
// of the modules' parameter structs. Defaults live in those structs and nowhere else; every key is listed
// once, beside its struct in its room's visit_keys, composed in config_keys.hpp, which parsing
// (config_read.cpp), validation (config_check.cpp), printing and `autotelic keys` (config_write.cpp) share.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/agent/forager.hpp"
#include "autotelic/agent/learner.hpp"
#include "autotelic/agent/tracker.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/experiment/trial_spec.hpp"
#include "autotelic/learn/crbp.hpp"
#include "autotelic/learn/signals/registry.hpp"
#include "autotelic/learn/srn.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace autotelic::experiment {

/// What a run does, beyond the world and the learner.
struct RunParams {
  std::uint64_t seed = 1;              ///< the run's one seed; every random stream derives from it
  int trials = 10;                     ///< trials to run (a trial is both legs)
  std::string controller = "learner";  ///< "learner" (the paper's developing robot), "handcoded", "forager"
  bool random_heading = true;          ///< developing robot's first heading uniform in [0, 360) from the seed
  double initial_heading_deg = 0.0;    ///< its first heading when random_heading is false
  std::string init_network;            ///< a saved network.bin to start from ("" for fresh weights)
  int checkpoint_every = 100;  ///< write a checkpoint every this many trials (0: only on SIGINT/SIGTERM)
  int frames = 0;              ///< write the camera images of the first this many steps (--frames)
};

/// Which trials keep every step for the report's figures (experiment/recording.hpp).
struct RecordParams {
  TrialSpec trials{"first,mid,last"};  ///< first, mid, last, N or A-B, comma separated; "" records none
};

/// Everything a run needs.
struct Config {
  RunParams run;
  sim::ArenaParams world;
  sim::CameraParams camera;
  sim::SensesParams senses;  ///< `senses`, `sense.*`, `sonar.*`: S's banks
  agent::TrackerParams tracker;
  agent::ForagerParams forager;  ///< `forager.*`: the hand-coded forager (a mobile robot)
  learn::SrnParams network;
  learn::CrbpParams crbp;
  learn::SignalParams signal;
  agent::LearningParams learning;
  RecordParams record;
};

/// The outcome of reading a config: the config and the errors found (empty when fine).
struct ConfigResult {
  Config config;
  std::vector<std::string> errors;    ///< each names the file or flag, the line where there is one, the key
  std::vector<std::string> warnings;  ///< allowed but likely not meant (config_warnings), each naming its key
  /// The line of the file each key the file sets is on (a paper's alias under both its names); none for a
  /// key left at its default or set only by an override.
  std::map<std::string, int> file_lines;
  bool ok() const { return errors.empty(); }
};

/// The values a numeric key accepts (core/keys.hpp), declared beside each key in its room's visit_keys.
using Range = core::Range;

/// One key of a Config, as `autotelic keys` describes it.
struct KeyInfo {
  std::string name;            ///< "table.key"
  std::string type;            ///< "number", "integer", "boolean", "string", "trials" or "list"
  std::string default_value;   ///< the default, as TOML
  std::string doc;             ///< what it does, with units
  std::optional<Range> range;  ///< every number and integer has one; the other types none
};

/// Every key, in the order of `autotelic keys` and of to_toml.
std::vector<KeyInfo> list_keys();

/// Every key of `config` (its bodies' included, aliases not) with its value as TOML, in list_keys' order.
std::vector<std::pair<std::string, std::string>> key_values(const Config& config);

/// Reads `path` (TOML), then applies `overrides` ("key=value", in order) and validates. A path that is
/// missing, not a regular file (a directory, a device) or unreadable is an error naming it.
ConfigResult load_config(const std::string& path, const std::vector<std::string>& overrides);

/// Parses `text` as if read from a file named `source_name` (for messages), then as load_config.
ConfigResult load_config_text(std::string_view text, const std::string& source_name,
                              const std::vector<std::string>& overrides);

/// Applies overrides to a default Config and validates (no file).
ConfigResult config_from_overrides(const std::vector<std::string>& overrides);

/// True when the run's trials carry the drives' measures (docs/how-to/drives.md): a mobile robot, or the
/// drives on.
inline bool has_drive_measures(const Config& config) {
  return config.world.mobile.mobile || config.world.drives.enabled;
}

/// What a valid config allows but a user likely did not mean (food a fixed robot cannot reach), each
/// naming its key.
std::vector<std::string> config_warnings(const Config& config);

/// Messages naming the key of every out-of-range value (with the value and the key's range) and of every
/// inconsistency between keys; empty means fine.
std::vector<std::string> validate(const Config& config);

/// The resolved config as TOML, every key, grouped by table; reading it back gives the same Config.
std::string to_toml(const Config& config);

/// The same without the comments: what the config says, whatever its keys' documentation says (the
/// checkpoint's tie to its config hashes this).
std::string to_toml_values(const Config& config);

/// One line per key: name, type, default, range (numeric keys) and what it does (for `autotelic keys`).
std::string describe_keys();

/// The group a key is listed under in describe_keys_markdown: its table ("run", "learning"), a body's
/// "body.NAME", or the key itself when it is outside every table ("senses").
std::string key_group(std::string_view key);

/// The same keys as describe_keys, in the same order, as Markdown (for `autotelic keys --markdown`): a
/// "# Config keys" heading, a line saying how it was made, then per group (key_group, in the order of its
/// first key) a "## GROUP" heading and a table | key | type | default | range | meaning |, '|' in a cell
/// escaped as "\|". The range is empty for a key that is not a number.
std::string describe_keys_markdown();

}  // namespace autotelic::experiment
