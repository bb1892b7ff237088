#include "autotelic/sim/senses/sonar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "autotelic/core/check.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/sim/geometry.hpp"

namespace autotelic::sim {
namespace {

using core::Vec2;
constexpr double kInf = std::numeric_limits<double>::infinity();

// `a` turned by the unit vector `b` (the product of the two as complex numbers).
Vec2 turn_by(Vec2 a, Vec2 b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }

// (cos, sin) of `deg` degrees, at compile time (std::cos is not constexpr before C++26): the Taylor series
// on the angle folded into [0, 90] degrees, where no term exceeds pi / 2, so the sums are within an ulp or
// two of the exact values.
constexpr Vec2 unit_deg(double deg) {
  const bool negative = deg < 0.0;  // cos is even, sin odd
  double a = negative ? -deg : deg;
  const bool back = a > 90.0;  // cos(180 - a) = -cos(a), sin(180 - a) = sin(a)
  if (back) a = 180.0 - a;
  const double x = core::deg_to_rad(a);
  double c = 0.0, s = 0.0, term = 1.0;  // term: x^n / n!
  for (int n = 0; n < 30; ++n) {
    const double signed_term = (n / 2) % 2 == 0 ? term : -term;
    if (n % 2 == 0) {
      c += signed_term;
    } else {
      s += signed_term;
    }
    term *= x / (n + 1);
  }
  return {back ? -c : c, negative ? -s : s};
}

// Each sonar's axis relative to the heading, (cos, sin) of kSonarBearingDeg.
constexpr std::array<Vec2, kSonarCells> bearing_units() {
  std::array<Vec2, kSonarCells> u{};
  for (int k = 0; k < kSonarCells; ++k) u[k] = unit_deg(kSonarBearingDeg[k]);
  return u;
}
constexpr std::array<Vec2, kSonarCells> kBearingUnit = bearing_units();

// Directions kept as separate cosines and sines: arrays of doubles are left unset until written (an array of
// Vec2 would be zeroed on every call), and the loops over them vectorise.
struct Units {
  std::array<double, kMaxSonarRays> x, y;
  Vec2 operator[](int i) const { return {x[i], y[i]}; }
  void set(int i, Vec2 u) {
    x[i] = u.x;
    y[i] = u.y;
  }
};

// The rays' directions relative to their sonar's axis, (cos, sin) of each offset, ascending from the cone's
// right edge to its left: spread evenly, edges included (one ray: the axis). One sine and cosine per call,
// of the spacing (or half of it): the rays are turned out from the middle by it in mirrored pairs.
void ray_offsets(const SonarParams& p, Units& off) {
  const int n = p.rays;
  if (n == 1) {
    off.set(0, {1.0, 0.0});
    return;
  }
  const double spacing = core::deg_to_rad(p.cone_deg) / (n - 1);
  Vec2 step, ray;  // ray: the first offset left of the middle
  if (n % 2 == 1) {
    step = core::unit(spacing);
    ray = step;
    off.set(n / 2, {1.0, 0.0});
  } else {
    ray = core::unit(0.5 * spacing);
    step = turn_by(ray, ray);
  }
  for (int j = (n + 1) / 2; j < n; ++j) {
    off.set(j, ray);
    off.set(n - 1 - j, {ray.x, -ray.y});
    ray = turn_by(ray, step);
  }
}

// A body is skipped (for a cone, or a ray) only when it misses by more than this: far above the rounding of
// the directions and distances the tests are made of (~1e-15 m at these ranges).
constexpr double kCullMargin_m = 1e-9;

}  // namespace

void sense_sonar(const SonarParams& p, double wall_radius_m, Vec2 eye, double heading_rad,
                 std::span<const Body> bodies, core::Rng& rng, std::span<float> out) {
  static_assert(kSonarCells % 2 == 0, "the noise takes the cells in pairs");
  AUTOTELIC_ASSERT(static_cast<int>(out.size()) == kSonarCells);
  AUTOTELIC_ASSERT(p.rays >= 1 && p.rays <= kMaxSonarRays);
  AUTOTELIC_ASSERT(p.cone_deg >= 0.0 && p.cone_deg <= 180.0);
  AUTOTELIC_ASSERT(p.max_range_m > 0.0);
  const int n = p.rays;
  Units offset;
  ray_offsets(p, offset);
  const Vec2 turn = core::unit(heading_rad);
  std::array<Vec2, kSonarCells> axis;  // each sonar's axis, (cos, sin)
  for (int k = 0; k < kSonarCells; ++k) axis[k] = turn_by(turn, kBearingUnit[k]);

  // The wall. Along a unit direction d its range, -o.d + sqrt((o.d)^2 - (|o|^2 - R^2)), falls as o.d grows,
  // so a cone's nearest wall is along its ray of the greatest o.d: one square root per cone. From the
  // centre every ray's o.d is 0 and every ray meets the wall at the same range (R): one square root in all.
  std::array<double, kSonarCells> range;
  if (eye.x == 0.0 && eye.y == 0.0) {
    range.fill(std::min(p.max_range_m, wall_range_along(wall_radius_m, eye, axis[0])));
  } else {
    for (int k = 0; k < kSonarCells; ++k) {
      // o.d of ray j: the eye in the axis's frame, dotted with the ray's offset.
      const Vec2 e{dot(eye, axis[k]), cross(axis[k], eye)};
      int nearest_ray = 0;
      double best = -kInf;
      for (int j = 0; j < n; ++j) {
        const double od = e.x * offset.x[j] + e.y * offset.y[j];
        if (od > best) {
          best = od;
          nearest_ray = j;
        }
      }
      range[k] = std::min(p.max_range_m,
                          wall_range_along(wall_radius_m, eye, turn_by(axis[k], offset[nearest_ray])));
    }
  }

  // The bodies. Every ray lies within h of its axis (h the outermost ray's offset); a box lies within its
  // bounding circle (radius R, centre at d from the eye), which seen from outside it spans asin(R / d) about
  // its centre's direction. So a cone whose axis is farther than h + asin(R / d) from that direction cannot
  // meet the box: axis . rel < cos(h) sqrt(d^2 - R^2) - sin(h) R (as h <= pi / 2, h + asin(R / d) < pi). Nor
  // can a cone whose range is already no farther than the circle's nearest point, d - R, be lowered by it;
  // nor a ray whose line passes farther than R from the centre.
  const Vec2 edge = offset[n - 1];  // (cos h, sin h)
  for (const Body& b : bodies) {
    if (!b.present || !b.solid) continue;  // away this trial, or food (under the ring): not in the way
    const Vec2 rel = b.pos - eye;
    const double radius_sq = 0.25 * (b.length_m * b.length_m + b.width_m * b.width_m);
    const double radius = std::sqrt(radius_sq);
    const double dist_sq = dot(rel, rel);
    double reach = -kInf, nearest = 0.0;
    if (dist_sq > radius_sq) {
      reach = edge.x * std::sqrt(dist_sq - radius_sq) - edge.y * radius - kCullMargin_m;
      nearest = std::sqrt(dist_sq) - radius - kCullMargin_m;
    }
    const double miss_sq = (radius + kCullMargin_m) * (radius + kCullMargin_m);
    // The cones it may lower, as bits (worked out for all cones without a branch each).
    std::uint32_t cones = 0;
    for (int k = 0; k < kSonarCells; ++k) {
      cones |= static_cast<std::uint32_t>(range[k] > nearest && dot(axis[k], rel) >= reach) << k;
    }
    if (cones == 0) continue;
    const BoxFrame frame = box_frame(b, heading_unit(b));
    for (; cones != 0; cones &= cones - 1) {
      const int k = std::countr_zero(cones);
      for (int j = 0; j < n; ++j) {
        const Vec2 dir = turn_by(axis[k], offset[j]);
        const double across = cross(dir, rel);
        if (across * across > miss_sq) continue;
        range[k] = std::min(range[k], ray_box_range(frame, eye, dir));
      }
    }
  }

  // Noise on each range (one Box-Muller pair for two cells, as the camera's add_noise), then the cells.
  if (p.noise_sigma > 0.0) {
    for (int k = 0; k < kSonarCells; k += 2) {
      double a = 0.0, c = 0.0;
      rng.normal_pair(a, c);
      range[k] = std::clamp(range[k] + p.noise_sigma * a, 0.0, p.max_range_m);
      range[k + 1] = std::clamp(range[k + 1] + p.noise_sigma * c, 0.0, p.max_range_m);
    }
  }
  for (int k = 0; k < kSonarCells; ++k) out[k] = static_cast<float>(1.0 - range[k] / p.max_range_m);
}

std::array<double, kSonarCells> sonar_cell_bearings_rad() {
  std::array<double, kSonarCells> out{};
  for (int k = 0; k < kSonarCells; ++k) out[k] = core::deg_to_rad(kSonarBearingDeg[k]);
  return out;
}

}  // namespace autotelic::sim
