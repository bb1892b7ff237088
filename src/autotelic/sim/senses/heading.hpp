#pragma once
// A compass (docs/how-to/senses.md): a bank of cells, a bump at the developing robot's heading. Input only.

#include <span>

namespace autotelic::sim {

/// The compass's cells by default.
inline constexpr int kHeadingCells = 12;

/// Constant parameters of the compass. Defaults from docs/beyond.md.
struct HeadingParams {
  int cells = kHeadingCells;     ///< compass directions, evenly spaced, > 0
  double bump_width_deg = 30.0;  ///< how far either side of the heading the bump reaches, > 0
};

/// Writes the compass's cells to `out` (params.cells floats). Cell k stands for compass direction
/// k * 360 / cells degrees (counter-clockwise from east, the arena's angle convention); its value is
/// max(0, 1 - |wrapped(heading - direction_k)| / bump_width): a bump that peaks (1) at the heading and covers
/// bump_width either side, so with the defaults (30 deg, one cell spacing) the two cells nearest the heading
/// share it linearly. Never allocates.
void sense_heading(const HeadingParams& params, double heading_rad, std::span<float> out);

}  // namespace autotelic::sim
