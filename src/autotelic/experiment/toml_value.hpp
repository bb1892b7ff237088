#pragma once
// The one writer of TOML values (config.toml, to_toml, `autotelic keys`, a sweep's sweep.toml, the command
// line's and Python's overrides) and the one reader of a `--set key=value`'s value (the config's, a sweep's
// [set], Python's `set=`), so that every value reads back as it was written.

#include <charconv>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/core/choices.hpp"
#include "autotelic/experiment/trial_spec.hpp"

namespace autotelic::experiment {

/// The shortest text that reads back as `v` ("0.1", "10", "1e+300"): a float's own digits, not its double's.
template <std::floating_point F>
std::string shortest(F v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

/// `text` as a TOML basic string: in double quotes, with '"' and '\' escaped, a backspace, tab, newline,
/// form feed and carriage return as \b \t \n \f \r, and every other control character (and DEL) as \uXXXX.
std::string toml_string(std::string_view text);

/// A number as TOML: it keeps a decimal point ("2.0"), so that it reads back as a number, not an integer.
template <std::floating_point F>
std::string format_value(F v) {
  std::string s = shortest(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
inline std::string format_value(int v) { return std::to_string(v); }
inline std::string format_value(std::uint64_t v) { return std::to_string(v); }
inline std::string format_value(bool v) { return v ? "true" : "false"; }
inline std::string format_value(const std::string& v) { return toml_string(v); }
/// A trial list as its comma separated text, a string.
inline std::string format_value(const TrialSpec& v) { return toml_string(v.text); }
/// A list of names as an array of strings: ["camera", "sonar"].
inline std::string format_value(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const std::string& one : v) s += (s.size() > 1 ? ", " : "") + toml_string(one);
  return s + "]";
}
/// A choice as its name, a string.
template <core::Choice E>
std::string format_value(E v) {
  return toml_string(core::name_of(choices(v), v));
}

/// A `--set key=value`'s value as the TOML it stands for: the value in the one form format_value writes
/// when `text` reads as a TOML string, number, boolean or array of them ("1e3" is 1000.0, "'a'" is "a"),
/// else `text` itself as a string (a bare word, a date).
std::string set_value_toml(std::string_view text);

}  // namespace autotelic::experiment
