// Subdivision: an exact arrangement of region boundaries, labelled segments and rays
// (CGAL Arrangement_2 over Epeck with consolidated curve data), flattened into index
// arrays. The third CGAL translation unit of the module.
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arrangement_2.h>
#include <gmpxx.h>

#include <algorithm>
#include <cfenv>
#include <chrono>
#include <list>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

#include "cgal_bridge.h"
#include "cgal_sweep_traits.h"
#include "subdivision_impl.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/subdivision.h"

namespace viscon {

using subdivision_detail::CurveInfo;

bool subdivision_detail::isDoublePoint(const cg::Point& p) {
  return cg::SweepTraits::isDoublePoint(p);
}

namespace {

using subdivision_detail::isDoublePoint;
using Traits = cg::CurveTraits;
// The reference sweep (plain exact kernel) and the filtered one (cgal_sweep_traits.h).
using Arrangement = CGAL::Arrangement_2<Traits, CGAL::Arr_extended_dcel<Traits, int, int, int>>;
using FilteredArrangement =
    CGAL::Arrangement_2<cg::SweepTraits, CGAL::Arr_extended_dcel<cg::SweepTraits, int, int, int>>;
using Vector = cg::Kernel::Vector_2;
constexpr double kUnit = 1.1102230246251565e-16;  // 2^-53

Vec2 doublesOf(const cg::Point& p) {
  const auto& a = CGAL::approx(p);
  return Vec2(a.x().inf(), a.y().inf());
}
CurveInfo segmentCurve(bool region, int id, const cg::Point& a, const cg::Point& b) {
  CurveInfo c{region, id, a, b};
  if (isDoublePoint(a) && isDoublePoint(b)) {
    c.line = CurveInfo::kSegment;
    c.from = doublesOf(a);
    c.to = doublesOf(b);
  }
  return c;
}

// Enclosures in extended precision (x87 long double, 64-bit significand) with outward
// rounding: every operation runs with the FPU rounding upward, lower bounds through
// negation (−((−a) · b) rounds a · b down).
struct Wide {
  long double lo, hi;
};
// Clang reorders and folds floating-point operations across fesetround unless told that
// the code reads the floating-point environment (GCC does not move them here, and warns on
// the pragma): the enclosures below and their rounding depend on it.
#ifdef __clang__
#pragma STDC FENV_ACCESS ON
#endif

// Hides a value from the optimiser: it assumes rounding to nearest, where −((−a) · b) is
// a · b, and would fold the negations away.
long double opaque(long double v) {
  asm volatile("" : "+m"(v));
  return v;
}
Wide wide(double x) { return {x, x}; }
Wide operator+(const Wide& a, const Wide& b) { return {-(opaque(-a.lo) - b.lo), a.hi + b.hi}; }
Wide operator-(const Wide& a, const Wide& b) { return {-(opaque(-a.lo) + b.hi), a.hi - b.lo}; }
Wide operator*(const Wide& a, const Wide& b) {
  const long double p[4][2] = {{a.lo, b.lo}, {a.lo, b.hi}, {a.hi, b.lo}, {a.hi, b.hi}};
  Wide r{std::numeric_limits<long double>::infinity(), -std::numeric_limits<long double>::infinity()};
  for (const auto& f : p) {
    r.lo = std::min(r.lo, -(opaque(-f[0]) * f[1]));
    r.hi = std::max(r.hi, f[0] * f[1]);
  }
  return r;
}
// Precondition: b does not contain 0.
Wide operator/(const Wide& a, const Wide& b) {
  return a * Wide{-(opaque(-1.0L) / b.hi), 1.0L / b.lo};
}

// The intersection of the supporting lines of two curves with double descriptions, p1 + s d1
// with s = cross(p2 − p1, d2) / cross(d1, d2), enclosed in extended precision; false when the
// lines may be parallel. Must run with the FPU rounding upward (see roundedMeet); kept out of
// line so that no floating-point operation moves across the rounding-mode changes.
[[gnu::noinline]] bool meetUpward(const CurveInfo& c1, const CurveInfo& c2, Wide& x, Wide& y) {
  const auto direction = [](const CurveInfo& c, Wide& dx, Wide& dy) {
    if (c.line == CurveInfo::kRay) {
      dx = wide(c.to.x()), dy = wide(c.to.y());
    } else {
      dx = wide(c.to.x()) - wide(c.from.x()), dy = wide(c.to.y()) - wide(c.from.y());
    }
  };
  Wide d1x, d1y, d2x, d2y;
  direction(c1, d1x, d1y);
  direction(c2, d2x, d2y);
  const Wide den = d1x * d2y - d1y * d2x;
  if (!(den.lo > 0.0L || den.hi < 0.0L)) return false;
  const Wide px = wide(c1.from.x()), py = wide(c1.from.y());
  const Wide wx = wide(c2.from.x()) - px, wy = wide(c2.from.y()) - py;
  const Wide t = (wx * d2y - wy * d2x) / den;
  x = px + t * d1x;
  y = py + t * d1y;
  return true;
}

// The end from + length · to of a ray, enclosed as meetUpward does.
[[gnu::noinline]] void rayEndUpward(const CurveInfo& c, Wide& x, Wide& y) {
  x = wide(c.from.x()) + wide(c.length) * wide(c.to.x());
  y = wide(c.from.y()) + wide(c.length) * wide(c.to.y());
}

// v rounded toward zero to a double: the exact kernel's conversion of a rational
// (mpq_get_d), which the reference mode uses.
double towardZero(long double v) {
  double d = static_cast<double>(v);
  if (std::fabs(static_cast<long double>(d)) > std::fabs(v)) d = std::nextafter(d, 0.0);
  return d + 0.0;  // no −0
}

}  // namespace

bool subdivision_detail::roundedMeet(const CurveInfo& c1, const CurveInfo* c2, double& out_x,
                                     double& out_y, bool& x_known, bool& y_known) {
  if (c1.line == CurveInfo::kNone || (c2 && c2->line == CurveInfo::kNone)) return false;
  Wide x, y;
  const int mode = std::fegetround();
  std::fesetround(FE_UPWARD);
  bool ok = true;
  if (c2)
    ok = meetUpward(c1, *c2, x, y);
  else
    rayEndUpward(c1, x, y);
  std::fesetround(mode);
  asm volatile("" ::: "memory");  // the roundings below happen after the mode is restored
  if (!ok) return false;
  const double x0 = towardZero(x.lo), x1 = towardZero(x.hi);
  const double y0 = towardZero(y.lo), y1 = towardZero(y.hi);
  if (!x_known && x0 == x1) out_x = x0, x_known = true;
  if (!y_known && y0 == y1) out_y = y0, y_known = true;
  return true;
}

#ifdef __clang__
#pragma STDC FENV_ACCESS OFF
#endif

CurveInfo subdivision_detail::rayCurve(const cg::Point& p, const VertexRay& ray) {
  const Vector d(ray.direction.x(), ray.direction.y());
  CurveInfo c{false, ray.label, p, p + d * cg::Kernel::FT(ray.length)};
  // A vertex constructed as an intersection may still be a pair of doubles (a goal's end
  // point on an axis-parallel edge): its exact value, once evaluated, narrows its interval
  // to a point, and the ray gets a double description.
  if (!isDoublePoint(p)) CGAL::exact(p);
  if (isDoublePoint(p)) {
    c.line = CurveInfo::kRay;
    c.from = doublesOf(p);
    c.to = ray.direction;
    c.length = ray.length;
  }
  return c;
}

namespace {

void addRegion(Subdivision::Impl& impl, const PolygonSet& region, int r) {
  std::vector<cg::PolygonWithHoles> pieces;
  region.impl().set.polygons_with_holes(std::back_inserter(pieces));
  const auto ring = [&](const cg::Polygon& poly) {
    // Outer boundaries are CCW and holes CW in CGAL: either way the region is on the left.
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e)
      impl.curves.push_back(segmentCurve(true, r, e->source(), e->target()));
  };
  for (const cg::PolygonWithHoles& p : pieces) {
    ring(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) ring(*h);
  }
}

}  // namespace

