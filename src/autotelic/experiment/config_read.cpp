// Reading a config (config.hpp's load_config, load_config_text, config_from_overrides): a TOML file's
// tables and `--set key=value` overrides, each value assigned to its key's field after checking it as
// written against the key's range, then the checks of config_check.cpp.

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>

#include "autotelic/core/nearest.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/config_keys.hpp"
#include "autotelic/experiment/toml_node.hpp"
#include "autotelic/experiment/toml_value.hpp"

namespace autotelic::experiment {
namespace {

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

// Reads a number (an integer is taken as one) as parsed, before it is narrowed to its field.
std::string read_number(const toml::node& n, double& out) {
  if (!n.is_number()) return "expected a number, got " + std::string(type_name(n));
  // toml++'s value<double>() refuses integers a double cannot hold exactly (found by config_fuzz).
  out = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  return std::isfinite(out) ? "" : "expected a finite number";
}
std::string read_integer(const toml::node& n, std::int64_t& out) {
  if (!n.is_integer()) return "expected an integer, got " + std::string(type_name(n));
  out = n.as_integer()->get();
  return "";
}

// Assigns a TOML value to a numeric field after checking the value as written against the key's range, so
// that a float key refuses 1e300 as out of range rather than holding inf. Returns an error text or "".
template <core::Numeric T>
std::string assign(const toml::node& n, T& out, const core::Range& range) {
  if constexpr (std::is_floating_point_v<T>) {
    double d = 0.0;
    if (std::string e = read_number(n, d); !e.empty()) return e;
    if (!range.contains(d)) return core::out_of_range(shortest(d), range, false);
    out = static_cast<T>(d);
  } else {
    std::int64_t i = 0;
    if (std::string e = read_integer(n, i); !e.empty()) return e;
    if (!range.contains(static_cast<double>(i))) return core::out_of_range(std::to_string(i), range, true);
    if (!std::in_range<T>(i)) return "integer out of range";  // only for a range wider than its field
    out = static_cast<T>(i);
  }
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
// A choice key: an enum with its names (core/choices.hpp), a body's shape and behaviour among them.
template <core::Choice E>
std::string assign(const toml::node& n, E& out) {
  std::string name;
  if (std::string e = assign(n, name); !e.empty()) return e;
  if (!core::parse_named(choices(out), name, out)) return core::unknown_choice<E>(name);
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

// A list of names (`senses`): ["camera", "sonar"], or the same comma separated in one string (for --set).
std::string assign(const toml::node& n, std::vector<std::string>& out) {
  std::vector<std::string> names;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) {
      if (!v.is_string())
        return "expected a list of names (strings), got " + std::string(type_name(v)) + " in it";
      names.push_back(v.as_string()->get());
    }
  } else if (n.is_string()) {
    std::string text = n.as_string()->get();
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']') text = text.substr(1, text.size() - 2);
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t comma = std::min(text.find(',', at), text.size());
      std::string one = text.substr(at, comma - at);
      const auto first = one.find_first_not_of(" \"'"), last = one.find_last_not_of(" \"'");
      one = first == std::string::npos ? "" : one.substr(first, last - first + 1);
      if (!one.empty()) names.push_back(one);
      at = comma + 1;
    }
  } else {
    return "expected a list of names such as [\"camera\", \"sonar\"], got " + std::string(type_name(n));
  }
  out = std::move(names);
  return "";
}

// Finds the key `target` and assigns `node` to it.
struct Setter {
  std::string_view target;
  const toml::node* node;
  bool found = false;
  std::string error;
  std::string canonical;  ///< the key found (an alias names the key it stands for)
  template <class T>
  void key(std::string_view name, T& field, std::string_view, const core::Range* range) {
    if (name != target) return;
    found = true;
    canonical = std::string(name);
    if constexpr (core::Numeric<T>) {
      error = assign(*node, field, *range);
    } else {
      error = assign(*node, field);
    }
  }
  template <class T>
  void alias(std::string_view name, std::string_view of, T& field, const core::Range* range) {
    if (name != target) return;
    key(name, field, "", range);
    canonical = std::string(of);
  }
};

// The name of every key of a Config, its bodies' and aliases included: what a mistyped key is matched to.
struct NameLister {
  std::vector<std::string> names;
  template <class T>
  void key(std::string_view name, T&, std::string_view, const core::Range*) {
    names.emplace_back(name);
  }
  template <class T>
  void alias(std::string_view name, std::string_view, T&, const core::Range*) {
    names.emplace_back(name);
  }
};

