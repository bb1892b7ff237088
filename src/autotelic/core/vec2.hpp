#pragma once
// A small 2-D vector for the arena's geometry, in metres.

#include <cmath>
#include <numbers>

namespace autotelic::core {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
/// The unit vector at angle `rad` (counter-clockwise from +x).
inline Vec2 unit(double rad) { return {std::cos(rad), std::sin(rad)}; }

/// `rad` wrapped into (-pi, pi].
inline double wrap_angle(double rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // fmod is exact and returns an argument already in (0, 2 pi) unchanged: only others need the call.
  double a = rad + std::numbers::pi;
  if (!(a > 0.0 && a < kTwoPi)) a = std::fmod(a, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

/// pi, the one constant every room uses.
inline constexpr double kPi = std::numbers::pi;

/// Degrees to radians and back, the one conversion every room uses.
constexpr double deg_to_rad(double deg) { return deg * (std::numbers::pi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / std::numbers::pi); }

}  // namespace autotelic::core
