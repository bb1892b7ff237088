#pragma once
// The banks of S and P (docs/how-to/senses.md): S is the concatenation of the senses' banks in the config's
// order, P that of the predicted ones. The learner and the signals see banks (name, shape, each cell's
// bearing), never robots; sim/senses/ makes the layout from the senses.

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace autotelic::core {

/// One sense's cells in S (and in P when it is predicted).
struct Bank {
  std::string name;       ///< the sense: "camera", "sonar", "heading", "error"
  int width = 0;          ///< cells per row (a ring or a compass is one row)
  int height = 1;         ///< rows
  bool predicted = true;  ///< in P as well as in S
  double weight = 1.0;    ///< `sense.NAME.weight`: how much its cells count in the signals
  int s_offset = 0;       ///< its first cell in S
  int p_offset = -1;      ///< its first cell in P; -1 when not predicted
  /// Per cell, its bearing from the robot's heading, rad, left positive; empty when its cells have none
  /// (a compass, an error map).
  std::vector<double> cell_bearing_rad;

  int size() const { return width * height; }
  bool has_bearings() const { return !cell_bearing_rad.empty(); }
};

/// The banks of S in order, with the sizes of S and P.
struct BankLayout {
  std::vector<Bank> banks;
  int s_size = 0;  ///< cells of S
  int p_size = 0;  ///< cells of P (the predicted banks')

  /// The bank named `name`, or nullptr.
  const Bank* find(std::string_view name) const {
    for (const Bank& b : banks) {
      if (b.name == name) return &b;
    }
    return nullptr;
  }
  /// True when P is S cell for cell (every bank predicted): S_t needs no gathering into P's layout. An
  /// empty layout (a learner made by hand) is the camera alone, so it is.
  bool p_is_s() const { return p_size == s_size; }
  /// The predicted banks, in P's order.
  int predicted_count() const {
    return static_cast<int>(
        std::count_if(banks.begin(), banks.end(), [](const Bank& b) { return b.predicted; }));
  }
  /// "camera 40x10 (predicted), sonar 16x1 (predicted)": what a file's layout says, for messages.
  std::string describe() const {
    std::string out;
    for (const Bank& b : banks) {
      out += (out.empty() ? "" : ", ") + b.name + " " + std::to_string(b.width) + "x" +
             std::to_string(b.height) + (b.predicted ? " (predicted)" : "");
    }
    return out.empty() ? "the camera alone (the paper's)" : out;
  }
};

/// True when two layouts have the same banks (names, shapes, predicted or not) in the same order; weights
/// and bearings are the config's business, not a file's.
inline bool same_banks(const BankLayout& a, const BankLayout& b) {
  if (a.banks.size() != b.banks.size()) return false;
  for (std::size_t i = 0; i < a.banks.size(); ++i) {
    const Bank& x = a.banks[i];
    const Bank& y = b.banks[i];
    if (x.name != y.name || x.width != y.width || x.height != y.height || x.predicted != y.predicted)
      return false;
  }
  return true;
}

/// Copies the predicted banks' cells of S (`s`, layout.s_size values) into `p_layout` (layout.p_size), in
/// P's order. Never allocates.
inline void gather_predicted(const BankLayout& layout, std::span<const float> s, std::span<float> p_layout) {
  for (const Bank& b : layout.banks) {
    if (!b.predicted) continue;
    std::copy_n(s.begin() + b.s_offset, b.size(), p_layout.begin() + b.p_offset);
  }
}

}  // namespace autotelic::core
