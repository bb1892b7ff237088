#pragma once
// The TOML value reader and writer (toml_value.hpp) on toml++'s nodes, for the code that parses TOML
// itself: the config's reading and a sweep file's.

#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace autotelic::experiment {

/// A parsed TOML value as format_value writes it (a string, integer, float, boolean or an array of them);
/// "" for any other node (a date or time, a table).
std::string toml_text(const toml::node& n);

/// The value of a `--set key=value`: `text` read as a TOML value, or, when it does not read as one, as a
/// bare string ("camera" as "camera", "[1, 2" as "[1, 2").
class SetValue {
 public:
  explicit SetValue(std::string_view text);
  /// The value read.
  const toml::node& node() const { return *holder_.get("v"); }

 private:
  toml::table holder_;  ///< { v = the value }
};

}  // namespace autotelic::experiment
