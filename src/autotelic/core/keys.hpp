#pragma once
// A room's config keys seen through one interface: a room that cannot see the config (a learner in agent/,
// registered at run time) lists its keys by calling a KeyVisitor, and the config (experiment/config.cpp)
// hands it one that parses, prints, checks or lists them as it does every other key.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "autotelic/core/check.hpp"
#include "autotelic/core/choices.hpp"

namespace autotelic::core {

/// The values a numeric key accepts: lo to hi, each end closed (the bound itself is accepted) or open.
struct KeyRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  ///< true: lo itself is refused
  bool hi_open = false;  ///< true: hi itself is refused
};
constexpr KeyRange closed_range(double lo, double hi) { return {lo, hi, false, false}; }    ///< [lo, hi]
constexpr KeyRange open_low_range(double lo, double hi) { return {lo, hi, true, false}; }   ///< (lo, hi]
constexpr KeyRange open_high_range(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)

/// What a room's visit_keys calls, once per key: a number with its range, a boolean or string without, a
/// choice with its names. The config's visitor parses a value into the field, writes it, lists it or checks
/// it; the room never knows which.
class KeyVisitor {
 public:
  virtual ~KeyVisitor() = default;
  virtual void key(std::string_view name, double& field, std::string_view doc, const KeyRange& range) = 0;
  virtual void key(std::string_view name, float& field, std::string_view doc, const KeyRange& range) = 0;
  virtual void key(std::string_view name, int& field, std::string_view doc, const KeyRange& range) = 0;
  virtual void key(std::string_view name, bool& field, std::string_view doc) = 0;
  virtual void key(std::string_view name, std::string& field, std::string_view doc) = 0;
  /// A string that must be one of `names`: a parser refuses any other, naming them, and leaves `field` alone.
  virtual void choice(std::string_view name, std::string& field, std::span<const std::string_view> names,
                      std::string_view doc) = 0;

  /// A choice key held as an enum with its names (core/choices.hpp), visited as its name.
  template <class E>
  requires requires(E e) { choices(e); }
  void choice(std::string_view name, E& field, std::string_view doc) {
    constexpr std::size_t kMaxNames = 16;
    const auto named = choices(field);
    AUTOTELIC_ASSERT(named.size() <= kMaxNames);
    std::array<std::string_view, kMaxNames> names{};
    for (std::size_t i = 0; i < named.size(); ++i) names[i] = named[i].name;
    std::string text(name_of(named, field));
    choice(name, text, std::span<const std::string_view>(names.data(), named.size()), doc);
    parse_named(named, text, field);  // the visitor accepted only one of the names
  }
};

}  // namespace autotelic::core
