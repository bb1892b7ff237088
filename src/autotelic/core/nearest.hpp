#pragma once
// The known name nearest a mistyped one, for "did you mean" in messages about flags and config keys.

#include <span>
#include <string>
#include <string_view>

namespace autotelic::core {

/// The Levenshtein distance of `a` and `b`: the fewest single-character insertions, deletions and
/// substitutions that turn one into the other.
int edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest `typed`, or "" when none is close: one at edit distance 1 if there is one; else the
/// first candidate that `typed` (two characters or more) begins; else the one of least edit distance when
/// that is at most `max_distance` and less than `typed`'s length (so a short guess is not matched to
/// anything). Ties go to the earlier candidate.
std::string nearest(std::string_view typed, std::span<const std::string> candidates, int max_distance = 3);

}  // namespace autotelic::core
