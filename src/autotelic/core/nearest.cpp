#include "autotelic/core/nearest.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace autotelic::core {

int edit_distance(std::string_view a, std::string_view b) {
  // One row of the Wagner-Fischer table at a time.
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearest(std::string_view typed, std::span<const std::string> candidates, int max_distance) {
  const std::string* best = nullptr;
  int best_distance = max_distance + 1;
  for (const std::string& c : candidates) {
    const int d = edit_distance(typed, c);
    if (d < best_distance && d < static_cast<int>(typed.size())) {
      best = &c;
      best_distance = d;
    }
  }
  // One slip is the likeliest mistake; then a name cut short ("init" for "init-network"), which is far by
  // distance; then the rest of what is close.
  if (best != nullptr && best_distance <= 1) return *best;
  if (typed.size() >= 2) {
    for (const std::string& c : candidates) {
      if (c.size() > typed.size() && std::string_view(c).substr(0, typed.size()) == typed) return c;
    }
  }
  return best != nullptr ? *best : "";
}

}  // namespace autotelic::core
