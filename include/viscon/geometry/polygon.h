// Simple counter-clockwise polygons: obstacles, robot shapes and goal regions.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/box.h"

namespace viscon {

namespace detail {
struct PolygonAccess;
}  // namespace detail

/// A simple polygon with vertices listed counter-clockwise (the region lies to the left of
/// every edge v[i] → v[i+1], indices mod n). Edge i joins vertex i to vertex i+1.
///
/// Invariants, checked exactly when it is built from user input: at least 3 vertices, all
/// finite, no vertex repeated (consecutively or not), no two edges sharing a point other
/// than the common vertex of neighbouring edges (this rules out self-crossings, touching
/// and collinear back-tracking), non-zero area, counter-clockwise. The scene format
/// (DESIGN §8) lists polygons counter-clockwise, so a clockwise list is rejected rather
/// than silently reversed; `Polygon::anyOrientation` reverses one on request.
/// Collinear consecutive vertices are allowed and kept.
///
/// Validation costs O(n²) exact segment tests (fine for the tens to hundreds of vertices of
/// scene polygons).
class Polygon {
 public:
  /// Validates `vertices` (see the class doc) and throws InputError whose message starts
  /// with `what` (e.g. "obstacle 'table'") and names the problem: the two crossing edges, the
  /// repeated vertex, "zero area", "fewer than 3 vertices", "not finite" or "clockwise".
  explicit Polygon(std::vector<Vec2> vertices, std::string_view what = "polygon");

  /// As the constructor, but a clockwise list is reversed instead of rejected.
  static Polygon anyOrientation(std::vector<Vec2> vertices, std::string_view what = "polygon");

  /// The axis-aligned rectangle `box` as a polygon (4 vertices from box.lo(), CCW).
  static Polygon rectangle(const Box& box);

  /// Regular k-gon (k ≥ 3) centred at `centre` with circumradius `radius` > 0, first
  /// vertex at angle `phase` (radians).
  static Polygon regular(const Vec2& centre, double radius, int k, double phase = 0.0);

  const std::vector<Vec2>& vertices() const { return v_; }
  std::size_t size() const { return v_.size(); }
  const Vec2& vertex(std::size_t i) const { return v_[i % v_.size()]; }

  /// Area (> 0, length² units) by the shoelace formula, in double.
  double area() const;
  /// Signed shoelace area of a vertex list: > 0 counter-clockwise, < 0 clockwise (double).
  static double signedArea(std::span<const Vec2> vertices);
  /// Exact: inside, on the boundary, or outside the closed polygon.
  Containment locate(const Vec2& p) const;
  bool contains(const Vec2& p) const { return locate(p) != Containment::kOutside; }
  /// Axis-aligned bounding box.
  Box boundingBox() const;
  /// Exact: is the polygon convex (every turn left or straight)?
  bool isConvex() const;
  /// The polygon translated by `offset`.
  Polygon translated(const Vec2& offset) const;
  /// The polygon reflected through the origin, −P = {−x : x ∈ P} (still counter-clockwise).
  Polygon reflected() const;

 private:
  friend struct detail::PolygonAccess;
  struct Trusted {};
  Polygon(std::vector<Vec2> vertices, Trusted) : v_(std::move(vertices)) {}
  std::vector<Vec2> v_;
};

/// Exact: do the closed polygons `a` and `b` share at least one point?
bool intersects(const Polygon& a, const Polygon& b);

}  // namespace viscon
