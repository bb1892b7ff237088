#pragma once
// The Pioneer 2's ring of 16 sonars (docs/how-to/senses.md): each cell reads the nearest wall or body within
// its cone, up to a maximum range. Unlike the camera it feels every present body all around, whatever its
// gray.

#include <array>
#include <span>

#include "autotelic/core/rng.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::sim {

/// The ring's sonars, one cell each.
inline constexpr int kSonarCells = 16;

/// Sonar bearings relative to the heading, degrees, left positive, in cell order (ActivMedia's Pioneer 2
/// layout: eight at the front from the right side round to the left, eight at the back from the left round
/// to the right).
inline constexpr std::array<double, kSonarCells> kSonarBearingDeg = {
    -90, -50, -30, -10, 10, 30, 50, 90, 90, 130, 150, 170, -170, -150, -130, -90};

/// The most rays one cone takes (SonarParams::rays).
inline constexpr int kMaxSonarRays = 32;

/// Constant parameters of the sonar ring. Defaults from docs/beyond.md.
struct SonarParams {
  double cone_deg = 15.0;    ///< each sonar's cone, full angle (`sonar.cone_deg`), at most 180
  int rays = 5;              ///< rays per cone, 1..kMaxSonarRays, spread evenly across it, edges included
                             ///< when > 1 (one ray: the sonar's axis) (`sonar.rays`)
  double max_range_m = 5.0;  ///< farthest a sonar reads, > 0 (`sonar.max_range_m`)
  double noise_sigma = 0.0;  ///< `sonar.noise_sigma`, m: Gaussian noise on each range before it is turned
                             ///< into a cell (0: none)
};

/// The ring's 16 cells, written to `out` (kSonarCells floats): cell k = 1 - range_k / max_range, range_k the
/// nearest hit of any of its cone's rays with the circular wall of radius `wall_radius_m` (wall_range) or
/// the box of any *present* body (whatever its gray: a gray-0 body is felt), capped at max_range (cell 0
/// then). The sonars sit at `eye` (inside the wall), turned by `heading_rad`. With noise_sigma > 0, each
/// range_k + noise_sigma * N(0, 1) (drawn from `rng`, the world stream, in cell order, one
/// core::Rng::normal_pair for each pair of cells as add_noise does), clamped to [0, max_range] before the
/// conversion; draws nothing when noise_sigma is 0. Pure apart from `rng`; never allocates.
void sense_sonar(const SonarParams& params, double wall_radius_m, core::Vec2 eye, double heading_rad,
                 std::span<const Body> bodies, core::Rng& rng, std::span<float> out);

/// Each cell's bearing from the heading, rad, left positive (kSonarBearingDeg), for the bearing fusion of the
/// signals.
std::array<double, kSonarCells> sonar_cell_bearings_rad();

}  // namespace autotelic::sim
