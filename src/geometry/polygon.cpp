#include "viscon/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"

namespace viscon {

namespace {

std::string edgeName(const std::vector<Vec2>& v, std::size_t i) {
  std::string s = "edge " + std::to_string(i) + " ";
  s.append(format(v[i])).append(" -> ").append(format(v[(i + 1) % v.size()]));
  return s;
}

// Throws unless `v` is a simple polygon of either orientation; returns its orientation.
Orientation validateSimple(const std::vector<Vec2>& v, std::string_view what) {
  const std::string w(what);
  const std::size_t n = v.size();
  if (n < 3)
    throw InputError(w + ": expected a polygon with at least 3 vertices, got fewer than 3 (" +
                     std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite())
      throw InputError(w + ": vertex " + std::to_string(i) + " " + format(v[i]) + " is not finite");
  }
  // Repeated vertices, consecutive or not: sort indices lexicographically.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](std::size_t i, std::size_t j) {
    return v[i].x() < v[j].x() || (v[i].x() == v[j].x() && v[i].y() < v[j].y());
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = std::min(order[k - 1], order[k]), j = std::max(order[k - 1], order[k]);
    if (v[i] == v[j])
      throw InputError(w + ": vertex " + std::to_string(i) + " and vertex " + std::to_string(j) +
                       " are the same point " + format(v[i]) +
                       " (repeated vertex; a simple polygon lists each vertex once)");
  }
  // Zero area: all vertices on the line through v0 and v1 (v0 != v1 by now).
  bool collinear = true;
  for (std::size_t i = 2; i < n && collinear; ++i)
    collinear = orientation(v[0], v[1], v[i]) == Orientation::kCollinear;
  if (collinear) throw InputError(w + ": zero area (all vertices are collinear)");
  // Edges may meet only where neighbours share their common vertex.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = (i + 1) % n, i2 = (i + 2) % n;
    // Neighbours i and i+1 overlap iff the boundary doubles back at vertex i+1.
    if (onSegment(v[i], v[i1], v[i2]) || onSegment(v[i1], v[i2], v[i]))
      throw InputError(w + ": " + edgeName(v, i) + " and " + edgeName(v, i1) +
                       " overlap (the boundary doubles back at vertex " + std::to_string(i1) +
                       "; self-intersection)");
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through vertex 0
      if (segmentsIntersect(v[i], v[i1], v[j], v[(j + 1) % n]))
        throw InputError(w + ": " + edgeName(v, i) + " and " + edgeName(v, j) +
                         " intersect (self-intersection; expected a simple polygon)");
    }
  }
  // Orientation at the lowest, then leftmost vertex, which is strictly convex.
  const std::size_t k = *std::min_element(order.begin(), order.end(), [&](auto i, auto j) {
    return v[i].y() < v[j].y() || (v[i].y() == v[j].y() && v[i].x() < v[j].x());
  });
  const Orientation o = orientation(v[(k + n - 1) % n], v[k], v[(k + 1) % n]);
  VISCON_CHECK(o != Orientation::kCollinear, "extreme vertex of a simple polygon is convex");
  return o;
}

}  // namespace

Polygon::Polygon(std::vector<Vec2> vertices, std::string_view what) : v_(std::move(vertices)) {
  if (validateSimple(v_, what) == Orientation::kClockwise)
    throw InputError(std::string(what) +
                     ": vertices are listed clockwise; expected counter-clockwise (the scene "
                     "format lists polygons counter-clockwise)");
}

Polygon Polygon::anyOrientation(std::vector<Vec2> vertices, std::string_view what) {
  if (validateSimple(vertices, what) == Orientation::kClockwise)
    std::reverse(vertices.begin(), vertices.end());
  return Polygon(std::move(vertices), Trusted{});
}

Polygon Polygon::rectangle(const Box& box) {
  VISCON_CHECK(box.width() > 0 && box.height() > 0, "rectangle of a degenerate box");
  return Polygon(
      {box.lo(), Vec2(box.hi().x(), box.lo().y()), box.hi(), Vec2(box.lo().x(), box.hi().y())},
      Trusted{});
}

Polygon Polygon::regular(const Vec2& centre, double radius, int k, double phase) {
  requireFinite(centre, "regular polygon centre");
  requirePositive(radius, "regular polygon radius");
  requireFinite(phase, "regular polygon phase");
  if (k < 3)
    throw InputError("regular polygon: expected at least 3 sides, got " + std::to_string(k));
  std::vector<Vec2> v;
  v.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2.0 * std::numbers::pi * i / k;
    v.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return Polygon(std::move(v), "regular polygon");
}

double Polygon::signedArea(std::span<const Vec2> v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += cross2(v[i], v[(i + 1) % v.size()]);
  return 0.5 * twice;
}

double Polygon::area() const {
  // Shoelace relative to vertex 0 to reduce cancellation far from the origin.
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < v_.size(); ++i) twice += cross2(v_[i] - v_[0], v_[i + 1] - v_[0]);
  return 0.5 * twice;
}

Containment Polygon::locate(const Vec2& p) const {
  // Crossing number with the half-open rule on y; each crossing side decided exactly.
  bool inside = false;
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v_[i];
    const Vec2& b = v_[(i + 1) % n];
    if (onSegment(a, b, p)) return Containment::kBoundary;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      // The edge crosses the horizontal line through p; it is right of p iff p is left of
      // the edge directed upward.
      const Orientation o = b.y() > a.y() ? orientation(a, b, p) : orientation(b, a, p);
      if (o == Orientation::kCounterClockwise) inside = !inside;
    }
  }
  return inside ? Containment::kInside : Containment::kOutside;
}

Box Polygon::boundingBox() const {
  return Box::around(v_, "polygon");
}

bool Polygon::isConvex() const {
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(v_[(i + n - 1) % n], v_[i], v_[(i + 1) % n]) == Orientation::kClockwise)
      return false;
  return true;
}

Polygon Polygon::translated(const Vec2& offset) const {
  requireFinite(offset, "translation");
  std::vector<Vec2> v = v_;
  for (Vec2& p : v) p += offset;
  // Rounding can merge vertices closer than an ulp of the offset: revalidate then.
  return Polygon(std::move(v), "translated polygon");
}

Polygon Polygon::reflected() const {
  std::vector<Vec2> v = v_;
  for (Vec2& p : v) p = -p;  // exact; a rotation by 180 degrees keeps the orientation
  return Polygon(std::move(v), Trusted{});
}

bool intersects(const Polygon& a, const Polygon& b) {
  if (!a.boundingBox().overlaps(b.boundingBox())) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segmentsIntersect(a.vertex(i), a.vertex(i + 1), b.vertex(j), b.vertex(j + 1)))
        return true;
  // Boundaries disjoint: one contains the other or they are apart.
  return a.contains(b.vertex(0)) || b.contains(a.vertex(0));
}

}  // namespace viscon
