// Writing a config (config.hpp's to_toml, to_toml_values, key_values) and listing its keys (list_keys,
// describe_keys, describe_keys_markdown for `autotelic keys`), every value by format_value (toml_value.hpp).

#include <algorithm>
#include <sstream>
#include <string_view>
#include <utility>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/config_keys.hpp"
#include "autotelic/experiment/toml_value.hpp"

namespace autotelic::experiment {
namespace {

std::string_view type_label(double) { return "number"; }
std::string_view type_label(float) { return "number"; }
std::string_view type_label(int) { return "integer"; }
std::string_view type_label(std::uint64_t) { return "integer"; }
std::string_view type_label(bool) { return "boolean"; }
std::string_view type_label(const std::string&) { return "string"; }
std::string_view type_label(const TrialSpec&) { return "trials"; }
std::string_view type_label(const std::vector<std::string>&) { return "list"; }
template <core::Choice E>
std::string_view type_label(E) {
  return "string";
}

struct TomlWriter {
  std::ostringstream out;
  std::string table;
  bool comments = true;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc, const core::Range*) {
    auto dot = name.find('.');
    std::string_view t = name.substr(0, dot);
    if (dot == std::string_view::npos) {  // a key outside every table: visited first, written first
      out << name << " = " << format_value(field);
      if (comments) out << "  # " << doc;
      out << "\n";
      return;
    }
    if (t == "body") {
      // Bodies as an array of tables, each opened by its name: body.NAME.FIELD.
      const auto second = name.find('.', dot + 1);
      const std::string_view body = name.substr(dot + 1, second - dot - 1);
      if ("body." + std::string(body) != table) {
        table = "body." + std::string(body);
        out << "\n[[body]]\nname = " << format_value(std::string(body)) << "\n";
      }
      dot = second;
    } else if (t != table) {
      out << (table.empty() ? "" : "\n") << "[" << t << "]\n";
      table = std::string(t);
    }
    out << name.substr(dot + 1) << " = " << format_value(field);
    if (comments) out << "  # " << doc;
    out << "\n";
  }
};

struct KeyLister {
  std::vector<KeyInfo> keys;
  template <class T>
  void key(std::string_view name, T& field, std::string_view doc, const core::Range* range) {
    KeyInfo k{std::string(name), std::string(type_label(field)), format_value(field), std::string(doc), {}};
    if (range) k.range = *range;
    keys.push_back(std::move(k));
  }
  template <class T>
  void alias(std::string_view name, std::string_view of, T& field, const core::Range* range) {
    key(name, field, "the paper's name for " + std::string(of), range);
  }
};

}  // namespace

std::vector<KeyInfo> list_keys() {
  Config c;
  KeyLister l;
  visit_keys(c, l);
  return std::move(l.keys);
}

std::vector<std::pair<std::string, std::string>> key_values(const Config& config) {
  Config c = config;  // visit_keys hands out mutable fields; the lister only reads them
  KeyLister l;
  visit_keys(c, l);
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(l.keys.size());
  for (KeyInfo& k : l.keys) {
    if (k.doc.rfind("the paper's name for ", 0) == 0) continue;  // an alias repeats its body's key
    out.emplace_back(std::move(k.name), std::move(k.default_value));
  }
  return out;
}

std::string to_toml(const Config& config) {
  Config c = config;
  TomlWriter w;
  visit_keys(c, w);
  return w.out.str();
}

std::string to_toml_values(const Config& config) {
  Config c = config;
  TomlWriter w;
  w.comments = false;
  visit_keys(c, w);
  return w.out.str();
}

std::string describe_keys() {
  std::ostringstream out;
  for (const KeyInfo& k : list_keys()) {
    out << k.name << " (" << k.type << ", default " << k.default_value;
    if (k.range) out << ", range " << k.range->text(k.type == "integer");
    out << "): " << k.doc << "\n";
  }
  return out.str();
}

std::string key_group(std::string_view key) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) return std::string(key);
  if (key.substr(0, dot) == "body") return std::string(key.substr(0, key.find('.', dot + 1)));
  return std::string(key.substr(0, dot));
}

namespace {

// A Markdown table cell: '|' would end the cell, so it is escaped (GitHub's tables read "\|" as '|', in
// code spans too).
std::string cell(std::string_view text) {
  std::string s;
  for (const char ch : text) {
    if (ch == '|') s += '\\';
    s += ch;
  }
  return s;
}

}  // namespace

std::string describe_keys_markdown() {
  const std::vector<KeyInfo> keys = list_keys();
  std::vector<std::string> groups;  // in the order their first key comes
  for (const KeyInfo& k : keys) {
    const std::string g = key_group(k.name);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  std::ostringstream out;
  out << "# Config keys\n\n"
         "Every key of a config file (and of `--set key=value`), generated by `autotelic keys --markdown`.\n";
  for (const std::string& g : groups) {
    out << "\n## " << g
        << "\n\n| key | type | default | range | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const KeyInfo& k : keys) {
      if (key_group(k.name) != g) continue;
      out << "| `" << cell(k.name) << "` | " << k.type << " | `" << cell(k.default_value) << "` | "
          << (k.range ? cell(k.range->text(k.type == "integer")) : "") << " | " << cell(k.doc) << " |\n";
    }
  }
  return out.str();
}

}  // namespace autotelic::experiment
