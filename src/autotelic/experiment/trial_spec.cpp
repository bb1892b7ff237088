#include "autotelic/experiment/trial_spec.hpp"

#include <algorithm>
#include <charconv>

namespace autotelic::experiment {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A whole-string positive decimal integer; false for anything else.
bool parse_int(std::string_view s, long long& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

// A trial number of an item: a keyword or a decimal integer.
bool parse_trial(std::string_view s, int trials, long long& out) {
  if (s == "first") {
    out = 1;
  } else if (s == "mid") {
    out = (trials + 1) / 2;
  } else if (s == "last") {
    out = trials;
  } else {
    return parse_int(s, out);
  }
  return true;
}

std::string quoted(std::string_view s) {
  std::string q(1, '"');
  q += s;
  q += '"';
  return q;
}

}  // namespace

std::string parse_recorded_trials(std::string_view spec, int trials, std::vector<int>& out) {
  out.clear();
  spec = trim(spec);
  if (spec.empty() || spec == "none") return "";
  long long count = 0;
  std::vector<int> picked;
  while (true) {
    const std::size_t comma = spec.find(',');
    const std::string_view item = trim(spec.substr(0, comma));
    const std::size_t dash = item.find('-');
    long long lo = 0, hi = 0;
    const bool ok = dash == std::string_view::npos ? parse_trial(item, trials, lo) && (hi = lo, true)
                                                   : parse_trial(trim(item.substr(0, dash)), trials, lo) &&
                                                         parse_trial(trim(item.substr(dash + 1)), trials, hi);
    if (!ok) {
      return quoted(item) +
             " is not a trial: expected first, mid, last, a trial number N or a range A-B, comma separated";
    }
    if (lo < 1 || hi < lo) return quoted(item) + ": trials count from 1 and a range A-B needs A <= B";
    if (lo <= trials)
      count += std::min<long long>(hi, trials) - lo + 1;  // trials past the end record nothing
    if (count > kMaxRecordedTrials) {
      return "names more than " + std::to_string(kMaxRecordedTrials) +
             " trials (each keeps every step in memory)";
    }
    for (long long t = lo; t <= std::min<long long>(hi, trials); ++t) picked.push_back(static_cast<int>(t));
    if (comma == std::string_view::npos) break;
    spec.remove_prefix(comma + 1);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  out = std::move(picked);
  return "";
}

}  // namespace autotelic::experiment
