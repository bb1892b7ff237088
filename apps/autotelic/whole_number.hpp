#pragma once
// A flag's whole-number check that says what is wrong in words: the value, the range and, where one helps,
// another flag ("--seed 1-3": "not a whole number of 0 or more; for several seeds, --seeds 1-3"), in place
// of CLI11's "Value 1-3 not in range 0.000000 to 1797693134862315708..." (a 309-digit bound).

#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <string>

namespace autotelic::cli {

/// The largest value a flag's int may hold.
inline constexpr long long kIntMax = std::numeric_limits<int>::max();

/// Accepts a decimal whole number from `lo` to `hi` (`hi` at kIntMax or above is said as "or more"); else
/// "VALUE is not a whole number ..." followed by `hint` (e.g. "; for several seeds, --seeds VALUE", where
/// VALUE is replaced by what was typed).
inline CLI::Validator whole_number(long long lo, long long hi, std::string hint = "") {
  const std::string range = hi >= kIntMax ? "of " + std::to_string(lo) + " or more"
                                          : "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range, hint](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (!text.empty() && ec == std::errc() && ptr == end && v >= lo && v <= hi) return "";
        std::string h = hint;
        if (const auto at = h.find("VALUE"); at != std::string::npos) h.replace(at, 5, text);
        return "'" + text + "' is not a whole number " + range + h;
      },
      hi >= kIntMax && lo == 0   ? "NONNEGATIVE"
      : hi >= kIntMax && lo == 1 ? "POSITIVE"
                                 : range,
      "whole number");
}

}  // namespace autotelic::cli
