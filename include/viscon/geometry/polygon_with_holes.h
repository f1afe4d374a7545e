// A polygon with holes: one outer boundary and any number of holes.
#pragma once

#include <string_view>
#include <vector>

#include "viscon/geometry/polygon.h"

namespace viscon {

/// The closed region inside `outer()` and outside the open interiors of `holes()`.
/// Every ring is a `Polygon`, so every ring is counter-clockwise, holes included: a hole is
/// stored as the region it removes. (Walk a hole's vertices backwards to traverse the
/// region's boundary with the region on the left.)
///
/// Invariants: every hole lies in the closed outer polygon, holes have disjoint interiors,
/// and no two rings cross. Rings may touch at isolated points (results of boolean
/// operations may). The constructor checks them with exact predicates at every vertex and
/// edge midpoint and for every pair of edges of different rings (proper crossings), which
/// catches every misplaced or crossing hole short of contrived touching configurations.
class PolygonWithHoles {
 public:
  /// A polygon without holes.
  explicit PolygonWithHoles(Polygon outer);
  /// Throws InputError (message starts with `what`, names the offending hole) if the
  /// invariants above fail.
  PolygonWithHoles(Polygon outer, std::vector<Polygon> holes,
                   std::string_view what = "polygon with holes");

  const Polygon& outer() const { return outer_; }
  const std::vector<Polygon>& holes() const { return holes_; }

  /// Outer area minus the hole areas (length² units, double).
  double area() const;
  /// Exact point location in the closed region (a point on a hole's edge is kBoundary).
  Containment locate(const Vec2& p) const;
  Box boundingBox() const { return outer_.boundingBox(); }

 private:
  friend struct detail::PolygonAccess;
  struct Trusted {};
  PolygonWithHoles(Polygon outer, std::vector<Polygon> holes, Trusted)
      : outer_(std::move(outer)), holes_(std::move(holes)) {}
  Polygon outer_;
  std::vector<Polygon> holes_;
};

}  // namespace viscon
