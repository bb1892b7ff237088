#include "autotelic/experiment/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>

#include "autotelic/core/check.hpp"

#include "autotelic/experiment/trial_spec.hpp"
#include "autotelic/learn/signals/registry.hpp"

namespace autotelic::experiment {
namespace {

// Every key of a Config, once. V has `key(name, field, doc)` for each field type.
// The body the paper's keys `decoy.*` and `stationary_decoy.*` configure (sim::ArenaParams's defaults
// always hold both).
template <class C>  // Config or const Config
auto& named_body(C& c, std::string_view name) {
  for (auto& b : c.world.bodies) {
    if (b.name == name) return b;
  }
  AUTOTELIC_ASSERT(false);
  return c.world.bodies.front();
}

template <class V>
void visit_keys(Config& c, V& v) {
  sim::BodyParams& decoy = named_body(c, "decoy");
  sim::BodyParams& stationary = named_body(c, "stationary_decoy");
  v.key("run.seed", c.run.seed,
        "the run's seed: every random stream (weights, motor sampling, world) derives from it");
  v.key("run.trials", c.run.trials, "trials to run; a trial is both legs of the decoy's journey");
  v.key("run.controller", c.run.controller, "who turns the developing robot: \"learner\" or \"handcoded\"");
  v.key("run.random_heading", c.run.random_heading,
        "first heading uniform in [0, 360) degrees from the seed");
  v.key("run.initial_heading_deg", c.run.initial_heading_deg,
        "first heading when random_heading is false, degrees");
  v.key("run.init_network", c.run.init_network,
        "a saved network.bin to start the learner from (\"\" for fresh weights)");
  v.key("run.checkpoint_every", c.run.checkpoint_every,
        "checkpoint every this many trials (0: only on SIGINT/SIGTERM)");
  v.key("run.frames", c.run.frames,
        "write the camera images of the first this many steps to frames/ (--frames)");

  v.key("world.wall_radius_m", c.world.wall_radius_m, "radius of the circular wall, m");
  v.key("world.dt_s", c.world.dt_s, "length of one step, s");
  v.key("world.max_turn_deg_s", c.world.max_turn_deg_s,
        "fastest rotation of a robot, deg/s (motor level 0 or 8)");
  v.key("world.robot_length_m", c.world.robot.length_m,
        "robot box length along its heading, m (Pioneer 2DX)");
  v.key("world.robot_width_m", c.world.robot.width_m, "robot box width, m");
  v.key("world.max_leg_steps", c.world.max_leg_steps,
        "a leg that has not reached due south ends after this many steps");

  v.key("decoy.path_radius_m", decoy.wall_follow.path_radius_m,
        "distance from the centre the moving decoy keeps, m");
  v.key("decoy.speed_mps", decoy.wall_follow.speed_mps, "moving decoy's forward speed, m/s");
  v.key("decoy.gray", decoy.gray, "moving decoy's gray level in the camera image, (0, 1]");
  v.key("decoy.sensor_range_m", decoy.wall_follow.sensor_range_m, "range of the decoy's wall sensors, m");
  v.key("decoy.follow_gain", decoy.wall_follow.follow_gain,
        "wall following: turn per m of distance error, rad/s/m");
  v.key("decoy.follow_damping", decoy.wall_follow.follow_damping,
        "wall following: turn per m/s of distance change");
  v.key("decoy.avoid_distance_m", decoy.wall_follow.avoid_distance_m,
        "obstacle ahead closer than this: turn away, m");

  v.key("stationary_decoy.enabled", stationary.enabled, "put the stationary decoy in the arena");
  v.key("stationary_decoy.x_m", stationary.x_m, "its centre, m east of the arena centre");
  v.key("stationary_decoy.y_m", stationary.y_m, "its centre, m north of the arena centre");
  v.key("stationary_decoy.heading_deg", stationary.heading_deg, "its heading, degrees from east");
  v.key("stationary_decoy.gray", stationary.gray, "its gray level in the camera image, (0, 1]");

  v.key("camera.fov_deg", c.camera.fov_deg, "lens angle, degrees, centred on the heading");
  v.key("camera.rays", c.camera.rays, "blobfinder rays (blob-image columns); a multiple of camera.width");
  v.key("camera.blob_rows", c.camera.blob_rows, "blob-image rows; a multiple of camera.height");
  v.key("camera.robot_height_m", c.camera.robot_height_m, "synthetic robot height for blob rows, m");
  v.key("camera.deg_per_row", c.camera.deg_per_row, "vertical angle of one blob-image row, degrees");
  v.key("camera.width", c.camera.width, "gray image columns (S and P banks are width x height)");
  v.key("camera.height", c.camera.height, "gray image rows");

  v.key("tracker.gain", c.tracker.gain, "hand-coded tracker: motor levels per cell of centroid offset");
  v.key("tracker.search_levels", c.tracker.search_levels,
        "hand-coded tracker: levels from stop when searching");

  v.key("network.hidden", c.network.hidden, "hidden units (the context bank has as many)");
  v.key("network.init_range", c.network.init_range,
        "weights and biases start uniform in [-init_range, init_range]");
  v.key("network.momentum", c.network.momentum, "momentum of every weight update (conx's default is 0.9)");
  v.key("network.flat_spot", c.network.flat_spot, "conx's sigmoid-prime offset added to a(1 - a)");

  v.key("learning.signal", c.learning.signal, "reinforcement source: " + learn::signal_names());
  v.key("learning.eta_reward", c.learning.eta_reward, "step 5 learning rate on reward (r = +1)");
  v.key("learning.eta_punish", c.learning.eta_punish, "step 5 learning rate on punishment (r = -1)");
  v.key("learning.eta_predict", c.learning.eta_predict, "step 6 learning rate (prediction)");
  v.key("learning.context_on_skip", c.learning.context_on_skip,
        "C_t when r = 0 skips learning: \"keep\" C_(t-1), or \"hidden\" of the step-8 pass of t-1");
  v.key("learning.enabled", c.learning.enabled,
        "false: the learner never learns (steps 4-6 skipped), as in `autotelic eval`");
  v.key("learning.alpha_max", c.crbp.alpha_max, "CRBP steepness: alpha = alpha_max (1 - tau / 100)");

  v.key("signal.error_threshold", c.signal.centroid.error_threshold, "a cell counts when S_t - P_(t-1) exceeds this");
  v.key("signal.stay_put_cells", c.signal.centroid.stay_put_cells,
        "centroid moved less than this: it stayed put (cells)");
  v.key("signal.centred_cells", c.signal.centroid.centred_cells,
        "centroid within this of the centre: centred (cells)");

  v.key("record.trials", c.record.trials,
        "trials whose every step goes to recording.bin: first, mid, last, N or A-B, comma separated (\"\": "
        "none)");
}

// Sizes that follow from other keys rather than being keys themselves.
void derive(Config& c) {
  // In 64 bits: the sizes are validated after this, and an absurd width x height must not overflow first.
  const long long cells = static_cast<long long>(c.camera.width) * c.camera.height;
  c.network.state = c.network.prediction = static_cast<int>(std::clamp<long long>(cells, 0, 1 << 30));
  c.network.context = c.network.hidden;
  c.signal.centroid.width = c.camera.width;
  c.signal.centroid.height = c.camera.height;
  c.signal.centroid.center_col = 0.5 * (c.camera.width - 1);
  c.signal.centroid.center_row = 0.5 * (c.camera.height - 1);
}

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    default:
      return "a date or time";
  }
}

