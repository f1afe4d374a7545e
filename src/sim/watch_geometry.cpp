#include "watch_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viscon/geometry/predicates.h"

namespace viscon::sim_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void addRing(const std::vector<Vec2>& v, bool reverse, std::vector<Segment>& out) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    out.push_back(reverse ? Segment{b, a} : Segment{a, b});
  }
}

// The u with lo ≤ c0 + c1 u ≤ hi, as an interval (empty when lo > hi on return).
std::pair<double, double> linearRange(double c0, double c1, double lo, double hi) {
  if (c1 == 0.0) return (c0 >= lo && c0 <= hi) ? std::pair(-kInf, kInf) : std::pair(kInf, -kInf);
  double u0 = (lo - c0) / c1, u1 = (hi - c0) / c1;
  if (u0 > u1) std::swap(u0, u1);
  return {u0, u1};
}

}  // namespace

RingSet::RingSet(const PolygonSet& region) {
  for (const PolygonWithHoles& p : region.polygons()) {
    addRing(p.outer().vertices(), false, segments_);
    for (const Polygon& h : p.holes()) addRing(h.vertices(), true, segments_);
  }
}

Containment RingSet::locate(const Vec2& p) const {
  // Winding number with exact orientation tests (Sunday's crossing rule): +1 for every
  // upward crossing with p on the left, −1 for every downward one with p on the right.
  int winding = 0;
  for (const Segment& s : segments_) {
    const Orientation o = orientation(s.a, s.b, p);
    if (o == Orientation::kCollinear && onSegment(s.a, s.b, p)) return Containment::kBoundary;
    if (s.a.y() <= p.y()) {
      if (s.b.y() > p.y() && o == Orientation::kCounterClockwise) ++winding;
    } else if (s.b.y() <= p.y() && o == Orientation::kClockwise) {
      --winding;
    }
  }
  return winding != 0 ? Containment::kInside : Containment::kOutside;
}

double RingSet::distance(const Vec2& p) const {
  double d = kInf;
  for (const Segment& s : segments_) d = std::min(d, distanceToSegment(p, s));
  return d;
}

bool RingSet::containsWithin(const Vec2& p, double tol) const {
  return !empty() && (locate(p) != Containment::kOutside || distance(p) <= tol);
}

std::optional<std::pair<double, double>> nearInterval(const Vec2& a, const Vec2& t, double length,
                                                      const Segment& s, double tol) {
  double lo = kInf, hi = -kInf;
  const auto keep = [&](double u0, double u1) {
    if (u0 > u1) return;
    lo = std::min(lo, u0);
    hi = std::max(hi, u1);
  };
  // The two end discs: |a + u t − c|² ≤ tol².
  for (const Vec2& c : {s.a, s.b}) {
    const Vec2 w = c - a;
    const double along = w.dot(t), across = cross2(t, w);
    const double h2 = tol * tol - across * across;
    if (h2 >= 0.0) keep(along - std::sqrt(h2), along + std::sqrt(h2));
  }
  // The band over the segment: 0 ≤ (p − s.a)·ts ≤ |s| and |cross(ts, p − s.a)| ≤ tol.
  const Vec2 e = s.b - s.a;
  const double len = e.norm();
  if (len > 0.0) {
    const Vec2 ts = e / len;
    const Vec2 w = a - s.a;
    const auto along = linearRange(w.dot(ts), t.dot(ts), 0.0, len);
    const auto across = linearRange(cross2(ts, w), cross2(ts, t), -tol, tol);
    keep(std::max(along.first, across.first), std::min(along.second, across.second));
  }
  lo = std::max(lo, 0.0);
  hi = std::min(hi, length);
  if (lo > hi) return std::nullopt;
  return std::pair(lo, hi);
}

}  // namespace viscon::sim_detail
