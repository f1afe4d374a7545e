// Internal geometry of the model world's watched and goal sets: oriented rings with exact
// point location, distances, and the part of an edge near a segment.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "viscon/geometry/box.h"
#include "viscon/geometry/polygon_set.h"
#include "viscon/geometry/ray_shooting.h"
#include "viscon/geometry/segment_distance.h"

namespace viscon::sim_detail {

using viscon::distanceToSegment;  // geometry/segment_distance.h

/// A closed region given by its boundary segments, oriented with the region on the left
/// (outer rings counter-clockwise, holes clockwise). Queries are exact for these (rounded)
/// segments and thread-safe.
class RingSet {
 public:
  RingSet() = default;
  /// The boundary of `region`, rounded to double (one PolygonSet::polygons() call).
  explicit RingSet(const PolygonSet& region);
  /// Segments already oriented with the region on the left.
  explicit RingSet(std::vector<Segment> boundary) : segments_(std::move(boundary)) {}

  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  /// Exact location by the winding number of the oriented boundary; O(segments).
  Containment locate(const Vec2& p) const;
  /// Distance from p to the boundary (∞ when empty).
  double distance(const Vec2& p) const;
  /// In the closed region, or within `tol` of its boundary.
  bool containsWithin(const Vec2& p, double tol) const;

 private:
  std::vector<Segment> segments_;
};

/// The arc-length interval [lo, hi] ⊆ [0, length] of the points a + u t (unit t) of an edge
/// whose distance to the closed segment s is at most tol, or nullopt if there are none. The
/// set is an interval because the tol-neighbourhood of a segment is convex.
std::optional<std::pair<double, double>> nearInterval(const Vec2& a, const Vec2& t, double length,
                                                      const Segment& s, double tol);

}  // namespace viscon::sim_detail
