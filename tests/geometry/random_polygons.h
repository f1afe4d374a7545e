// Test helpers for the geometry module: random simple polygons and independent oracles
// (shoelace area, winding number) written without the code under test.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "viscon/geometry/polygon.h"

namespace viscon::test {

/// A random star-shaped simple polygon around `centre`: k vertices at increasing angles
/// with radii in [rmin, rmax] (counter-clockwise, hence simple).
inline std::vector<Vec2> randomStar(std::mt19937& rng, const Vec2& centre, int k, double rmin,
                                    double rmax) {
  std::uniform_real_distribution<double> radius(rmin, rmax), jitter(0.1, 0.9);
  std::vector<Vec2> v;
  for (int i = 0; i < k; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + jitter(rng)) / k;
    const double r = radius(rng);
    v.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return v;
}

/// Shoelace area (signed: > 0 counter-clockwise).
inline double shoelace(const std::vector<Vec2>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

/// Winding number of the closed polyline `v` around p, by summing signed angles.
inline int windingNumber(const std::vector<Vec2>& v, const Vec2& p) {
  double total = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i] - p, b = v[(i + 1) % v.size()] - p;
    total += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return static_cast<int>(std::lround(total / (2.0 * std::numbers::pi)));
}

/// Distance from p to the segment [a, b].
inline double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + s * e - p).norm();
}

/// Distance from p to the boundary of the closed polyline `v`.
inline double distanceToBoundary(const std::vector<Vec2>& v, const Vec2& p) {
  double d = INFINITY;
  for (std::size_t i = 0; i < v.size(); ++i)
    d = std::min(d, distanceToSegment(p, v[i], v[(i + 1) % v.size()]));
  return d;
}

/// Perimeter of the closed polyline `v`.
inline double perimeter(const std::vector<Vec2>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) s += (v[(i + 1) % v.size()] - v[i]).norm();
  return s;
}

/// A square of side `side` centred at `c`, rotated by `angle` (counter-clockwise list).
inline std::vector<Vec2> square(const Vec2& c, double side, double angle) {
  std::vector<Vec2> v;
  for (int i = 0; i < 4; ++i) {
    const double a = angle + std::numbers::pi / 4 + i * std::numbers::pi / 2;
    v.push_back(c + side / std::sqrt(2.0) * Vec2(std::cos(a), std::sin(a)));
  }
  return v;
}

}  // namespace viscon::test