namespace {

using Clock = std::chrono::steady_clock;

// CGAL's insertion of curves into an empty arrangement (CGAL::insert: the x-monotone
// pieces, then one surface sweep with the construction visitor), with a visitor that stops
// the sweep once `deadline` has passed (checked every 256 events). A stopped sweep still
// completes CGAL's bookkeeping, so nothing leaks; the partial arrangement is discarded and
// SubdivisionCancelled thrown.
template <class Arr, class Curve>
void sweepInto(Arr& arr, const std::vector<Curve>& input,
               const std::optional<Clock::time_point>& deadline) {
  using Gt2 = typename Arr::Geometry_traits_2;
  using Event = CGAL::Arr_construction_event<Gt2, Arr, typename Arr::Allocator>;
  using Subcurve = CGAL::Arr_construction_subcurve<Gt2, Event, typename Arr::Allocator>;
  using Helper = typename Arr::Topology_traits::template Construction_helper<Event, Subcurve>;
  class Visitor : public CGAL::Arr_construction_ss_visitor<Helper, Visitor> {
   public:
    using Base = CGAL::Arr_construction_ss_visitor<Helper, Visitor>;
    Visitor(Arr* a, const std::optional<Clock::time_point>& d) : Base(a), deadline_(d) {}
    bool after_handle_event(typename Base::Event* e, typename Base::Status_line_iterator it,
                            bool flag) {
      const bool done = Base::after_handle_event(e, it, flag);
      if (deadline_ && !stopped && (++events_ & 255u) == 0 && Clock::now() > *deadline_) {
        stopped = true;
        this->stop_sweep();
      }
      return done;
    }
    bool stopped = false;

   private:
    const std::optional<Clock::time_point>& deadline_;
    unsigned events_ = 0;
  };
  std::list<typename Gt2::X_monotone_curve_2> xcurves;
  std::list<typename Gt2::Point_2> points;
  CGAL::Surface_sweep_2::make_x_monotone(input.begin(), input.end(), std::back_inserter(xcurves),
                                         std::back_inserter(points), arr.geometry_traits());
  CGAL::Arr_accessor<Arr> access(arr);
  access.notify_before_global_change();
  Visitor visitor(&arr, deadline);
  CGAL::Surface_sweep_2::Surface_sweep_2<Visitor> sweep(arr.geometry_traits(), &visitor);
  sweep.sweep(xcurves.begin(), xcurves.end(), points.begin(), points.end());
  access.notify_after_global_change();
  if (visitor.stopped) throw SubdivisionCancelled();
}

}  // namespace