// Assigns a TOML value to a field of the matching type; returns an error text or "".
std::string assign(const toml::node& n, double& out) {
  if (!n.is_number()) return "expected a number, got " + std::string(type_name(n));
  // toml++'s value<double>() refuses integers a double cannot hold exactly (found by config_fuzz).
  out = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  return std::isfinite(out) ? "" : "expected a finite number";
}
std::string assign(const toml::node& n, float& out) {
  double d = 0.0;
  std::string e = assign(n, d);
  if (e.empty()) out = static_cast<float>(d);
  return e;
}
std::string assign(const toml::node& n, int& out) {
  if (!n.is_integer()) return "expected an integer, got " + std::string(type_name(n));
  const std::int64_t v = n.as_integer()->get();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    return "integer out of range";
  out = static_cast<int>(v);
  return "";
}
std::string assign(const toml::node& n, std::uint64_t& out) {
  if (!n.is_integer()) return "expected an integer, got " + std::string(type_name(n));
  const std::int64_t v = n.as_integer()->get();
  if (v < 0) return "expected a non-negative integer";
  out = static_cast<std::uint64_t>(v);
  return "";
}
std::string assign(const toml::node& n, bool& out) {
  if (!n.is_boolean()) return "expected true or false, got " + std::string(type_name(n));
  out = n.as_boolean()->get();
  return "";
}
std::string assign(const toml::node& n, std::string& out) {
  if (!n.is_string()) return "expected a string, got " + std::string(type_name(n));
  out = n.as_string()->get();
  return "";
}
// A trial list: "first,44,last", 44, or ["first", 44, "last"], kept as its comma separated text.
std::string assign(const toml::node& n, TrialSpec& out) {
  auto item = [](const toml::node& v, std::string& text) {
    if (v.is_string()) {
      text = v.as_string()->get();
    } else if (v.is_integer()) {
      text = std::to_string(v.as_integer()->get());
    } else {
      return false;
    }
    return true;
  };
  std::string text;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) {
      std::string one;
      if (!item(v, one)) return "expected trials as strings or integers, got " + std::string(type_name(v));
      text += (text.empty() ? "" : ",") + one;
    }
  } else if (!item(n, text)) {
    return "expected a string such as \"first,44,last\", an integer or an array, got " +
           std::string(type_name(n));
  }
  out.text = std::move(text);
  return "";
}

