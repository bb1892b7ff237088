#pragma once
// The config's visitors (config.cpp: each a struct with `key(name, field, doc, const Range*)`) as a
// core::KeyVisitor, for the rooms that list their keys through that interface (agent/learners.hpp): every
// key reaches the visitor exactly as if config.cpp's visit_keys had listed it, so parsing, printing,
// `autotelic keys` and the range checks treat it alike.

#include <algorithm>
#include <span>
#include <string>
#include <string_view>

#include "autotelic/core/keys.hpp"
#include "autotelic/experiment/config.hpp"

namespace autotelic::experiment {

/// `V` seen as a core::KeyVisitor.
template <class V>
class ConfigKeyVisitor final : public core::KeyVisitor {
 public:
  explicit ConfigKeyVisitor(V& v) : v_(v) {}

  void key(std::string_view name, double& field, std::string_view doc, const core::KeyRange& r) override {
    number(name, field, doc, r);
  }
  void key(std::string_view name, float& field, std::string_view doc, const core::KeyRange& r) override {
    number(name, field, doc, r);
  }
  void key(std::string_view name, int& field, std::string_view doc, const core::KeyRange& r) override {
    number(name, field, doc, r);
  }
  void key(std::string_view name, bool& field, std::string_view doc) override {
    v_.key(name, field, doc, static_cast<const Range*>(nullptr));
  }
  void key(std::string_view name, std::string& field, std::string_view doc) override {
    v_.key(name, field, doc, static_cast<const Range*>(nullptr));
  }

  // The visitor sees a string key. A value it sets that is none of the names is refused as a choice enum's
  // is: the parser's error (its `error`) names them, and the field keeps its value; the range checker (its
  // `problems`) names a field that already holds another name (a Config built in code).
  void choice(std::string_view name, std::string& field, std::span<const std::string_view> names,
              std::string_view doc) override {
    const auto known = [&](const std::string& s) {
      return std::find(names.begin(), names.end(), s) != names.end();
    };
    if constexpr (requires { v_.problems.emplace_back(std::string(), std::string()); }) {
      if (!known(field)) v_.problems.emplace_back(std::string(name), must_be_one_of(names, field));
    }
    std::string text = field;
    v_.key(name, text, doc, static_cast<const Range*>(nullptr));
    if (text == field) return;
    if (known(text)) {
      field = std::move(text);
    } else if constexpr (requires { v_.error = std::string(); }) {
      v_.error = must_be_one_of(names, text);
    }
  }

 private:
  template <class T>
  void number(std::string_view name, T& field, std::string_view doc, const core::KeyRange& r) {
    const Range range{r.lo, r.hi, r.lo_open, r.hi_open};
    v_.key(name, field, doc, &range);
  }

  static std::string must_be_one_of(std::span<const std::string_view> names, const std::string& got) {
    std::string list;
    for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
    return "must be one of " + list + " (got \"" + got + "\")";
  }

  V& v_;
};

}  // namespace autotelic::experiment