void Subdivision::Impl::build() {
  std::vector<Traits::Curve_2> input;
  input.reserve(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i)
    input.emplace_back(cg::SegmentTraits::Curve_2(curves[i].a, curves[i].b), static_cast<int>(i));
  if (mode == SubdivisionMode::kReference) {
    Arrangement arr;
    sweepInto(arr, input, deadline);
    flatten(arr);
  } else {
    const cg::SweepTraits traits;
    FilteredArrangement arr(&traits);
    sweepInto(arr, input, deadline);
    flatten(arr);
  }
}

// A vertex's exact coordinates rounded to doubles as the exact kernel rounds them (toward
// zero), found without exact numbers where that is certain: a coordinate whose
// interval approximation is a single value is exact; so is x on a vertical input curve
// whose end points have one double x (y likewise on horizontal ones, such as the bounds'
// sides); and a vertex on two input curves with double descriptions (input segments with
// double end points, rays from double points) is their lines' intersection, rounded from
// an extended-precision enclosure (roundedMeet); so is a ray's far end. Only otherwise is
// the exact value evaluated and rounded.
template <class Vertex>
Vec2 Subdivision::Impl::filteredDoubles(const Vertex& v, const std::vector<double>& vertical_x,
                                        const std::vector<double>& horizontal_y) const {
  const auto& a = CGAL::approx(v->point());
  bool x_known = a.x().is_point(), y_known = a.y().is_point();
  double x = a.x().inf(), y = a.y().inf();
  if ((x_known && y_known) || v->is_isolated()) return x_known && y_known ? Vec2(x, y) : cg::toVec(v->point());
  std::size_t ids[4];
  std::size_t n = 0;
  auto c = v->incident_halfedges();
  const auto end = c;
  do {
    for (auto d = c->curve().data().begin(); d != c->curve().data().end(); ++d) {
      const auto i = static_cast<std::size_t>(*d);
      if (!x_known && !std::isnan(vertical_x[i])) x = vertical_x[i], x_known = true;
      if (!y_known && !std::isnan(horizontal_y[i])) y = horizontal_y[i], y_known = true;
    }
    const auto first = static_cast<std::size_t>(*c->curve().data().begin());
    if (n < 4 && curves[first].line != CurveInfo::kNone) ids[n++] = first;
  } while (++c != end);
  for (std::size_t k = 0; k < n && !(x_known && y_known); ++k) {
    for (std::size_t l = k + 1; l < n; ++l) {
      if (ids[k] == ids[l]) continue;
      if (roundedMeet(curves[ids[k]], &curves[ids[l]], x, y, x_known, y_known)) break;
    }
  }
  // The far end of a ray, where most rays end (inside an obstacle, on no other curve): a
  // vertex of degree one is an end point of its one curve, and not the ray's double source.
  if (n == 1 && v->degree() == 1 && curves[ids[0]].line == CurveInfo::kRay &&
      v->incident_halfedges()->curve().data().size() == 1)
    roundedMeet(curves[ids[0]], nullptr, x, y, x_known, y_known);
  if (x_known && y_known) return Vec2(x, y);
  return cg::toVec(v->point());
}

