// Module-internal bridge between viscon's polygon types and CGAL's exact kernel (Epeck).
// Included only by the CGAL translation units of the geometry module.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <memory>
#include <vector>

#include "viscon/geometry/polygon_set.h"

namespace viscon {

namespace cg {
// Epeck only: the inexact-construction kernel fails on unions of rotated squares and on
// near-degenerate differences (DESIGN §10).
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using Set = CGAL::Polygon_set_2<Kernel>;

inline Point toCgal(const Vec2& p) {
  return Point(p.x(), p.y());
}

// Exact: doubles are rationals. A viscon Polygon is counter-clockwise, as CGAL wants.
inline Polygon toCgal(const viscon::Polygon& polygon) {
  Polygon out;
  for (const Vec2& v : polygon.vertices()) out.push_back(toCgal(v));
  return out;
}

// CGAL wants holes clockwise; viscon stores them counter-clockwise.
inline PolygonWithHoles toCgal(const viscon::PolygonWithHoles& polygon) {
  PolygonWithHoles out(toCgal(polygon.outer()));
  for (const viscon::Polygon& h : polygon.holes()) {
    Polygon hole = toCgal(h);
    hole.reverse_orientation();
    out.add_hole(hole);
  }
  return out;
}

// Nearest double of an exact number (forces the exact value, so long chains of lazy
// constructions cannot widen the approximation).
inline double toDouble(const Kernel::FT& x) {
  return CGAL::to_double(CGAL::exact(x));
}
inline Vec2 toVec(const Point& p) {
  return Vec2(toDouble(p.x()), toDouble(p.y()));
}

// Rounds an exact ring to doubles, merging consecutive vertices that round together; the
// result is counter-clockwise if `reverse` turns a clockwise ring around.
std::vector<Vec2> roundRing(const Polygon& ring, bool reverse);

}  // namespace cg

class EdgeGrid;  // the set's ring edges in a uniform grid (cgal_polygon_set.cpp)

struct PolygonSet::Impl {
  Impl() = default;
  // The set built in place: CGAL's polygon sets have no move operations (a "move" copies
  // the whole arrangement), so every PolygonSet is made inside its Impl.
  template <class... Args>
  explicit Impl(Args&&... args) : set(std::forward<Args>(args)...) {}
  cg::Set set;
  // Made on first use by the queries that walk the set's edges (the set never changes);
  // like the rest of the set, read by one thread at a time.
  mutable std::shared_ptr<const EdgeGrid> edge_grid;
};

// A new representation, its set built from `args` (cg::Set's constructors; none: empty).
template <class... Args>
std::shared_ptr<PolygonSet::Impl> newSet(Args&&... args) {
  return std::make_shared<PolygonSet::Impl>(std::forward<Args>(args)...);
}

inline PolygonSet wrap(std::shared_ptr<PolygonSet::Impl> impl) {
  return PolygonSet(std::shared_ptr<const PolygonSet::Impl>(std::move(impl)));
}

}  // namespace viscon
