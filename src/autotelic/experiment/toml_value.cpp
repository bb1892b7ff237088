#include "autotelic/experiment/toml_value.hpp"

#include <cstdio>

#include "autotelic/experiment/toml_node.hpp"

namespace autotelic::experiment {

std::string toml_string(std::string_view text) {
  std::string s = "\"";
  for (const char ch : text) {
    switch (ch) {
      case '"':
        s += "\\\"";
        break;
      case '\\':
        s += "\\\\";
        break;
      case '\b':
        s += "\\b";
        break;
      case '\t':
        s += "\\t";
        break;
      case '\n':
        s += "\\n";
        break;
      case '\f':
        s += "\\f";
        break;
      case '\r':
        s += "\\r";
        break;
      default:
        // TOML's basic strings take any other character but the controls U+0000-U+001F and U+007F (DEL);
        // bytes from 0x80 are UTF-8 and stay as they are.
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          s += buf;
        } else {
          s += ch;
        }
    }
  }
  return s + "\"";
}

std::string toml_text(const toml::node& n) {
  if (const auto* s = n.as_string()) return toml_string(s->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* b = n.as_boolean()) return format_value(b->get());
  if (const auto* f = n.as_floating_point()) return format_value(f->get());
  if (const auto* a = n.as_array()) {
    std::string t = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k > 0) t += ", ";
      t += toml_text(*a->get(k));
    }
    return t + "]";
  }
  return "";
}

SetValue::SetValue(std::string_view text) {
  // What does not parse as a TOML value is taken as a bare string.
  try {
    holder_ = toml::parse("v = " + std::string(text));
  } catch (const toml::parse_error&) {
    holder_.clear();
  }
  if (holder_.size() != 1 || holder_.get("v") == nullptr) {
    holder_.clear();
    holder_.insert("v", std::string(text));
  }
}

std::string set_value_toml(std::string_view text) {
  const SetValue value(text);
  const std::string t = toml_text(value.node());
  return t.empty() ? toml_string(text) : t;
}

}  // namespace autotelic::experiment