template <class Arr>
void Subdivision::Impl::flattenRotations(Arr& arr) {
  // Vertices: outgoing half-edges, counter-clockwise (CGAL circulates incoming ones
  // clockwise; their twins in reverse order are the outgoing ones counter-clockwise).
  vertex_start.assign(points.size() + 1, 0);
  vertex_out.clear();
  vertex_out.reserve(2 * arr.number_of_edges());
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    const auto vi = static_cast<std::size_t>(v->data());
    const std::size_t first = vertex_out.size();
    if (!v->is_isolated()) {
      auto c = v->incident_halfedges();
      const auto end = c;
      do {
        vertex_out.push_back(static_cast<std::uint32_t>(c->twin()->data()));
      } while (++c != end);
    }
    std::reverse(vertex_out.begin() + static_cast<std::ptrdiff_t>(first), vertex_out.end());
    vertex_start[vi + 1] = static_cast<std::uint32_t>(vertex_out.size() - first);
  }
  // The loop visited vertices in index order, so the counts are in place: prefix sums.
  for (std::size_t v = 0; v < points.size(); ++v) vertex_start[v + 1] += vertex_start[v];
}

// Edges (numbered in the arrangement's order): the curve each runs along, labels and region
// sides.
template <class Arr>
void Subdivision::Impl::flattenEdges(Arr& arr) {
  const std::size_t edges = arr.number_of_edges();
  edge_label_start.assign(edges + 1, 0);
  edge_curve.assign(edges, 0);
  edge_along.assign(edges, 1);
  edge_labels.clear();
  region_side.assign(edges * regions, 0);
  // An edge runs along each of its curves, forwards or backwards: the two agree exactly
  // when both go from the lexicographically smaller end point to the larger (no exact
  // vector is constructed).
  std::vector<char> curve_rightward(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i)
    curve_rightward[i] = CGAL::compare_xy(curves[i].a, curves[i].b) == CGAL::SMALLER;
  std::vector<int> labels;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const auto ei = static_cast<std::size_t>(e->data()) / 2;
    const bool rightward = e->direction() == CGAL::ARR_LEFT_TO_RIGHT;
    edge_curve[ei] = static_cast<std::uint32_t>(*e->curve().data().begin());
    edge_along[ei] = (curve_rightward[edge_curve[ei]] != 0) == rightward ? 1 : -1;
    labels.clear();
    for (auto d = e->curve().data().begin(); d != e->curve().data().end(); ++d) {
      const auto ci = static_cast<std::size_t>(*d);
      const CurveInfo& c = curves[ci];
      if (c.region) {
        region_side[ei * regions + static_cast<std::size_t>(c.id)] =
            static_cast<std::int8_t>((curve_rightward[ci] != 0) == rightward ? 1 : -1);
      } else {
        labels.push_back(c.id);
      }
    }
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    edge_labels.insert(edge_labels.end(), labels.begin(), labels.end());
    edge_label_start[ei + 1] = static_cast<std::uint32_t>(labels.size());
  }
  for (std::size_t e = 0; e < edges; ++e) edge_label_start[e + 1] += edge_label_start[e];
}

template <class Arr>
void Subdivision::Impl::flatten(Arr& arr) {
  // Vertical and horizontal input curves with double coordinates (NaN: not such a curve).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> vertical_x(curves.size(), nan), horizontal_y(curves.size(), nan);
  if (mode == SubdivisionMode::kFiltered) {
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const auto &a = CGAL::approx(curves[i].a), &b = CGAL::approx(curves[i].b);
      if (a.x().is_point() && b.x().is_point() && a.x().inf() == b.x().inf())
        vertical_x[i] = a.x().inf();
      if (a.y().is_point() && b.y().is_point() && a.y().inf() == b.y().inf())
        horizontal_y[i] = a.y().inf();
    }
  }

  // Number the cells.
  int index = 0;
  points.clear();
  deferred.clear();
  meets.clear();
  points.reserve(arr.number_of_vertices());
  rounded.clear();
  rounded.reserve(arr.number_of_vertices());
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    v->set_data(index++);
    points.push_back(v->point());
    rounded.push_back(mode == SubdivisionMode::kReference
                          ? cg::toVec(v->point())
                          : filteredDoubles(v, vertical_x, horizontal_y));
  }
  index = 0;
  const std::size_t edges = arr.number_of_edges();
  he_source.assign(2 * edges, 0);
  he_target.assign(2 * edges, 0);
  he_face.assign(2 * edges, 0);
  he_next.assign(2 * edges, 0);
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    e->set_data(2 * index);
    e->twin()->set_data(2 * index + 1);
    ++index;
  }
  index = 0;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(index++);
  const std::size_t faces = arr.number_of_faces();

  // Half-edges.
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) {
    const auto i = static_cast<std::size_t>(h->data());
    he_source[i] = static_cast<std::uint32_t>(h->source()->data());
    he_target[i] = static_cast<std::uint32_t>(h->target()->data());
    he_face[i] = static_cast<std::uint32_t>(h->face()->data());
    he_next[i] = static_cast<std::uint32_t>(h->next()->data());
  }

  flattenRotations(arr);

  flattenEdges(arr);

  face_unbounded.assign(faces, 0);
  std::size_t outer = faces;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) {
      face_unbounded[static_cast<std::size_t>(f->data())] = 1;
      outer = static_cast<std::size_t>(f->data());
    }
  }
  VISCON_CHECK(outer < faces, "subdivision without an unbounded face");
  finishCells(faces, outer);
}

