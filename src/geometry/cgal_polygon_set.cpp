// PolygonSet's boolean operations and queries, and the exact fall-backs of the predicates,
// in CGAL's exact kernel. One of the two CGAL translation units of the module.
#include <CGAL/intersections.h>

#include <algorithm>
#include <string>

#include "cgal_bridge.h"
#include "exact.h"
#include "polygon_access.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"

namespace viscon {

namespace cg {

std::vector<Vec2> roundRing(const Polygon& ring, bool reverse) {
  // Drop vertices in the middle of straight runs (exact test; Minkowski sums and booleans
  // leave them), so that every returned edge is a maximal straight piece of the boundary.
  std::vector<Point> kept;
  kept.reserve(ring.size());
  const auto collinear = [](const Point& a, const Point& b, const Point& c) {
    return CGAL::orientation(a, b, c) == CGAL::COLLINEAR;
  };
  for (auto it = ring.vertices_begin(); it != ring.vertices_end(); ++it) {
    while (kept.size() >= 2 && collinear(kept[kept.size() - 2], kept.back(), *it)) kept.pop_back();
    kept.push_back(*it);
  }
  // Close the ring: the seam at the last and first vertices.
  bool changed = true;
  while (changed && kept.size() > 3) {
    changed = false;
    if (collinear(kept[kept.size() - 2], kept.back(), kept.front())) {
      kept.pop_back();
      changed = true;
    } else if (collinear(kept.back(), kept.front(), kept[1])) {
      kept.erase(kept.begin());
      changed = true;
    }
  }
  std::vector<Vec2> v;
  v.reserve(kept.size());
  for (const Point& q : kept) {
    const Vec2 p = toVec(q);
    if (v.empty() || p != v.back()) v.push_back(p);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  if (reverse) std::reverse(v.begin(), v.end());
  return v;
}

}  // namespace cg

namespace detail {

int exactOrientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return static_cast<int>(CGAL::orientation(cg::toCgal(a), cg::toCgal(b), cg::toCgal(c)));
}

int exactSideOfLine(const Vec2& p, const Vec2& d, const Vec2& a) {
  const cg::Point pe = cg::toCgal(p);
  const cg::Kernel::Vector_2 de(d.x(), d.y());
  return static_cast<int>(CGAL::orientation(pe, pe + de, cg::toCgal(a)));
}

}  // namespace detail

SegmentIntersection intersectSegments(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                      const Vec2& b1) {
  requireFinite(a0, "segment a start");
  requireFinite(a1, "segment a end");
  requireFinite(b0, "segment b start");
  requireFinite(b1, "segment b end");
  if (a0 == a1 || b0 == b1)
    throw InputError("intersectSegments: expected segments with distinct end points");
  SegmentIntersection out;
  if (!segmentsIntersect(a0, a1, b0, b1)) return out;
  const cg::Kernel::Segment_2 sa(cg::toCgal(a0), cg::toCgal(a1)),
      sb(cg::toCgal(b0), cg::toCgal(b1));
  const auto result = CGAL::intersection(sa, sb);
  VISCON_CHECK(result.has_value(), "segments that intersect have an intersection");
  if (const cg::Point* p = boost::get<cg::Point>(&*result)) {
    out.kind = SegmentIntersection::kPoint;
    out.first = out.second = cg::toVec(*p);
  } else {
    const auto& s = boost::get<cg::Kernel::Segment_2>(*result);
    out.kind = SegmentIntersection::kOverlap;
    out.first = cg::toVec(s.source());
    out.second = cg::toVec(s.target());
  }
  return out;
}

namespace {

std::vector<cg::PolygonWithHoles> pieces(const cg::Set& set) {
  std::vector<cg::PolygonWithHoles> out;
  out.reserve(set.number_of_polygons_with_holes());
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

}  // namespace

PolygonSet::PolygonSet() : impl_(std::make_shared<Impl>()) {}

PolygonSet::PolygonSet(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {
  VISCON_CHECK(impl_ != nullptr, "PolygonSet built from a null representation");
}

PolygonSet::PolygonSet(const Polygon& polygon) : PolygonSet(wrap(cg::Set(cg::toCgal(polygon)))) {}

PolygonSet::PolygonSet(const PolygonWithHoles& polygon)
    : PolygonSet(wrap(cg::Set(cg::toCgal(polygon)))) {}

PolygonSet::PolygonSet(const Box& box) : PolygonSet(Polygon::rectangle(box)) {}

PolygonSet PolygonSet::unionOf(std::span<const Polygon> polygons) {
  std::vector<cg::Polygon> in;
  in.reserve(polygons.size());
  for (const Polygon& p : polygons) in.push_back(cg::toCgal(p));
  cg::Set set;
  set.join(in.begin(), in.end());
  return wrap(std::move(set));
}

PolygonSet PolygonSet::unionWith(const PolygonSet& other) const {
  cg::Set set = impl_->set;
  set.join(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::intersection(const PolygonSet& other) const {
  cg::Set set = impl_->set;
  set.intersection(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::difference(const PolygonSet& other) const {
  cg::Set set = impl_->set;
  set.difference(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::complement(const Box& bounds) const {
  return PolygonSet(bounds).difference(*this);
}

bool PolygonSet::empty() const {
  return impl_->set.is_empty();
}

std::size_t PolygonSet::size() const {
  return impl_->set.number_of_polygons_with_holes();
}

namespace {

// Twice the signed area of a ring in interval arithmetic on the vertices' approximations
// (the FPU must round upward).
CGAL::Interval_nt<false> ringArea2(const cg::Polygon& ring) {
  CGAL::Interval_nt<false> sum = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = CGAL::approx(ring[i]);
    const auto& b = CGAL::approx(ring[(i + 1) % n]);
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}

}  // namespace

double PolygonSet::area() const {
  // From the approximations where their enclosure is tight to 1e-12 relative (a chain of
  // lazy constructions can widen it); otherwise exactly.
  const std::vector<cg::PolygonWithHoles> all = pieces(impl_->set);
  {
    CGAL::Protect_FPU_rounding<true> upward;
    CGAL::Interval_nt<false> sum = 0.0;
    for (const cg::PolygonWithHoles& p : all) {
      sum += ringArea2(p.outer_boundary());
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) sum += ringArea2(*h);
    }
    const double lo = sum.inf(), hi = sum.sup();
    if (std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && hi - lo <= 1e-12 * lo) {
      const double mid = lo + 0.5 * (hi - lo);
      return 0.5 * mid;
    }
  }
  cg::Kernel::FT total = 0;
  for (const cg::PolygonWithHoles& p : all) {
    total += p.outer_boundary().area();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) total += h->area();  // holes CW: < 0
  }
  return cg::toDouble(total);
}

Containment PolygonSet::locate(const Vec2& p) const {
  switch (impl_->set.oriented_side(cg::toCgal(p))) {
    case CGAL::ON_POSITIVE_SIDE:
      return Containment::kInside;
    case CGAL::ON_ORIENTED_BOUNDARY:
      return Containment::kBoundary;
    default:
      return Containment::kOutside;
  }
}

namespace {

// Where the segment [a, b] lies with respect to the closed set whose pieces are given.
SegmentPlacement placeSegment(const cg::Set& set, const std::vector<cg::PolygonWithHoles>& pcs,
                              const Vec2& a, const Vec2& b) {
  requireFinite(a, "segment start");
  requireFinite(b, "segment end");
  const cg::Point pa = cg::toCgal(a), pb = cg::toCgal(b);
  if (a == b)
    return set.oriented_side(pa) == CGAL::ON_NEGATIVE_SIDE ? SegmentPlacement::kOutside
                                                           : SegmentPlacement::kInside;
  // Break the segment at every exact intersection with the boundary; each open piece in
  // between is then wholly inside or wholly outside, and its midpoint says which.
  const cg::Kernel::Segment_2 seg(pa, pb);
  const CGAL::Bbox_2 box = seg.bbox();
  std::vector<cg::Point> cuts{pa, pb};
  const auto addRing = [&](const cg::Polygon& ring) {
    if (!CGAL::do_overlap(box, ring.bbox())) return;
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
      if (!CGAL::do_overlap(box, e->bbox()) || !CGAL::do_intersect(seg, *e)) continue;
      const auto r = CGAL::intersection(seg, *e);
      if (!r) continue;
      if (const cg::Point* p = boost::get<cg::Point>(&*r)) {
        cuts.push_back(*p);
      } else {
        const auto& s = boost::get<cg::Kernel::Segment_2>(*r);
        cuts.push_back(s.source());
        cuts.push_back(s.target());
      }
    }
  };
  for (const cg::PolygonWithHoles& p : pcs) {
    addRing(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) addRing(*h);
  }
  std::sort(cuts.begin(), cuts.end(), [&](const cg::Point& p, const cg::Point& q) {
    return CGAL::compare_distance_to_point(pa, p, q) == CGAL::SMALLER;
  });
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  bool anyIn = false, anyOut = false;
  const auto note = [&](const cg::Point& p) {
    (set.oriented_side(p) == CGAL::ON_NEGATIVE_SIDE ? anyOut : anyIn) = true;
  };
  note(pa);
  note(pb);
  if (cuts.size() > 2) anyIn = true;  // interior cuts lie on the boundary
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) note(CGAL::midpoint(cuts[i], cuts[i + 1]));
  if (anyIn && anyOut) return SegmentPlacement::kCrosses;
  return anyIn ? SegmentPlacement::kInside : SegmentPlacement::kOutside;
}

}  // namespace

SegmentPlacement PolygonSet::classifySegment(const Vec2& a, const Vec2& b) const {
  if (a == b) {
    requireFinite(a, "segment start");
    return contains(a) ? SegmentPlacement::kInside : SegmentPlacement::kOutside;
  }
  return placeSegment(impl_->set, pieces(impl_->set), a, b);
}

std::vector<SegmentPlacement> PolygonSet::classifySegments(
    std::span<const std::pair<Vec2, Vec2>> segments) const {
  std::vector<SegmentPlacement> out;
  out.reserve(segments.size());
  if (segments.empty()) return out;
  const std::vector<cg::PolygonWithHoles> pcs = pieces(impl_->set);
  for (const auto& [a, b] : segments) out.push_back(placeSegment(impl_->set, pcs, a, b));
  return out;
}

namespace {

struct RingEdge {
  cg::Point a, b;
  CGAL::Bbox_2 box;
};

std::vector<RingEdge> ringEdges(const cg::Set& set) {
  std::vector<RingEdge> out;
  const auto add = [&](const cg::Polygon& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e)
      out.push_back({e->source(), e->target(), e->bbox()});
  };
  for (const cg::PolygonWithHoles& p : pieces(set)) {
    add(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) add(*h);
  }
  return out;
}

// Does the closed segment [a, b] meet the interior of the counter-clockwise convex polygon
// w? They are disjoint exactly when a separating axis exists among w's edge normals (both
// end points on the closed outer side of one edge's line) and the segment's normal (w on
// one closed side of its line): the edges of the Minkowski difference of w and the segment.
bool meetsInterior(const std::vector<cg::Point>& w, const RingEdge& e) {
  const std::size_t n = w.size();
  for (std::size_t j = 0; j < n; ++j) {
    const cg::Point& p = w[j];
    const cg::Point& q = w[(j + 1) % n];
    if (CGAL::orientation(p, q, e.a) != CGAL::LEFT_TURN &&
        CGAL::orientation(p, q, e.b) != CGAL::LEFT_TURN)
      return false;
  }
  bool left = false, right = false;
  for (const cg::Point& p : w) {
    const CGAL::Orientation o = CGAL::orientation(e.a, e.b, p);
    left = left || o == CGAL::LEFT_TURN;
    right = right || o == CGAL::RIGHT_TURN;
  }
  return left && right;
}

// Even-odd rule over every ring of the set, for a point on no ring.
bool insideByParity(const std::vector<RingEdge>& edges, const cg::Point& c) {
  bool inside = false;
  for (const RingEdge& e : edges) {
    const bool a_below = CGAL::compare_y(e.a, c) != CGAL::LARGER;
    const bool b_below = CGAL::compare_y(e.b, c) != CGAL::LARGER;
    if (a_below == b_below) continue;
    // The edge crosses the horizontal line through c: is the crossing to the right of c?
    const CGAL::Orientation o = a_below ? CGAL::orientation(e.a, e.b, c)
                                        : CGAL::orientation(e.b, e.a, c);
    if (o == CGAL::LEFT_TURN) inside = !inside;
  }
  return inside;
}

// A point in the interior of a counter-clockwise convex polygon: the centroid of a
// triangle of its vertices with positive area.
cg::Point interiorPoint(const std::vector<cg::Point>& w) {
  for (std::size_t i = 1; i + 1 < w.size(); ++i)
    if (CGAL::orientation(w[0], w[i], w[i + 1]) == CGAL::LEFT_TURN)
      return CGAL::centroid(w[0], w[i], w[i + 1]);
  throw InputError("containsConvex: a polygon of zero area");
}

std::vector<cg::Point> convexRing(const Polygon& polygon) {
  std::vector<cg::Point> w;
  w.reserve(polygon.size());
  for (const Vec2& v : polygon.vertices()) w.push_back(cg::toCgal(v));
  const std::size_t n = w.size();
  for (std::size_t j = 0; j < n; ++j)
    if (CGAL::orientation(w[j], w[(j + 1) % n], w[(j + 2) % n]) == CGAL::RIGHT_TURN)
      throw InputError("containsConvex: polygon is not convex at " +
                       format(polygon.vertex(j + 1)));
  return w;
}

}  // namespace

std::vector<char> PolygonSet::containsConvex(std::span<const Polygon* const> convex) const {
  std::vector<char> out(convex.size(), 0);
  if (convex.empty() || impl_->set.is_empty()) return out;
  const std::vector<RingEdge> edges = ringEdges(impl_->set);
  for (std::size_t i = 0; i < convex.size(); ++i) {
    const std::vector<cg::Point> w = convexRing(*convex[i]);
    CGAL::Bbox_2 box = w.front().bbox();
    for (const cg::Point& p : w) box += p.bbox();
    bool met = false;
    for (const RingEdge& e : edges) {
      if (!CGAL::do_overlap(box, e.box) || !meetsInterior(w, e)) continue;
      met = true;
      break;
    }
    // No boundary meets the interior: it lies wholly inside or wholly outside the set.
    out[i] = !met && insideByParity(edges, interiorPoint(w));
  }
  return out;
}

namespace {

// Is c strictly outside the set bounded by `edges`: off every edge and outside by the
// even-odd rule? (A point on the boundary is not.)
bool strictlyOutside(const std::vector<RingEdge>& edges, const cg::Point& c) {
  const CGAL::Bbox_2 box = c.bbox();
  for (const RingEdge& e : edges)
    if (CGAL::do_overlap(box, e.box) && CGAL::orientation(e.a, e.b, c) == CGAL::COLLINEAR &&
        CGAL::collinear_are_ordered_along_line(e.a, c, e.b))
      return false;
  return !insideByParity(edges, c);
}

}  // namespace

bool PolygonSet::containsSet(const PolygonSet& other) const {
  if (other.impl_->set.is_empty()) return true;
  if (impl_->set.is_empty()) return false;
  const std::vector<RingEdge> edges = ringEdges(impl_->set);
  for (const cg::PolygonWithHoles& p : pieces(other.impl_->set))
    for (auto v = p.outer_boundary().vertices_begin(); v != p.outer_boundary().vertices_end(); ++v)
      if (strictlyOutside(edges, *v)) return false;
  cg::Set rest = other.impl_->set;
  rest.difference(impl_->set);
  return rest.is_empty();
}

bool PolygonSet::overlaps(const PolygonSet& other) const {
  return !intersection(other).empty();
}

std::vector<PolygonWithHoles> PolygonSet::polygons() const {
  std::vector<PolygonWithHoles> out;
  for (const cg::PolygonWithHoles& p : pieces(impl_->set)) {
    std::vector<Vec2> outer = cg::roundRing(p.outer_boundary(), false);
    if (outer.size() < 3) continue;  // a sliver below double resolution
    std::vector<Polygon> holes;
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      std::vector<Vec2> hole = cg::roundRing(*h, true);
      if (hole.size() >= 3) holes.push_back(detail::PolygonAccess::trusted(std::move(hole)));
    }
    out.push_back(detail::PolygonAccess::trusted(detail::PolygonAccess::trusted(std::move(outer)),
                                                 std::move(holes)));
  }
  return out;
}

Box PolygonSet::boundingBox() const {
  if (empty()) throw InputError("bounding box of an empty polygon set: expected a non-empty set");
  std::vector<Vec2> points;
  for (const cg::PolygonWithHoles& p : pieces(impl_->set))
    for (auto v = p.outer_boundary().vertices_begin(); v != p.outer_boundary().vertices_end(); ++v)
      points.push_back(cg::toVec(*v));
  return Box::around(points, "polygon set");
}

}  // namespace viscon
