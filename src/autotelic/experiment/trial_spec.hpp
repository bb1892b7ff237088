#pragma once
// Trials named as text, as record.trials names them: "first,mid,last", "1,44,2000", "40-48".

#include <string>
#include <string_view>
#include <vector>

namespace autotelic::experiment {

/// Trials named as text; in TOML a string, an integer or an array of both (experiment/config.hpp).
struct TrialSpec {
  std::string text;
  bool operator==(const TrialSpec&) const = default;
};

/// At most this many trials are recorded in one run (each may hold 2 * world.max_leg_steps steps, or
/// run.trial_steps).
inline constexpr int kMaxRecordedTrials = 50;

/// The trials `spec` names in a run of `trials` trials, sorted, each once. `spec` is a comma separated list
/// of "first", "mid" (trial (trials + 1) / 2), "last", a trial number N or a range "A-B"; "" or "none" names
/// none. Numbers past `trials` are left out, so a config may name trial 44 and still run with --trials 10.
/// Returns "" or what is wrong (a malformed item, a number below 1, more than kMaxRecordedTrials trials).
std::string parse_recorded_trials(std::string_view spec, int trials, std::vector<int>& out);

}  // namespace autotelic::experiment