void Subdivision::Impl::finishCells(std::size_t faces, std::size_t outer) {
  const std::size_t edges = he_source.size() / 2;
  // Faces: their half-edges.
  face_start.assign(faces + 1, 0);
  for (std::size_t h = 0; h < 2 * edges; ++h) ++face_start[he_face[h] + 1];
  for (std::size_t f = 0; f < faces; ++f) face_start[f + 1] += face_start[f];
  face_he.assign(2 * edges, 0);
  {
    std::vector<std::uint32_t> fill(face_start.begin(), face_start.end() - 1);
    for (std::size_t h = 0; h < 2 * edges; ++h)
      face_he[fill[he_face[h]]++] = static_cast<std::uint32_t>(h);
  }

  // Region membership of faces: breadth-first from the unbounded face (outside every
  // bounded region); crossing a boundary edge of region r enters or leaves r.
  face_regions.assign(faces, 0);
  std::vector<char> seen(faces, 0);
  std::deque<std::size_t> queue{outer};
  seen[outer] = 1;
  while (!queue.empty()) {
    const std::size_t f = queue.front();
    queue.pop_front();
    for (std::uint32_t k = face_start[f]; k < face_start[f + 1]; ++k) {
      const std::size_t h = face_he[k];
      const std::size_t g = he_face[h ^ 1u];
      std::uint32_t mask = face_regions[f];
      const std::size_t e = h / 2;
      for (std::size_t r = 0; r < regions; ++r) {
        int s = region_side[e * regions + r];
        if (s == 0) continue;
        if (h & 1u) s = -s;  // relative to h
        // s > 0: region on the left of h (face f), so g, on the right, is outside.
        if (s > 0)
          mask &= ~(1u << r);
        else
          mask |= (1u << r);
      }
      if (!seen[g]) {
        seen[g] = 1;
        face_regions[g] = mask;
        queue.push_back(g);
      }
    }
  }

  edge_regions.assign(edges, 0);
  for (std::size_t e = 0; e < edges; ++e) {
    std::uint32_t mask = face_regions[he_face[2 * e]] | face_regions[he_face[2 * e + 1]];
    for (std::size_t r = 0; r < regions; ++r)
      if (region_side[e * regions + r] != 0) mask |= (1u << r);
    edge_regions[e] = mask;
  }
  vertex_regions.assign(vertexCount(), 0);
  for (std::size_t v = 0; v < vertexCount(); ++v)
    for (std::uint32_t k = vertex_start[v]; k < vertex_start[v + 1]; ++k)
      vertex_regions[v] |= edge_regions[vertex_out[k] / 2];
}

Subdivision::Subdivision(std::span<const PolygonSet> regions,
                         std::span<const LabeledSegment> segments, SubdivisionMode mode,
                         std::optional<std::chrono::steady_clock::time_point> deadline) {
  if (regions.size() > 32) throw InputError("subdivision: at most 32 regions");
  auto impl = std::make_shared<Impl>();
  impl->regions = regions.size();
  impl->mode = mode;
  impl->deadline = deadline;
  for (std::size_t r = 0; r < regions.size(); ++r) addRegion(*impl, regions[r], static_cast<int>(r));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i].segment;
    requireFinite(s.a, "subdivision segment start");
    requireFinite(s.b, "subdivision segment end");
    if (s.a == s.b)
      throw InputError("subdivision: segment " + std::to_string(i) + " has equal end points " +
                       format(s.a));
    if (segments[i].label < 0) throw InputError("subdivision: segment labels must be >= 0");
    impl->curves.push_back(segmentCurve(false, segments[i].label, cg::toCgal(s.a), cg::toCgal(s.b)));
  }
  impl->build();
  impl_ = std::move(impl);
}