// "; did you mean 'K'?" naming the key of `c` nearest `key`, or "" when none is close.
std::string did_you_mean(Config& c, const std::string& key) {
  NameLister names;
  visit_keys(c, names);
  const std::string near = core::nearest(key, names.names);
  return near.empty() ? "" : "; did you mean '" + near + "'?";
}

bool is_table_name(std::string_view t) {
  for (const KeyInfo& k : list_keys()) {
    if (std::string_view(k.name).substr(0, k.name.find('.')) == t) return true;
  }
  return false;
}

// A key's origin for messages: "file:line" or "--set key=value".
using Origins = std::map<std::string, std::string>;

// Applies one value; records its origin or an error.
void apply(Config& c, const std::string& key, const toml::node& node, const std::string& where,
           Origins& origins, std::vector<std::string>& errors) {
  Setter s{key, &node, false, {}, {}};
  visit_keys(c, s);
  if (!s.found &&
      key.rfind(learn::kMixPrefix, 0) == 0) {  // a new part of the mix (check() refuses a bad name)
    c.signal.mix.parts.emplace(key.substr(learn::kMixPrefix.size()), 0.0);
    visit_keys(c, s);
  }
  if (!s.found && key.rfind("body.", 0) == 0) {
    const std::string name = key.substr(5, key.find('.', 5) - 5);
    std::string names;
    for (const sim::BodyParams& b : c.world.bodies) names += (names.empty() ? "" : ", ") + b.name;
    const bool known = std::any_of(c.world.bodies.begin(), c.world.bodies.end(),
                                   [&](const sim::BodyParams& b) { return b.name == name; });
    errors.push_back(where + ": unknown key '" + key + "' (" +
                     (known ? "`autotelic keys` lists a body's keys"
                            : "no body is named \"" + name + "\"; the bodies: " + names) +
                     ")" + did_you_mean(c, key));
  } else if (!s.found) {
    errors.push_back(where + ": unknown key '" + key + "' (`autotelic keys` lists them all)" +
                     did_you_mean(c, key));
  } else if (!s.error.empty()) {
    errors.push_back(where + ": " + key + ": " + s.error);
  } else {
    origins[key] = where;
    origins[s.canonical] = where;  // checks name the body.* key an alias stands for
  }
}

// [[body]] tables: each names a body (one of the defaults, or a new one) and sets its keys.
void apply_bodies(Config& c, const toml::node& node, const std::string& path, Origins& origins,
                  std::vector<std::string>& errors) {
  const std::string at = path + ":" + std::to_string(node.source().begin.line);
  const toml::array* bodies = node.as_array();
  if (bodies == nullptr || !bodies->is_array_of_tables()) {
    errors.push_back(at + ": body: expected [[body]] tables, each with a name");
    return;
  }
  std::vector<std::string> seen;
  for (const toml::node& entry : *bodies) {
    const toml::table& t = *entry.as_table();
    const std::string where = path + ":" + std::to_string(entry.source().begin.line);
    const toml::node* name_node = t.get("name");
    if (name_node == nullptr || !name_node->is_string()) {
      errors.push_back(where + ": body.name: every [[body]] needs a name (a string)");
      continue;
    }
    const std::string name = name_node->as_string()->get();
    if (!detail::good_body_name(name)) {
      errors.push_back(where + ": body.name: \"" + name +
                       "\" is not a body name (letters, digits, '_' and '-', at most 64)");
      continue;
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      errors.push_back(where + ": body." + name + ": a second [[body]] of the same name");
      continue;
    }
    seen.push_back(name);
    const bool exists = std::any_of(c.world.bodies.begin(), c.world.bodies.end(),
                                    [&](const sim::BodyParams& b) { return b.name == name; });
    if (!exists) {
      sim::BodyParams b;
      b.name = name;
      c.world.bodies.push_back(b);
    }
    for (const auto& [leaf, value] : t) {
      if (leaf.str() == "name") continue;
      apply(c, "body." + name + "." + std::string(leaf.str()), value,
            path + ":" + std::to_string(value.source().begin.line), origins, errors);
    }
  }
}

