// Regions of the plane as exact unions of polygons with holes, closed under the boolean
// operations. This is the type of free space, C-obstacle unions and backprojections.
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "viscon/geometry/polygon_with_holes.h"

namespace viscon {

/// How a segment sits with respect to a closed region (see PolygonSet::classifySegment).
enum class SegmentPlacement {
  kInside,   ///< every point of the closed segment is in the closed region
  kOutside,  ///< no point of the closed segment is in the closed region
  kCrosses,  ///< some points are in, some are not
};

/// A bounded regularised region: a finite union of interior-disjoint polygons with holes.
///
/// Exactness: the region is held in exact rational coordinates (CGAL's Epeck kernel), so
/// chains of boolean operations never accumulate rounding error and never fail on
/// degenerate input (coincident edges, vertices on edges, near-parallel edges).
/// Conversions from viscon types are exact (doubles are rationals); `polygons()` rounds
/// the exact vertices to the nearest double. `area()` is the area to within 1e-12 relative
/// (from the vertices' interval approximations where they are that tight, else exactly).
/// Results are regularised (closure of the interior): a boolean operation never leaves
/// isolated edges or points.
///
/// A PolygonSet is an immutable value; copies share the exact representation. The exact
/// numbers are evaluated lazily (and cached) inside const queries, and the exact kernel is
/// built single-threaded (CGAL_HAS_NO_THREADS: no synchronisation on each evaluation), so
/// viscon's exact geometry — PolygonSet, Subdivision, CSpace construction, the planner —
/// runs on one thread at a time: callers on several threads take one lock around it.
class PolygonSet {
 public:
  /// The empty set.
  PolygonSet();
  explicit PolygonSet(const Polygon& polygon);
  explicit PolygonSet(const PolygonWithHoles& polygon);
  explicit PolygonSet(const Box& box);
  /// Union of all `polygons` (divide and conquer, O(N log N) for N vertices in total
  /// plus the output size); overlapping input is fine.
  static PolygonSet unionOf(std::span<const Polygon> polygons);

  PolygonSet unionWith(const PolygonSet& other) const;
  PolygonSet intersection(const PolygonSet& other) const;
  /// This set minus `other` (regularised: the closure of the interior of this \ other).
  PolygonSet difference(const PolygonSet& other) const;
  /// `bounds` minus this set.
  PolygonSet complement(const Box& bounds) const;
  /// The set that polygons() lists: every vertex rounded to the nearest doubles (points
  /// move by at most half a unit of the last place), rebuilt as the union of the outer
  /// rings minus the union of the holes. Where a rounded ring is not simple (vertices of a
  /// sliver that round onto each other), this set unchanged. Later exact operations on
  /// the rounded set are much cheaper: its vertices are inputs, not constructions.
  PolygonSet roundedToDoubles() const;

  /// Dilation by the disc of radius `r` > 0 (this ⊕ D_r), with the disc replaced by the
  /// regular `sides`-gon (sides ≥ 3) circumscribing it, so the result CONTAINS the exact
  /// dilation and lies within r / cos(π / sides) of this set (over-approximation).
  PolygonSet dilated(double r, int sides = 32) const;
  /// Erosion by the disc of radius `r` > 0 (this ⊖ D_r = points whose r-disc lies in the
  /// set), with the same circumscribing polygon, so the result is CONTAINED in the exact
  /// erosion (under-approximation): every returned point is at least r from the complement.
  PolygonSet eroded(double r, int sides = 32) const;

  bool empty() const;
  /// Area (length² units) to within 1e-12 relative.
  double area() const;
  /// Exact point location.
  Containment locate(const Vec2& p) const;
  bool contains(const Vec2& p) const { return locate(p) != Containment::kOutside; }
  /// Exact point location of many points at once: one sweep over the set's boundary
  /// (O((n + m) log(n + m)) for n boundary edges and m points) instead of one walk each.
  std::vector<Containment> locateAll(std::span<const Vec2> points) const;
  /// Exact: does the closed segment [a, b] lie inside the closed region, outside it, or
  /// cross its boundary? A segment that only touches the boundary from outside is kCrosses
  /// (it has points in the closed region); one that runs along the boundary is kInside.
  SegmentPlacement classifySegment(const Vec2& a, const Vec2& b) const;
  /// classifySegment for many segments at once: the boundary edges near each segment come
  /// from a grid over the boundary, and every probe point is located in one sweep, so the
  /// cost is near-linear in the boundary size plus the number of segments and crossings.
  std::vector<SegmentPlacement> classifySegments(std::span<const std::pair<Vec2, Vec2>> segments) const;
  /// The pieces of the closed segment [a, b] that lie in the closed region, in order from a,
  /// each a maximal run (points where the segment only touches the region are left out).
  /// Their ends are the exact meets with the boundary rounded to doubles, pulled toward the
  /// piece's middle where rounding put them outside, so every returned piece lies in the
  /// region (classifySegment says kInside).
  std::vector<std::pair<Vec2, Vec2>> clipSegment(const Vec2& a, const Vec2& b) const;
  /// Exact: for each closed convex polygon, does it lie in this closed set? With
  /// predicates only (no constructed intersections): a polygon lies in the set when no
  /// edge of the set's boundary meets its interior (a separating-axis test per edge near
  /// it, found through a grid over the boundary) and an interior point of it lies in the
  /// set (all such points located in one sweep). InputError if a polygon is not
  /// convex.
  std::vector<char> containsConvex(std::span<const Polygon* const> convex) const;
  /// Exact: does this closed set contain the closed set `other` (other − this is empty)?
  /// A vertex of `other` strictly outside this set answers no at once (exact predicates,
  /// no constructions); otherwise the Boolean difference decides.
  bool containsSet(const PolygonSet& other) const;
  /// Exact: does this set share interior points with `other`?
  bool overlaps(const PolygonSet& other) const;

  /// The pieces of the set. Vertices in the middle of a straight run are dropped (exact
  /// test), so each edge is a maximal straight piece; the remaining exact vertices are
  /// rounded to double, and consecutive ones that round together are merged. Holes are
  /// counter-clockwise `Polygon`s as in PolygonWithHoles. The ring invariants hold exactly
  /// for the exact set; after rounding they hold up to 1 ulp per coordinate, and a ring of a
  /// boolean result may touch itself at a vertex (a pinch, where two pieces meet).
  std::vector<PolygonWithHoles> polygons() const;
  /// Number of pieces (polygons with holes).
  std::size_t size() const;
  /// Bounding box; precondition: not empty (InputError).
  Box boundingBox() const;
  /// A box that contains the exact set, from its vertices' interval enclosures (no exact
  /// evaluation): boundingBox() or a few ulps larger where a vertex is not a pair of
  /// doubles. Precondition: not empty (InputError).
  Box enclosingBox() const;

  /// Opaque exact representation (defined in the implementation only).
  struct Impl;
  explicit PolygonSet(std::shared_ptr<const Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace viscon