Subdivision Subdivision::withRays(
    std::span<const VertexRay> rays,
    std::optional<std::chrono::steady_clock::time_point> deadline) const {
  auto impl = std::make_shared<Impl>();
  impl->regions = impl_->regions;
  impl->mode = impl_->mode;
  impl->deadline = deadline;
  impl->curves = impl_->curves;
  impl->curves.reserve(impl->curves.size() + rays.size());
  for (const VertexRay& ray : rays) {
    if (ray.vertex >= impl_->vertexCount()) throw InputError("subdivision ray: no such vertex");
    requireFinite(ray.direction, "subdivision ray direction");
    if (!(ray.length > 0.0) || !std::isfinite(ray.length) || ray.direction.norm() == 0.0)
      throw InputError("subdivision ray: needs a positive length and a non-zero direction");
    if (ray.label < 0) throw InputError("subdivision: ray labels must be >= 0");
    impl->curves.push_back(subdivision_detail::rayCurve(impl_->exactPoint(ray.vertex), ray));
  }
  impl->inserted = impl->mode == SubdivisionMode::kFiltered && impl->insertRays(*impl_, rays);
  if (!impl->inserted) impl->build();
  return Subdivision(std::shared_ptr<const Impl>(std::move(impl)));
}

bool Subdivision::raysInserted() const { return impl_->inserted; }
std::size_t Subdivision::vertexCount() const { return impl_->vertexCount(); }
std::size_t Subdivision::edgeCount() const { return impl_->he_source.size() / 2; }
std::size_t Subdivision::faceCount() const { return impl_->face_unbounded.size(); }
std::size_t Subdivision::regionCount() const { return impl_->regions; }

Vec2 Subdivision::point(std::size_t v) const { return impl_->rounded.at(v); }
std::span<const std::uint32_t> Subdivision::outgoing(std::size_t v) const {
  return {impl_->vertex_out.data() + impl_->vertex_start[v],
          impl_->vertex_out.data() + impl_->vertex_start[v + 1]};
}
bool Subdivision::vertexInRegion(std::size_t v, std::size_t r) const {
  return (impl_->vertex_regions[v] >> r) & 1u;
}
std::size_t Subdivision::source(std::size_t h) const { return impl_->he_source[h]; }
std::size_t Subdivision::target(std::size_t h) const { return impl_->he_target[h]; }
std::size_t Subdivision::face(std::size_t h) const { return impl_->he_face[h]; }
std::size_t Subdivision::next(std::size_t h) const { return impl_->he_next[h]; }

namespace {

// A floating-point filter for the sign of a 2x2 determinant or dot product of (b − a) and
// d, with a and b exact points rounded to doubles (error < 1 ulp): each coordinate of b − a is off by
// at most 2 ulp of max(|a|, |b|) (rounding of a and b) plus 1 ulp (the subtraction), and
// the products and the sum add a few ulp of the result's magnitude. The bound below is
// several times that; when the value is within it, the exact kernel decides.

std::optional<int> filteredSign(const Vec2& a, const Vec2& b, const Vec2& d, bool det) {
  const Vec2 e = b - a;
  const double v = det ? e.x() * d.y() - e.y() * d.x() : e.x() * d.x() + e.y() * d.y();
  const double m = std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())});
  const double bound = 16.0 * kUnit * (m * (std::abs(d.x()) + std::abs(d.y())) +
                                       std::abs(e.x() * d.y()) + std::abs(e.y() * d.x()) +
                                       std::abs(e.x() * d.x()) + std::abs(e.y() * d.y()));
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return std::nullopt;
}

