#pragma once
// The small machinery every room's keys are declared with. Beside each params struct, its room writes a
// `visit_keys(Params&, Keys<V>&)` naming each field's config key, its documentation and, for a number, the
// values it accepts; the config composes those visits, and parsing, validation, printing and
// `autotelic keys` all walk the same list. A room that cannot see the config (a learner in agent/, registered
// at run time) lists its keys through the KeyVisitor interface instead; the config hands it one
// (experiment/key_visitor.hpp) that parses, prints, checks or lists them as it does every other key.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "autotelic/core/check.hpp"
#include "autotelic/core/choices.hpp"

namespace autotelic::core {

/// The values a numeric key accepts: lo to hi, each end closed (the bound itself is accepted) or open.
/// Declared once per key, beside it, in its room's visit_keys; an infinite end is always open.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  ///< true: lo itself is refused
  bool hi_open = false;  ///< true: hi itself is refused
  /// True when `v` lies in the range; never for NaN.
  constexpr bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// As messages and `autotelic keys` write it: "[0, 10]", "(0, 1]", "[0, inf)"; an integer key's ends as
  /// integers.
  std::string text(bool integer) const;
};

/// No upper bound.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// [lo, hi]
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
/// (lo, hi]
constexpr Range open_low(double lo, double hi) { return {lo, hi, true, false}; }
/// [lo, hi)
constexpr Range open_high(double lo, double hi) { return {lo, hi, false, true}; }
/// (lo, hi)
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }

/// A range end as messages and `autotelic keys` write it: "-inf", "inf", an integer key's integer, else the
/// shortest text that reads back as `b`.
inline std::string bound_text(double b, bool integer) {
  if (std::isinf(b)) return b < 0 ? "-inf" : "inf";
  if (integer) return std::to_string(static_cast<long long>(b));
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, b);
  return std::string(buf, end);
}

inline std::string Range::text(bool integer) const {
  return std::string(lo_open ? "(" : "[") + bound_text(lo, integer) + ", " + bound_text(hi, integer) +
         (hi_open ? ")" : "]");
}

/// A value's refusal: "VALUE is out of range [lo, hi]".
inline std::string out_of_range(const std::string& value, const Range& r, bool integer) {
  return value + " is out of range " + r.text(integer);
}

/// A key whose value is a number (a bool is not one).
template <class T>
concept Numeric = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

/// What a visit_keys calls: a numeric key must come with its range (one without does not compile), any
/// other key comes without. The visitor V sees `key(name, field, doc, range)`, range nullptr for a
/// non-numeric key, and, if it has one, `alias(name, canonical, field, range)`.
template <class V>
struct Keys {
  V& v;
  /// A numeric key `name` of `field`, documented by `doc`, accepting `range`.
  template <Numeric T>
  void key(std::string_view name, T& field, std::string_view doc, const Range& range) {
    v.key(name, field, doc, &range);
  }
  /// A key that is not a number (a bool, a string, a choice, a list).
  template <class T>
  requires(!Numeric<T>) void key(std::string_view name, T& field, std::string_view doc) {
    v.key(name, field, doc, static_cast<const Range*>(nullptr));
  }
  /// `name` is another name of the key `canonical` (the paper's `decoy.*` for `body.decoy.*`): it is read
  /// and listed, never written (to_toml writes the canonical key) nor checked twice.
  template <class T>
  void alias(std::string_view name, std::string_view canonical, T& field, const Range* range) {
    if constexpr (requires { v.alias(name, canonical, field, range); })
      v.alias(name, canonical, field, range);
  }
};

/// The ranges of KeyVisitor's numeric keys.
using KeyRange = Range;  ///< the same ranges as Keys<V>'s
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
