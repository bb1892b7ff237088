#pragma once
// The small machinery every room's keys are declared with. Beside each params struct, its room writes a
// `visit_keys(Params&, Keys<V>&)` naming each field's config key, its documentation and, for a number, the
// values it accepts; the config composes those visits, and parsing, validation, printing and
// `autotelic keys` all walk the same list.

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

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

}  // namespace autotelic::core