// The same filter for cross(b1 − a1, b2 − a2) with all four points rounded: each computed
// difference e is off from the exact one by at most u·|e| + 4u·m (m: the larger end-point
// coordinate), and the bound covers the first-order terms of both factors, their product
// and the rounding of the determinant, with a factor of 4 to spare.
std::optional<int> filteredTurn(const Vec2& a1, const Vec2& b1, const Vec2& a2, const Vec2& b2) {
  const Vec2 e1 = b1 - a1, e2 = b2 - a2;
  const double v = e1.x() * e2.y() - e1.y() * e2.x();
  const double m1 = std::max({std::abs(a1.x()), std::abs(a1.y()), std::abs(b1.x()), std::abs(b1.y())});
  const double m2 = std::max({std::abs(a2.x()), std::abs(a2.y()), std::abs(b2.x()), std::abs(b2.y())});
  const double d1x = kUnit * (std::abs(e1.x()) + 4.0 * m1), d1y = kUnit * (std::abs(e1.y()) + 4.0 * m1);
  const double d2x = kUnit * (std::abs(e2.x()) + 4.0 * m2), d2y = kUnit * (std::abs(e2.y()) + 4.0 * m2);
  const double bound =
      4.0 * (d1x * std::abs(e2.y()) + d1y * std::abs(e2.x()) + d2y * std::abs(e1.x()) +
             d2x * std::abs(e1.y()) + d1x * d2y + d1y * d2x +
             3.0 * kUnit * (std::abs(e1.x() * e2.y()) + std::abs(e1.y() * e2.x())));
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return std::nullopt;
}

}  // namespace

bool Subdivision::Impl::exactDirection(std::size_t h, mpq_class& x, mpq_class& y) const {
  if (mode != SubdivisionMode::kFiltered) return false;
  const CurveInfo& c = curves[edge_curve[h / 2]];
  if (c.line == CurveInfo::kNone) return false;
  c.lineDirection(x, y);
  if ((edge_along[h / 2] < 0) != ((h & 1u) != 0)) x = -x, y = -y;
  return true;
}

// Where the filters cannot decide (nearly parallel directions, exact zeros), the signs come
// from the curves' double descriptions in rational arithmetic on the input doubles, which
// is much cheaper than evaluating the lazily constructed vertices.
int Subdivision::Impl::side(std::size_t h, const Vec2& d) const {
  const std::size_t s = he_source[h], t = he_target[h];
  if (auto f = filteredSign(rounded[s], rounded[t], d, true)) return *f;
  if (mpq_class x, y; exactDirection(h, x, y)) return sgn(mpq_class(x * d.y() - y * d.x()));
  const Vector e = exactPoint(t) - exactPoint(s);
  return static_cast<int>(CGAL::sign(CGAL::determinant(e, Vector(d.x(), d.y()))));
}
int Subdivision::Impl::along(std::size_t h, const Vec2& d) const {
  const std::size_t s = he_source[h], t = he_target[h];
  if (auto f = filteredSign(rounded[s], rounded[t], d, false)) return *f;
  if (mpq_class x, y; exactDirection(h, x, y)) return sgn(mpq_class(x * d.x() + y * d.y()));
  const Vector e = exactPoint(t) - exactPoint(s);
  return static_cast<int>(CGAL::sign(e * Vector(d.x(), d.y())));
}
int Subdivision::Impl::turn(std::size_t h1, std::size_t h2) const {
  // Two pieces of one input curve are collinear: an exact zero that no filter can certify
  // (a straight corner where a ray meets an edge, met at every such vertex).
  if (mode == SubdivisionMode::kFiltered && edge_curve[h1 / 2] == edge_curve[h2 / 2]) return 0;
  const auto& R = rounded;
  if (auto f = filteredTurn(R[he_source[h1]], R[he_target[h1]], R[he_source[h2]], R[he_target[h2]]))
    return *f;
  if (mpq_class x1, y1, x2, y2; exactDirection(h1, x1, y1) && exactDirection(h2, x2, y2))
    return sgn(mpq_class(x1 * y2 - y1 * x2));
  const Vector d1 = exactPoint(he_target[h1]) - exactPoint(he_source[h1]);
  const Vector d2 = exactPoint(he_target[h2]) - exactPoint(he_source[h2]);
  return static_cast<int>(CGAL::sign(CGAL::determinant(d1, d2)));
}

const cg::Point& Subdivision::Impl::exactPoint(std::size_t v) const {
  if (!deferred.empty() && deferred[v]) {
    // Where two input curves' supporting lines meet (they are not parallel there).
    const CurveInfo& c1 = curves[meets[v].first];
    const CurveInfo& c2 = curves[meets[v].second];
    const auto hit = CGAL::intersection(cg::Kernel::Line_2(c1.a, c1.b), cg::Kernel::Line_2(c2.a, c2.b));
    const cg::Point* p = hit ? boost::get<cg::Point>(&*hit) : nullptr;
    VISCON_CHECK(p != nullptr, "subdivision: a deferred vertex's curves do not meet in a point");
    points[v] = *p;
    deferred[v] = 0;
  }
  return points[v];
}