// Finds the key `target` and assigns `node` to it.
struct Setter {
  std::string_view target;
  const toml::node* node;
  bool found = false;
  std::string error;
  template <class T>
  void key(std::string_view name, T& field, std::string_view) {
    if (name != target) return;
    found = true;
    error = assign(*node, field);
  }
};

std::string format_value(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string format_value(float v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string format_value(int v) { return std::to_string(v); }
std::string format_value(std::uint64_t v) { return std::to_string(v); }
std::string format_value(bool v) { return v ? "true" : "false"; }
std::string format_value(const std::string& v) {
  std::string s = "\"";
  for (char ch : v) {
    if (ch == '"' || ch == '\\') s += '\\';
    s += ch;
  }
  return s + "\"";
}
std::string format_value(const TrialSpec& v) { return format_value(v.text); }

std::string_view type_label(double) { return "number"; }
std::string_view type_label(float) { return "number"; }
std::string_view type_label(int) { return "integer"; }
std::string_view type_label(std::uint64_t) { return "integer"; }
std::string_view type_label(bool) { return "boolean"; }
std::string_view type_label(const std::string&) { return "string"; }
std::string_view type_label(const TrialSpec&) { return "trials"; }

struct TomlWriter {
  std::ostringstream out;
  std::string table;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc) {
    const auto dot = name.find('.');
    const std::string_view t = name.substr(0, dot);
    if (t != table) {
      out << (table.empty() ? "" : "\n") << "[" << t << "]\n";
      table = std::string(t);
    }
    out << name.substr(dot + 1) << " = " << format_value(field) << "  # " << doc << "\n";
  }
};

struct Describer {
  std::ostringstream out;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc) {
    out << name << " (" << type_label(field) << ", default " << format_value(field) << "): " << doc << "\n";
  }
};

struct KeyLister {
  std::vector<std::string> names;
  template <class T>
  void key(std::string_view name, T&, std::string_view) {
    names.emplace_back(name);
  }
};

bool is_table_name(std::string_view t) {
  Config c;
  KeyLister l;
  visit_keys(c, l);
  for (const auto& n : l.names) {
    if (std::string_view(n).substr(0, n.find('.')) == t) return true;
  }
  return false;
}

// A key's origin for messages: "file:line" or "--set key=value".
using Origins = std::map<std::string, std::string>;

// Applies one value; records its origin or an error.
void apply(Config& c, const std::string& key, const toml::node& node, const std::string& where,
           Origins& origins, std::vector<std::string>& errors) {
  Setter s{key, &node, false, {}};
  visit_keys(c, s);
  if (!s.found) {
    errors.push_back(where + ": unknown key '" + key + "' (`autotelic keys` lists them all)");
  } else if (!s.error.empty()) {
    errors.push_back(where + ": " + key + ": " + s.error);
  } else {
    origins[key] = where;
  }
}

void apply_table(Config& c, const toml::table& root, const std::string& path, Origins& origins,
                 std::vector<std::string>& errors) {
  for (const auto& [k, node] : root) {
    const std::string table(k.str());
    const std::string at = path + ":" + std::to_string(node.source().begin.line);
    if (!node.is_table()) {
      errors.push_back(at + ": unknown key '" + table + "' (keys live in tables such as [run] or [world])");
      continue;
    }
    if (!is_table_name(table)) {
      errors.push_back(at + ": unknown table [" + table + "] (`autotelic keys` lists them all)");
      continue;
    }
    for (const auto& [leaf, value] : *node.as_table()) {
      apply(c, table + "." + std::string(leaf.str()), value,
            path + ":" + std::to_string(value.source().begin.line), origins, errors);
    }
  }
}

