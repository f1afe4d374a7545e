// PolygonSet's boolean operations and queries, and the exact fall-backs of the predicates,
// in CGAL's exact kernel. One of the two CGAL translation units of the module.
#include <CGAL/Arr_batched_point_location.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <type_traits>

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
  // Start at the lexicographically smallest vertex, so that a ring's listing does not depend
  // on how the arrangement holding it was built (a set rebuilt from its own output lists
  // the same rings).
  std::rotate(v.begin(), std::min_element(v.begin(), v.end(), lexLess), v.end());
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
  std::vector<cg::PolygonWithHoles> out;  // (counting them first would be a second scan)
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

}  // namespace

PolygonSet::PolygonSet() : impl_(std::make_shared<Impl>()) {}

PolygonSet::PolygonSet(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {
  VISCON_CHECK(impl_ != nullptr, "PolygonSet built from a null representation");
}

PolygonSet::PolygonSet(const Polygon& polygon) : PolygonSet(wrap(newSet(cg::toCgal(polygon)))) {}

PolygonSet::PolygonSet(const PolygonWithHoles& polygon)
    : PolygonSet(wrap(newSet(cg::toCgal(polygon)))) {}

PolygonSet::PolygonSet(const Box& box) : PolygonSet(Polygon::rectangle(box)) {}

PolygonSet PolygonSet::unionOf(std::span<const Polygon> polygons) {
  std::vector<cg::Polygon> in;
  in.reserve(polygons.size());
  for (const Polygon& p : polygons) in.push_back(cg::toCgal(p));
  auto set = newSet();
  set->set.join(in.begin(), in.end());
  return wrap(std::move(set));
}

PolygonSet PolygonSet::unionWith(const PolygonSet& other) const {
  auto set = newSet(impl_->set);
  set->set.join(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::intersection(const PolygonSet& other) const {
  auto set = newSet(impl_->set);
  set->set.intersection(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::difference(const PolygonSet& other) const {
  auto set = newSet(impl_->set);
  set->set.difference(other.impl_->set);
  return wrap(std::move(set));
}

PolygonSet PolygonSet::roundedToDoubles() const {
  std::vector<cg::Polygon> outers, holes;
  for (const PolygonWithHoles& p : polygons()) {
    outers.push_back(cg::toCgal(p.outer()));
    for (const Polygon& h : p.holes()) holes.push_back(cg::toCgal(h));
  }
  for (std::vector<cg::Polygon>* rings : {&outers, &holes})
    for (cg::Polygon& r : *rings) {
      if (!r.is_simple()) return *this;
      if (r.orientation() == CGAL::CLOCKWISE) r.reverse_orientation();
    }
  auto set = newSet();
  set->set.join(outers.begin(), outers.end());
  if (!holes.empty()) {
    cg::Set cut;
    cut.join(holes.begin(), holes.end());
    set->set.difference(cut);
  }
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

// The ring edges of a set in a uniform grid over their bounding boxes (about two edges per
// cell), so that the edges near a query box are found without scanning all of them. The
// boxes are CGAL's conservative double boxes of the exact edges; every decision made on the
// edges found is exact.
class EdgeGrid {
 public:
  explicit EdgeGrid(std::vector<RingEdge> edges) : edges_(std::move(edges)), stamp_(edges_.size(), 0) {
    if (edges_.empty()) return;
    CGAL::Bbox_2 all = edges_.front().box;
    for (const RingEdge& e : edges_) all += e.box;
    bounds_ = all;
    x0_ = all.xmin();
    y0_ = all.ymin();
    const int side = std::clamp(static_cast<int>(std::sqrt(0.5 * static_cast<double>(edges_.size()))), 1, 1024);
    nx_ = ny_ = side;
    w_ = std::max(all.xmax() - x0_, 1e-300) / nx_;
    h_ = std::max(all.ymax() - y0_, 1e-300) / ny_;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::uint32_t i = 0; i < edges_.size(); ++i) {
      const CellRange r = cellsOf(edges_[i].box);
      for (int y = r.y0; y <= r.y1; ++y)
        for (int x = r.x0; x <= r.x1; ++x) cells_[index(x, y)].push_back(i);
    }
  }

  const std::vector<RingEdge>& edges() const { return edges_; }
  const CGAL::Bbox_2& bounds() const { return bounds_; }  // of all the edges' boxes

  // Calls f(edge) once for every edge whose box overlaps `box`.
  template <class F>
  void forEachNear(const CGAL::Bbox_2& box, F&& f) const {
    if (edges_.empty()) return;
    ++query_;
    const CellRange r = cellsOf(box);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x)
        for (std::uint32_t i : cells_[index(x, y)]) {
          if (stamp_[i] == query_) continue;
          stamp_[i] = query_;
          if (CGAL::do_overlap(box, edges_[i].box)) f(edges_[i]);
        }
  }

 private:
  struct CellRange {
    int x0, x1, y0, y1;
  };
  int clampCell(double t, int n) const {
    if (!(t > 0.0)) return 0;  // also NaN
    return t >= n - 1 ? n - 1 : static_cast<int>(t);
  }
  CellRange cellsOf(const CGAL::Bbox_2& b) const {
    return {clampCell((b.xmin() - x0_) / w_, nx_), clampCell((b.xmax() - x0_) / w_, nx_),
            clampCell((b.ymin() - y0_) / h_, ny_), clampCell((b.ymax() - y0_) / h_, ny_)};
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
  }

  std::vector<RingEdge> edges_;
  CGAL::Bbox_2 bounds_;
  double x0_ = 0.0, y0_ = 0.0, w_ = 1.0, h_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t query_ = 0;
};

std::optional<bool> insideByParity(const EdgeGrid& grid, const cg::Point& p);

namespace {

const EdgeGrid& edgeGridOf(const PolygonSet::Impl& impl) {
  if (!impl.edge_grid) impl.edge_grid = std::make_shared<const EdgeGrid>(ringEdges(impl.set));
  return *impl.edge_grid;
}

// Where each point lies with respect to the closed set (CGAL's convention: positive inside,
// on the oriented boundary, negative outside). Many points are located in one sweep over the
// set's arrangement (O((n + m) log(n + m))) instead of one walk through it each.
std::vector<CGAL::Oriented_side> sidesOf(const cg::Set& set, const std::vector<cg::Point>& points) {
  std::vector<CGAL::Oriented_side> out(points.size(), CGAL::ON_NEGATIVE_SIDE);
  if (points.empty() || set.is_empty()) return out;
  if (points.size() <= 4) {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = set.oriented_side(points[i]);
    return out;
  }
  const auto exactLess = [](const cg::Point& p, const cg::Point& q) {
    return CGAL::compare_xy(p, q) == CGAL::SMALLER;
  };
  std::vector<cg::Point> unique = points;
  std::sort(unique.begin(), unique.end(), exactLess);
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  using Arr = std::remove_cvref_t<decltype(set.arrangement())>;
  using Result = typename CGAL::Arr_point_location_result<Arr>::Type;
  std::vector<std::pair<cg::Point, Result>> located;
  located.reserve(unique.size());
  CGAL::locate(set.arrangement(), unique.begin(), unique.end(), std::back_inserter(located));
  std::vector<CGAL::Oriented_side> side(unique.size(), CGAL::ON_ORIENTED_BOUNDARY);
  for (const auto& [p, r] : located) {
    const auto at = std::lower_bound(unique.begin(), unique.end(), p, exactLess);
    VISCON_CHECK(at != unique.end() && *at == p, "batched point location returned an unknown point");
    if (const auto* f = boost::get<typename Arr::Face_const_handle>(&r))
      side[static_cast<std::size_t>(at - unique.begin())] =
          (*f)->contained() ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto at = std::lower_bound(unique.begin(), unique.end(), points[i], exactLess);
    out[i] = side[static_cast<std::size_t>(at - unique.begin())];
  }
  return out;
}


// The same, each point by the exact parity of the set's edges right of it (about √n of the n
// edges each) where that is cheaper than the sweep, as for a few points near a small set.
std::vector<CGAL::Oriented_side> sidesOf(const cg::Set& set, const EdgeGrid& grid,
                                         const std::vector<cg::Point>& points) {
  const double n = static_cast<double>(grid.edges().size()), m = static_cast<double>(points.size());
  if (set.is_empty() || m * (std::sqrt(n) + 4.0) > 16.0 * (n + m)) return sidesOf(set, points);
  std::vector<CGAL::Oriented_side> out;
  out.reserve(points.size());
  for (const cg::Point& p : points) {
    const std::optional<bool> in = insideByParity(grid, p);
    out.push_back(!in ? CGAL::ON_ORIENTED_BOUNDARY
                      : *in ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE);
  }
  return out;
}

// The points at which the segment [pa, pb] (pa ≠ pb) meets the set's boundary, with its
// end points, ordered from pa along the segment and without repeats.
std::vector<cg::Point> segmentCuts(const EdgeGrid& grid, const cg::Point& pa, const cg::Point& pb) {
  const cg::Kernel::Segment_2 seg(pa, pb);
  std::vector<cg::Point> cuts{pa, pb};
  grid.forEachNear(seg.bbox(), [&](const RingEdge& e) {
    const cg::Kernel::Segment_2 edge(e.a, e.b);
    if (!CGAL::do_intersect(seg, edge)) return;
    const auto r = CGAL::intersection(seg, edge);
    if (!r) return;
    if (const cg::Point* p = boost::get<cg::Point>(&*r)) {
      cuts.push_back(*p);
    } else {
      const auto& s = boost::get<cg::Kernel::Segment_2>(*r);
      cuts.push_back(s.source());
      cuts.push_back(s.target());
    }
  });
  std::sort(cuts.begin(), cuts.end(), [&](const cg::Point& p, const cg::Point& q) {
    return CGAL::compare_distance_to_point(pa, p, q) == CGAL::SMALLER;
  });
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

// Where each closed segment lies with respect to the closed set. Each segment is broken at
// its exact meets with the boundary; each open piece in between is then wholly inside or
// wholly outside, and its midpoint says which (all the points located in one sweep).
std::vector<SegmentPlacement> placeSegments(const cg::Set& set, const EdgeGrid& grid,
                                            std::span<const std::pair<Vec2, Vec2>> segments) {
  struct Probe {
    std::size_t first = 0, count = 0;  // its points in `points`
    bool on_boundary = false;          // a cut strictly inside the segment
  };
  std::vector<Probe> probes(segments.size());
  std::vector<cg::Point> points;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& [a, b] = segments[i];
    requireFinite(a, "segment start");
    requireFinite(b, "segment end");
    const cg::Point pa = cg::toCgal(a), pb = cg::toCgal(b);
    probes[i].first = points.size();
    points.push_back(pa);
    if (a != b) {
      points.push_back(pb);
      const std::vector<cg::Point> cuts = segmentCuts(grid, pa, pb);
      probes[i].on_boundary = cuts.size() > 2;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) points.push_back(CGAL::midpoint(cuts[k], cuts[k + 1]));
    }
    probes[i].count = points.size() - probes[i].first;
  }
  const std::vector<CGAL::Oriented_side> sides = sidesOf(set, grid, points);
  std::vector<SegmentPlacement> out;
  out.reserve(segments.size());
  for (const Probe& pr : probes) {
    bool anyIn = pr.on_boundary, anyOut = false;
    for (std::size_t k = pr.first; k < pr.first + pr.count; ++k)
      (sides[k] == CGAL::ON_NEGATIVE_SIDE ? anyOut : anyIn) = true;
    out.push_back(anyIn && anyOut ? SegmentPlacement::kCrosses
                                  : anyIn ? SegmentPlacement::kInside : SegmentPlacement::kOutside);
  }
  return out;
}

}  // namespace

std::vector<std::pair<Vec2, Vec2>> PolygonSet::clipSegment(const Vec2& a, const Vec2& b) const {
  requireFinite(a, "segment start");
  requireFinite(b, "segment end");
  std::vector<std::pair<Vec2, Vec2>> out;
  if (a == b || impl_->set.is_empty()) return out;
  const cg::Point pa = cg::toCgal(a), pb = cg::toCgal(b);
  const EdgeGrid& grid = edgeGridOf(*impl_);
  const std::vector<cg::Point> cuts = segmentCuts(grid, pa, pb);
  std::vector<cg::Point> mids;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) mids.push_back(CGAL::midpoint(cuts[k], cuts[k + 1]));
  const std::vector<CGAL::Oriented_side> sides = sidesOf(impl_->set, grid, mids);
  // Consecutive inside pieces join into one (they meet at a boundary point, in the set).
  std::vector<std::pair<cg::Point, cg::Point>> exact;
  for (std::size_t k = 0; k < mids.size(); ++k) {
    if (sides[k] == CGAL::ON_NEGATIVE_SIDE) continue;
    if (!exact.empty() && exact.back().second == cuts[k]) exact.back().second = cuts[k + 1];
    else exact.emplace_back(cuts[k], cuts[k + 1]);
  }
  // The exact ends rounded to doubles may lie just outside: pull each end toward the other
  // by growing fractions of the piece until the rounded piece lies in the set (exact test).
  std::vector<std::pair<Vec2, Vec2>> rounded, trial;
  for (const auto& [p, q] : exact) rounded.emplace_back(cg::toVec(p), cg::toVec(q));
  std::vector<char> done(rounded.size(), 0);
  std::vector<std::size_t> open(rounded.size());
  std::iota(open.begin(), open.end(), std::size_t{0});
  for (double f = 0.0; f < 0.25 && !open.empty(); f = f == 0.0 ? 1e-15 : 16.0 * f) {
    trial.clear();
    for (std::size_t k : open) {
      const auto& [u, v] = rounded[k];
      trial.emplace_back(u + f * (v - u), v + f * (u - v));
    }
    const std::vector<SegmentPlacement> placed = placeSegments(impl_->set, grid, trial);
    std::vector<std::size_t> still;
    for (std::size_t i = 0; i < open.size(); ++i) {
      if (placed[i] == SegmentPlacement::kInside && trial[i].first != trial[i].second) {
        done[open[i]] = 1;
        rounded[open[i]] = trial[i];
      } else {
        still.push_back(open[i]);
      }
    }
    open = std::move(still);
  }
  for (std::size_t k = 0; k < rounded.size(); ++k)
    if (done[k]) out.push_back(rounded[k]);
  return out;
}

std::vector<Containment> PolygonSet::locateAll(std::span<const Vec2> points) const {
  std::vector<cg::Point> q;
  q.reserve(points.size());
  for (const Vec2& p : points) {
    requireFinite(p, "point");
    q.push_back(cg::toCgal(p));
  }
  const std::vector<CGAL::Oriented_side> sides = sidesOf(impl_->set, edgeGridOf(*impl_), q);
  std::vector<Containment> out;
  out.reserve(sides.size());
  for (CGAL::Oriented_side s : sides)
    out.push_back(s == CGAL::ON_POSITIVE_SIDE   ? Containment::kInside
                  : s == CGAL::ON_NEGATIVE_SIDE ? Containment::kOutside
                                                : Containment::kBoundary);
  return out;
}

SegmentPlacement PolygonSet::classifySegment(const Vec2& a, const Vec2& b) const {
  const std::pair<Vec2, Vec2> one{a, b};
  return placeSegments(impl_->set, edgeGridOf(*impl_), {&one, 1}).front();
}

std::vector<SegmentPlacement> PolygonSet::classifySegments(
    std::span<const std::pair<Vec2, Vec2>> segments) const {
  if (segments.empty()) return {};
  return placeSegments(impl_->set, edgeGridOf(*impl_), segments);
}

namespace {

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

// Is p inside the set? The parity of the boundary edges crossed by the ray from p toward +x
// (exact predicates; each edge counts over the half-open range of y from its lower end).
// Nullopt where p lies on an edge (its end points included), which the caller decides
// otherwise.
std::optional<bool> insideByParity(const EdgeGrid& grid, const cg::Point& p) {
  const CGAL::Bbox_2 pb = p.bbox();
  const CGAL::Bbox_2 ray(pb.xmin(), pb.ymin(), std::max(grid.bounds().xmax(), pb.xmax()), pb.ymax());
  bool inside = false, on_edge = false;
  grid.forEachNear(ray, [&](const RingEdge& e) {
    if (CGAL::do_overlap(pb, e.box) && CGAL::collinear(e.a, e.b, p) &&
        CGAL::collinear_are_ordered_along_line(e.a, p, e.b)) {
      on_edge = true;  // also a horizontal edge, or an end point, that the count skips
      return;
    }
    const bool a_above = CGAL::compare_y(e.a, p) == CGAL::LARGER;
    const bool b_above = CGAL::compare_y(e.b, p) == CGAL::LARGER;
    if (a_above == b_above) return;
    const cg::Point& lo = a_above ? e.b : e.a;
    const cg::Point& hi = a_above ? e.a : e.b;
    const CGAL::Orientation o = CGAL::orientation(lo, hi, p);
    if (o == CGAL::COLLINEAR) on_edge = true;
    if (o == CGAL::LEFT_TURN) inside = !inside;  // the edge crosses the ray right of p
  });
  if (on_edge) return std::nullopt;
  return inside;
}

std::vector<char> PolygonSet::containsConvex(std::span<const Polygon* const> convex) const {
  std::vector<char> out(convex.size(), 0);
  if (convex.empty() || impl_->set.is_empty()) return out;
  const EdgeGrid& grid = edgeGridOf(*impl_);
  // A polygon that no boundary edge meets in its interior lies wholly inside or wholly
  // outside the set, and an interior point of it (on no edge) says which.
  std::vector<std::size_t> unmet;
  std::vector<cg::Point> probes;
  for (std::size_t i = 0; i < convex.size(); ++i) {
    const std::vector<cg::Point> w = convexRing(*convex[i]);
    CGAL::Bbox_2 box = w.front().bbox();
    for (const cg::Point& p : w) box += p.bbox();
    bool met = false;
    grid.forEachNear(box, [&](const RingEdge& e) { met = met || meetsInterior(w, e); });
    if (met) continue;
    unmet.push_back(i);
    probes.push_back(interiorPoint(w));
  }
  // Each probe by the parity of the edges right of it (about √n of the n edges each), or
  // all in one batched location (a sweep, O((n + m) log(n + m)) with a large constant),
  // whichever is cheaper.
  const double n = static_cast<double>(grid.edges().size()), m = static_cast<double>(probes.size());
  if (m > 0 && m * (std::sqrt(n) + 4.0) <= 16.0 * (n + m)) {
    std::vector<cg::Point> rest;
    std::vector<std::size_t> rest_of;
    for (std::size_t k = 0; k < unmet.size(); ++k) {
      if (const std::optional<bool> in = insideByParity(grid, probes[k])) {
        out[unmet[k]] = *in;
      } else {
        rest.push_back(probes[k]);
        rest_of.push_back(unmet[k]);
      }
    }
    unmet = std::move(rest_of);
    probes = std::move(rest);
  }
  const std::vector<CGAL::Oriented_side> sides = sidesOf(impl_->set, probes);
  for (std::size_t k = 0; k < unmet.size(); ++k) out[unmet[k]] = sides[k] == CGAL::ON_POSITIVE_SIDE;
  return out;
}

bool PolygonSet::containsSet(const PolygonSet& other) const {
  if (other.impl_->set.is_empty()) return true;
  if (impl_->set.is_empty()) return false;
  // A vertex of `other` strictly outside this set answers no without the difference: each
  // by the exact parity of this set's edges right of it (a vertex on an edge says nothing).
  const EdgeGrid& grid = edgeGridOf(*impl_);
  for (const cg::PolygonWithHoles& p : pieces(other.impl_->set))
    for (auto v = p.outer_boundary().vertices_begin(); v != p.outer_boundary().vertices_end(); ++v)
      if (insideByParity(grid, *v) == std::optional<bool>(false)) return false;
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

Box PolygonSet::enclosingBox() const {
  if (empty()) throw InputError("bounding box of an empty polygon set: expected a non-empty set");
  std::optional<CGAL::Bbox_2> box;
  for (const cg::PolygonWithHoles& p : pieces(impl_->set)) {
    const CGAL::Bbox_2 b = p.outer_boundary().bbox();  // holes lie inside their outer ring
    box = box ? *box + b : b;
  }
  return Box(Vec2(box->xmin(), box->ymin()), Vec2(box->xmax(), box->ymax()));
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