std::optional<std::size_t> Subdivision::Impl::sectorOf(std::size_t v, const Vec2& u) const {
  const std::uint32_t* out = vertex_out.data() + vertex_start[v];
  const std::size_t k = vertex_start[v + 1] - vertex_start[v];
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t g = out[i], g2 = out[(i + 1) % k];
    const int sg = side(g, u);
    if (sg == 0 && along(g, u) > 0) return std::nullopt;
    if (k == 1) return i;
    const int sg2 = side(g2, u);
    // The sector from g counter-clockwise to g2 (face(g) on its left), convex or not.
    const bool inside = turn(g, g2) > 0 ? sg > 0 && sg2 < 0 : !(sg2 >= 0 && sg <= 0);
    if (inside) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Subdivision::sectorOf(std::size_t v, const Vec2& d) const {
  return impl_->sectorOf(v, d);
}
int Subdivision::side(std::size_t h, const Vec2& d) const { return impl_->side(h, d); }
int Subdivision::along(std::size_t h, const Vec2& d) const { return impl_->along(h, d); }
int Subdivision::turn(std::size_t h1, std::size_t h2) const { return impl_->turn(h1, h2); }

std::span<const int> Subdivision::labels(std::size_t e) const {
  return {impl_->edge_labels.data() + impl_->edge_label_start[e],
          impl_->edge_labels.data() + impl_->edge_label_start[e + 1]};
}
int Subdivision::regionSide(std::size_t e, std::size_t r) const {
  return impl_->region_side[e * impl_->regions + r];
}
bool Subdivision::edgeInRegion(std::size_t e, std::size_t r) const {
  return (impl_->edge_regions[e] >> r) & 1u;
}
bool Subdivision::faceInRegion(std::size_t f, std::size_t r) const {
  return (impl_->face_regions[f] >> r) & 1u;
}
bool Subdivision::faceUnbounded(std::size_t f) const { return impl_->face_unbounded[f] != 0; }
std::span<const std::uint32_t> Subdivision::faceHalfedges(std::size_t f) const {
  return {impl_->face_he.data() + impl_->face_start[f],
          impl_->face_he.data() + impl_->face_start[f + 1]};
}

PolygonSet Subdivision::unionOfFaces(std::span<const char> selected) const {
  const Impl& s = *impl_;
  if (selected.size() != faceCount())
    throw InputError("unionOfFaces: expected one flag per face");
  const auto in = [&](std::size_t f) { return selected[f] != 0 && !s.face_unbounded[f]; };
  const std::size_t H = s.he_source.size();
  const auto separating = [&](std::size_t h) { return in(s.he_face[h]) && !in(s.he_face[h ^ 1u]); };

  // Chain the separating half-edges into closed walks (selected faces on the left); at a
  // vertex, the next one is found by turning through the selected faces around it.
  std::vector<char> used(H, 0);
  std::vector<cg::Polygon> loops;
  std::vector<std::size_t> walk;
  std::unordered_map<std::size_t, std::size_t> at;  // vertex → position in `walk`
  for (std::size_t start = 0; start < H; ++start) {
    if (used[start] || !separating(start)) continue;
    walk.clear();
    at.clear();
    std::size_t h = start;
    const auto emit = [&](std::size_t from) {
      // Vertices walk[from..] form a simple loop.
      cg::Polygon ring;
      for (std::size_t k = from; k < walk.size(); ++k) ring.push_back(s.exactPoint(walk[k]));
      if (ring.size() >= 3) {
        if (ring.is_clockwise_oriented()) ring.reverse_orientation();
        loops.push_back(std::move(ring));
      }
    };
    do {
      used[h] = 1;
      const std::size_t v = s.he_source[h];
      // Split the walk into simple loops where it revisits a vertex (a pinch).
      if (auto it = at.find(v); it != at.end()) {
        const std::size_t from = it->second;
        emit(from);
        for (std::size_t k = from; k < walk.size(); ++k) at.erase(walk[k]);
        walk.resize(from);
      }
      at[v] = walk.size();
      walk.push_back(v);
      std::size_t g = s.he_next[h];
      std::size_t guard = 0;
      while (!separating(g)) {
        g = s.he_next[g ^ 1u];
        VISCON_CHECK(++guard <= H, "unionOfFaces: walk around a vertex did not close");
      }
      h = g;
    } while (h != start);
    emit(0);
  }
  // One loop bounds the union alone (no sweep for intersections: the loop is simple).
  if (loops.size() == 1) return wrap(newSet(loops.front()));
  auto result = newSet();
  if (!loops.empty()) result->set.symmetric_difference(loops.begin(), loops.end());
  return wrap(std::move(result));
}

}  // namespace viscon