// The keys of table `prefix`; a table inside it ([sense.sonar], or sense.sonar.weight written dotted) adds
// its name to the key.
void apply_leaves(Config& c, const std::string& prefix, const toml::table& table, const std::string& path,
                  Origins& origins, std::vector<std::string>& errors) {
  for (const auto& [leaf, value] : table) {
    const std::string key = prefix + "." + std::string(leaf.str());
    const toml::table* inner = value.as_table();
    if (inner != nullptr && (prefix == "sense" || key == "signal.mix")) {
      apply_leaves(c, key, *inner, path, origins, errors);
      continue;
    }
    apply(c, key, value, path + ":" + std::to_string(value.source().begin.line), origins, errors);
  }
}

void apply_table(Config& c, const toml::table& root, const std::string& path, Origins& origins,
                 std::vector<std::string>& errors) {
  for (const auto& [k, node] : root) {
    const std::string table(k.str());
    const std::string at = path + ":" + std::to_string(node.source().begin.line);
    if (table == "body") {
      apply_bodies(c, node, path, origins, errors);
      continue;
    }
    if (!node.is_table()) {
      if (table == "senses") {  // the one key outside a table
        apply(c, table, node, at, origins, errors);
        continue;
      }
      errors.push_back(at + ": unknown key '" + table + "' (keys live in tables such as [run] or [world])");
      continue;
    }
    if (!is_table_name(table)) {
      std::vector<std::string> tables;
      for (const KeyInfo& key : list_keys()) {
        const std::string t = key.name.substr(0, key.name.find('.'));
        if (key.name.find('.') != std::string::npos &&
            std::find(tables.begin(), tables.end(), t) == tables.end())
          tables.push_back(t);
      }
      const std::string near = core::nearest(table, tables);
      errors.push_back(at + ": unknown table [" + table + "] (`autotelic keys` lists them all)" +
                       (near.empty() ? "" : "; did you mean [" + near + "]?"));
      continue;
    }
    apply_leaves(c, table, *node.as_table(), path, origins, errors);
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
    apply(c, o.substr(0, eq), SetValue(std::string_view(o).substr(eq + 1)).node(), where, origins, errors);
  }
}

ConfigResult finish(Config c, const Origins& origins, std::vector<std::string> errors) {
  detail::derive(c);
  if (errors.empty()) {
    for (const auto& [key, msg] : detail::check(c)) {
      const auto it = origins.find(key);
      errors.push_back((it != origins.end() ? it->second + ": " : std::string()) + key + ": " + msg);
    }
  }
  ConfigResult result{std::move(c), std::move(errors), {}, {}};
  if (result.ok()) result.warnings = config_warnings(result.config);
  return result;
}

}  // namespace

ConfigResult load_config(const std::string& path, const std::vector<std::string>& overrides) {
  // std::ifstream opens a directory without complaint and reads nothing from it, which would run the
  // defaults; so anything but a regular file (after symlinks) is refused by name first.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  auto refuse = [&](const std::string& why) { return ConfigResult{Config{}, {path + ": " + why}, {}, {}}; };
  if (st.type() == fs::file_type::not_found) return refuse("no such config file");
  if (ec) return refuse("cannot read the config: " + ec.message());
  if (fs::is_directory(st)) return refuse("is a directory, not a TOML config file");
  if (!fs::is_regular_file(st)) return refuse("not a regular file, not a TOML config file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return refuse(std::string("cannot read the config: ") + std::strerror(errno));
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
    return {std::move(c), std::move(errors), {}, {}};
  }
  apply_table(c, parsed, path, origins, errors);
  // Each key the file set and its line, from its origin "PATH:LINE" (before an override replaces it).
  std::map<std::string, int> file_lines;
  for (const auto& [key, where] : origins) {
    const std::string_view line = std::string_view(where).substr(path.size() + 1);
    int n = 0;
    if (std::from_chars(line.data(), line.data() + line.size(), n).ec == std::errc()) file_lines[key] = n;
  }
  apply_overrides(c, overrides, origins, errors);
  ConfigResult result = finish(std::move(c), origins, std::move(errors));
  result.file_lines = std::move(file_lines);
  return result;
}

ConfigResult config_from_overrides(const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  std::vector<std::string> errors;
  apply_overrides(c, overrides, origins, errors);
  return finish(std::move(c), origins, std::move(errors));
}

}  // namespace autotelic::experiment
