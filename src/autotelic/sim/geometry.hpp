#pragma once
// The ray geometry the senses share: a ray against a body's box (the camera's columns, the sonar's cones).
// The wall's side of it is wall_range in arena.hpp.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "autotelic/core/vec2.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::sim {

/// The most bodies one sense takes (a render, a sonar ring).
inline constexpr int kMaxBodies = 16;

/// Distance along the ray from `origin` at angle `dir_rad` to the box `body`; +inf when it misses.
double ray_box_range(core::Vec2 origin, double dir_rad, const Body& body);

/// A box in its own frame, for many rays against it: its rotation is computed once.
struct BoxFrame {
  core::Vec2 pos;
  double cos_neg = 1.0, sin_neg = 0.0;  ///< cos and sin of -heading
  double half_length = 0.0, half_width = 0.0;
};

/// The frame of `body`.
BoxFrame box_frame(const Body& body);
/// The same frame from `along`, core::unit(body.heading_rad), for a caller that has it already.
BoxFrame box_frame(const Body& body, core::Vec2 along);

/// As ray_box_range, for a ray of unit direction `dir` (its cos and sin) against a box's frame: one
/// rotation instead of two sines and cosines per ray and box. Within a few ulps of ray_box_range. `depth`,
/// when given, receives how far the ray runs inside the box (0 for a miss). Defined below, in the header:
/// the senses call it for many rays a step, and inlined it costs the sonar about a sixth less.
inline double ray_box_range(const BoxFrame& box, core::Vec2 origin, core::Vec2 dir, double* depth = nullptr);

namespace detail {

/// The slab test in a box's frame: `org` the ray's origin and `dir` its direction there, `half` the box's
/// half length and half width. `depth`, when given, receives how far the ray runs inside the box (exit minus
/// entry, 0 for a miss). The distance to the entry, +inf for a miss.
inline double slab_range(const double half[2], const double org[2], const double dir[2],
                         double* depth = nullptr) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t0 = 0.0, t1 = kInf;
  if (depth != nullptr) *depth = 0.0;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-15) {
      if (std::abs(org[k]) > half[k]) return kInf;
      continue;
    }
    double ta = (-half[k] - org[k]) / dir[k];
    double tb = (half[k] - org[k]) / dir[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  if (depth != nullptr) *depth = t1 - t0;
  return t0;
}

}  // namespace detail

inline double ray_box_range(const BoxFrame& box, core::Vec2 origin, core::Vec2 u, double* depth) {
  const double c = box.cos_neg, s = box.sin_neg;
  const core::Vec2 o = origin - box.pos;
  const double half[2] = {box.half_length, box.half_width};
  const double org[2] = {c * o.x - s * o.y, s * o.x + c * o.y};
  const double dir[2] = {c * u.x - s * u.y, s * u.x + c * u.y};
  return detail::slab_range(half, org, dir, depth);
}

}  // namespace autotelic::sim