void apply_overrides(Config& c, const std::vector<std::string>& overrides, Origins& origins,
                     std::vector<std::string>& errors) {
  for (const auto& o : overrides) {
    const std::string where = "--set " + o;
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      errors.push_back(where + ": expected key=value");
      continue;
    }
    const std::string key = o.substr(0, eq);
    const std::string text = o.substr(eq + 1);
    // The value is read as a TOML value; what does not parse as one is taken as a bare string.
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      parsed.clear();
    }
    if (parsed.size() == 1 && parsed.get("v")) {
      apply(c, key, *parsed.get("v"), where, origins, errors);
    } else {
      const toml::value<std::string> raw(text);
      apply(c, key, raw, where, origins, errors);
    }
  }
}

using Problems = std::vector<std::pair<std::string, std::string>>;  // key, message

Problems check(const Config& c) {
  Problems p;
  auto need = [&](bool ok, const char* key, const std::string& msg) {
    if (!ok) p.emplace_back(key, msg);
  };
  auto positive = [&](double v, const char* key) {
    need(v > 0.0, key, "must be > 0 (got " + format_value(v) + ")");
  };
  auto gray = [&](float v, const char* key) {
    need(v > 0.0f && v <= 1.0f, key, "must be in (0, 1] (got " + format_value(v) + ")");
  };
  const auto& w = c.world;
  const sim::BodyParams& decoy = named_body(c, "decoy");
  const sim::BodyParams& stationary = named_body(c, "stationary_decoy");
  need(c.run.trials >= 1 && c.run.trials <= 100000000, "run.trials",
       "must be in 1..100000000 (got " + std::to_string(c.run.trials) + ")");
  need(c.run.checkpoint_every >= 0, "run.checkpoint_every", "must be >= 0");
  need(c.run.frames >= 0 && c.run.frames <= 1000000, "run.frames", "must be in 0..1000000");
  need(c.run.init_network.empty() || c.run.controller == "learner", "run.init_network",
       "only the learner has a network (run.controller is \"" + c.run.controller + "\")");
  need(c.run.controller == "learner" || c.run.controller == "handcoded", "run.controller",
       "must be \"learner\" or \"handcoded\" (got \"" + c.run.controller + "\")");
  positive(w.wall_radius_m, "world.wall_radius_m");
  positive(w.dt_s, "world.dt_s");
  positive(w.max_turn_deg_s, "world.max_turn_deg_s");
  positive(w.robot.length_m, "world.robot_length_m");
  positive(w.robot.width_m, "world.robot_width_m");
  need(w.max_leg_steps >= 1 && w.max_leg_steps <= 1000000, "world.max_leg_steps",
       "must be in 1..1000000 (got " + std::to_string(w.max_leg_steps) + ")");
  const double half_diag = 0.5 * std::hypot(w.robot.length_m, w.robot.width_m);
  positive(decoy.wall_follow.path_radius_m, "decoy.path_radius_m");
  need(decoy.wall_follow.path_radius_m + half_diag < w.wall_radius_m && decoy.wall_follow.path_radius_m > 2 * half_diag,
       "decoy.path_radius_m",
       "the moving decoy must fit between the developing robot and the wall: path radius in (" +
           format_value(2 * half_diag) + ", " + format_value(w.wall_radius_m - half_diag) + ") m (got " +
           format_value(decoy.wall_follow.path_radius_m) + ")");
  positive(decoy.wall_follow.speed_mps, "decoy.speed_mps");
  gray(decoy.gray, "decoy.gray");
  positive(decoy.wall_follow.sensor_range_m, "decoy.sensor_range_m");
  need(decoy.wall_follow.follow_gain >= 0, "decoy.follow_gain", "must be >= 0");
  need(decoy.wall_follow.follow_damping >= 0, "decoy.follow_damping", "must be >= 0");
  need(decoy.wall_follow.avoid_distance_m >= 0, "decoy.avoid_distance_m", "must be >= 0");
  if (stationary.enabled) {
    const double r = std::hypot(stationary.x_m, stationary.y_m);
    need(r + half_diag < w.wall_radius_m && r > 2 * half_diag, "stationary_decoy.x_m",
         "the stationary decoy at (" + format_value(stationary.x_m) + ", " +
             format_value(stationary.y_m) +
             ") m must lie inside the wall and clear of the developing robot");
  }
  gray(stationary.gray, "stationary_decoy.gray");
  const auto& cam = c.camera;
  need(cam.fov_deg > 0 && cam.fov_deg < 180, "camera.fov_deg",
       "must be in (0, 180) (got " + format_value(cam.fov_deg) + ")");
  need(cam.width >= 1 && cam.width <= 1024, "camera.width", "must be in 1..1024");
  need(cam.height >= 1 && cam.height <= 1024, "camera.height", "must be in 1..1024");
  need(cam.rays >= 1 && cam.rays <= 16384 && cam.width >= 1 && cam.rays % cam.width == 0, "camera.rays",
       "must be a positive multiple of camera.width, at most 16384 (got " + std::to_string(cam.rays) + ")");
  need(cam.blob_rows >= 1 && cam.blob_rows <= 16384 && cam.height >= 1 && cam.blob_rows % cam.height == 0,
       "camera.blob_rows",
       "must be a positive multiple of camera.height, at most 16384 (got " + std::to_string(cam.blob_rows) +
           ")");
  positive(cam.robot_height_m, "camera.robot_height_m");
  positive(cam.deg_per_row, "camera.deg_per_row");
  need(c.tracker.gain > 0, "tracker.gain", "must be > 0");
  need(c.tracker.search_levels >= 0 && c.tracker.search_levels <= 4, "tracker.search_levels",
       "must be in 0..4");
  need(c.network.hidden >= 1 && c.network.hidden <= 4096, "network.hidden", "must be in 1..4096");
  need(c.network.init_range >= 0, "network.init_range", "must be >= 0");
  need(c.network.momentum >= 0 && c.network.momentum < 1, "network.momentum", "must be in [0, 1)");
  need(c.network.flat_spot >= 0, "network.flat_spot", "must be >= 0");
  need(learn::make_signal(c.learning.signal, c.signal) != nullptr, "learning.signal",
       "unknown signal \"" + c.learning.signal + "\" (known: " + learn::signal_names() + ")");
  need(c.learning.eta_reward >= 0, "learning.eta_reward", "must be >= 0");
  need(c.learning.eta_punish >= 0, "learning.eta_punish", "must be >= 0");
  need(c.learning.eta_predict >= 0, "learning.eta_predict", "must be >= 0");
  need(c.learning.context_on_skip == "keep" || c.learning.context_on_skip == "hidden",
       "learning.context_on_skip",
       "must be \"keep\" or \"hidden\" (got \"" + c.learning.context_on_skip + "\")");
  need(c.crbp.alpha_max >= 0, "learning.alpha_max", "must be >= 0");
  need(c.signal.centroid.error_threshold >= 0, "signal.error_threshold", "must be >= 0");
  need(c.signal.centroid.stay_put_cells >= 0, "signal.stay_put_cells", "must be >= 0");
  need(c.signal.centroid.centred_cells >= 0, "signal.centred_cells", "must be >= 0");
  std::vector<int> recorded;
  const std::string record_error = parse_recorded_trials(c.record.trials.text, c.run.trials, recorded);
  need(record_error.empty() || c.run.trials < 1, "record.trials", record_error);
  return p;
}

