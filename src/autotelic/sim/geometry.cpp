#include "autotelic/sim/geometry.hpp"

#include <cmath>

namespace autotelic::sim {
namespace {

using core::Vec2;

// The cosine and sine of -heading_rad, from one sincos: cos is even and sin odd to the bit in the C library,
// so these are the bits of cos(-heading_rad) and sin(-heading_rad).
Vec2 unit_neg(double heading_rad) {
  const Vec2 u = core::unit(heading_rad);
  return {u.x, -u.y};
}

}  // namespace

double ray_box_range(Vec2 origin, double dir_rad, const Body& b) {
  const Vec2 neg = unit_neg(b.heading_rad);
  const double c = neg.x, s = neg.y;
  const Vec2 o = origin - b.pos;
  const Vec2 lo{c * o.x - s * o.y, s * o.x + c * o.y};
  const Vec2 d{std::cos(dir_rad - b.heading_rad), std::sin(dir_rad - b.heading_rad)};
  const double half[2] = {0.5 * b.length_m, 0.5 * b.width_m};
  const double org[2] = {lo.x, lo.y};
  const double dir[2] = {d.x, d.y};
  return detail::slab_range(half, org, dir);
}

BoxFrame box_frame(const Body& b) { return box_frame(b, core::unit(b.heading_rad)); }

BoxFrame box_frame(const Body& b, Vec2 along) {
  // cos is even and sin odd to the bit: (along.x, -along.y) are the bits of cos and sin of -heading.
  return {b.pos, along.x, -along.y, 0.5 * b.length_m, 0.5 * b.width_m};
}

}  // namespace autotelic::sim