ConfigResult finish(Config c, const Origins& origins, std::vector<std::string> errors) {
  derive(c);
  if (errors.empty()) {
    for (const auto& [key, msg] : check(c)) {
      const auto it = origins.find(key);
      errors.push_back((it != origins.end() ? it->second + ": " : std::string()) + key + ": " + msg);
    }
  }
  return {std::move(c), std::move(errors)};
}

}  // namespace

ConfigResult load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {Config{}, {path + ": cannot read the config"}};
  std::ostringstream text;
  text << in.rdbuf();
  return load_config_text(text.str(), path, overrides);
}

ConfigResult load_config_text(std::string_view text, const std::string& path,
                              const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  std::vector<std::string> errors;
  toml::table parsed;
  try {
    parsed = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const std::string desc(e.description());
    if (!e.source().begin) {
      errors.push_back(path + ": cannot read the config: " + desc);
    } else {
      errors.push_back(path + ":" + std::to_string(e.source().begin.line) + ": malformed TOML: " + desc);
    }
    return {std::move(c), std::move(errors)};
  }
  apply_table(c, parsed, path, origins, errors);
  apply_overrides(c, overrides, origins, errors);
  return finish(std::move(c), origins, std::move(errors));
}

ConfigResult config_from_overrides(const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  std::vector<std::string> errors;
  apply_overrides(c, overrides, origins, errors);
  return finish(std::move(c), origins, std::move(errors));
}

std::vector<std::string> validate(const Config& config) {
  std::vector<std::string> out;
  for (const auto& [key, msg] : check(config)) out.push_back(key + ": " + msg);
  return out;
}

std::string to_toml(const Config& config) {
  Config c = config;
  TomlWriter w;
  visit_keys(c, w);
  return w.out.str();
}

std::string describe_keys() {
  Config c;
  Describer d;
  visit_keys(c, d);
  return d.out.str();
}

}  // namespace autotelic::experiment
