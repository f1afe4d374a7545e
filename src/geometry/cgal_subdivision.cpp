// Subdivision: an exact arrangement of region boundaries, labelled segments and rays
// (CGAL Arrangement_2 over Epeck with consolidated curve data), flattened into index
// arrays. The third CGAL translation unit of the module.
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>

#include "cgal_bridge.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/subdivision.h"

namespace viscon {

namespace {

using SegmentTraits = CGAL::Arr_segment_traits_2<cg::Kernel>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Vector = cg::Kernel::Vector_2;

// One input curve: a region boundary piece (region on the left of a → b) or a labelled
// segment. Curves are identified in the arrangement by their index here.
struct CurveInfo {
  bool region = false;
  int id = 0;  // region index or label
  cg::Point a, b;
};

}  // namespace

struct Subdivision::Impl {
  std::vector<CurveInfo> curves;
  std::size_t regions = 0;

  std::vector<cg::Point> points;                 // per vertex
  std::vector<Vec2> rounded;                     // per vertex, nearest doubles
  std::vector<std::uint32_t> vertex_start, vertex_out;  // CSR: outgoing, CCW
  std::vector<std::uint32_t> vertex_regions;     // bit r: in closed region r

  std::vector<std::uint32_t> he_source, he_target, he_face, he_next;  // per half-edge
  std::vector<std::uint32_t> edge_label_start;  // CSR over edges
  std::vector<int> edge_labels;
  std::vector<std::int8_t> region_side;  // edges × regions
  std::vector<std::uint32_t> edge_regions;  // bit r: edge in closed region r

  std::vector<std::uint32_t> face_regions;
  std::vector<char> face_unbounded;
  std::vector<std::uint32_t> face_start, face_he;  // CSR

  void build();
};

namespace {

void addRegion(Subdivision::Impl& impl, const PolygonSet& region, int r) {
  std::vector<cg::PolygonWithHoles> pieces;
  region.impl().set.polygons_with_holes(std::back_inserter(pieces));
  const auto ring = [&](const cg::Polygon& poly) {
    // Outer boundaries are CCW and holes CW in CGAL: either way the region is on the left.
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e)
      impl.curves.push_back(CurveInfo{true, r, e->source(), e->target()});
  };
  for (const cg::PolygonWithHoles& p : pieces) {
    ring(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) ring(*h);
  }
}

}  // namespace

void Subdivision::Impl::build() {
  Arrangement arr;
  {
    std::vector<Traits::Curve_2> input;
    input.reserve(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i)
      input.emplace_back(SegmentTraits::Curve_2(curves[i].a, curves[i].b), static_cast<int>(i));
    CGAL::insert(arr, input.begin(), input.end());
  }

  // Number the cells.
  int index = 0;
  points.clear();
  points.reserve(arr.number_of_vertices());
  rounded.clear();
  rounded.reserve(arr.number_of_vertices());
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    v->set_data(index++);
    points.push_back(v->point());
    rounded.push_back(cg::toVec(v->point()));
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

  // Vertices: outgoing half-edges, counter-clockwise (CGAL circulates incoming ones
  // clockwise; their twins in reverse order are the outgoing ones counter-clockwise).
  vertex_start.assign(points.size() + 1, 0);
  vertex_out.clear();
  vertex_out.reserve(2 * edges);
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

  // Edges: labels and region sides.
  edge_label_start.assign(edges + 1, 0);
  edge_labels.clear();
  region_side.assign(edges * regions, 0);
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const auto ei = static_cast<std::size_t>(e->data()) / 2;
    const Vector dir = e->target()->point() - e->source()->point();
    std::vector<int> labels;
    for (auto d = e->curve().data().begin(); d != e->curve().data().end(); ++d) {
      const CurveInfo& c = curves[static_cast<std::size_t>(*d)];
      if (c.region) {
        const auto s = CGAL::sign((c.b - c.a) * dir);
        region_side[ei * regions + static_cast<std::size_t>(c.id)] =
            static_cast<std::int8_t>(s == CGAL::POSITIVE ? 1 : -1);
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
  face_unbounded.assign(faces, 0);
  std::size_t outer = faces;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) {
      face_unbounded[static_cast<std::size_t>(f->data())] = 1;
      outer = static_cast<std::size_t>(f->data());
    }
  }
  VISCON_CHECK(outer < faces, "subdivision without an unbounded face");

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
  vertex_regions.assign(points.size(), 0);
  for (std::size_t v = 0; v < points.size(); ++v)
    for (std::uint32_t k = vertex_start[v]; k < vertex_start[v + 1]; ++k)
      vertex_regions[v] |= edge_regions[vertex_out[k] / 2];
}

Subdivision::Subdivision(std::span<const PolygonSet> regions,
                         std::span<const LabeledSegment> segments) {
  if (regions.size() > 32) throw InputError("subdivision: at most 32 regions");
  auto impl = std::make_shared<Impl>();
  impl->regions = regions.size();
  for (std::size_t r = 0; r < regions.size(); ++r) addRegion(*impl, regions[r], static_cast<int>(r));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i].segment;
    requireFinite(s.a, "subdivision segment start");
    requireFinite(s.b, "subdivision segment end");
    if (s.a == s.b)
      throw InputError("subdivision: segment " + std::to_string(i) + " has equal end points " +
                       format(s.a));
    if (segments[i].label < 0) throw InputError("subdivision: segment labels must be >= 0");
    impl->curves.push_back(CurveInfo{false, segments[i].label, cg::toCgal(s.a), cg::toCgal(s.b)});
  }
  impl->build();
  impl_ = std::move(impl);
}

Subdivision Subdivision::withRays(std::span<const VertexRay> rays) const {
  auto impl = std::make_shared<Impl>();
  impl->regions = impl_->regions;
  impl->curves = impl_->curves;
  impl->curves.reserve(impl->curves.size() + rays.size());
  for (const VertexRay& ray : rays) {
    if (ray.vertex >= impl_->points.size()) throw InputError("subdivision ray: no such vertex");
    requireFinite(ray.direction, "subdivision ray direction");
    if (!(ray.length > 0.0) || !std::isfinite(ray.length) || ray.direction.norm() == 0.0)
      throw InputError("subdivision ray: needs a positive length and a non-zero direction");
    if (ray.label < 0) throw InputError("subdivision: ray labels must be >= 0");
    const cg::Point& p = impl_->points[ray.vertex];
    const Vector d(ray.direction.x(), ray.direction.y());
    impl->curves.push_back(CurveInfo{false, ray.label, p, p + d * cg::Kernel::FT(ray.length)});
  }
  impl->build();
  return Subdivision(std::shared_ptr<const Impl>(std::move(impl)));
}

std::size_t Subdivision::vertexCount() const { return impl_->points.size(); }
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
// d, with a and b the doubles nearest to exact points: each coordinate of b − a is off by
// at most 2 ulp of max(|a|, |b|) (rounding of a and b) plus 1 ulp (the subtraction), and
// the products and the sum add a few ulp of the result's magnitude. The bound below is
// several times that; when the value is within it, the exact kernel decides.
constexpr double kUnit = 1.1102230246251565e-16;  // 2^-53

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

}  // namespace

int Subdivision::side(std::size_t h, const Vec2& d) const {
  const std::size_t s = impl_->he_source[h], t = impl_->he_target[h];
  if (auto f = filteredSign(impl_->rounded[s], impl_->rounded[t], d, true)) return *f;
  const cg::Point& a = impl_->points[s];
  const cg::Point& b = impl_->points[t];
  return static_cast<int>(CGAL::sign(CGAL::determinant(b - a, Vector(d.x(), d.y()))));
}
int Subdivision::along(std::size_t h, const Vec2& d) const {
  const std::size_t s = impl_->he_source[h], t = impl_->he_target[h];
  if (auto f = filteredSign(impl_->rounded[s], impl_->rounded[t], d, false)) return *f;
  const cg::Point& a = impl_->points[s];
  const cg::Point& b = impl_->points[t];
  return static_cast<int>(CGAL::sign((b - a) * Vector(d.x(), d.y())));
}
int Subdivision::turn(std::size_t h1, std::size_t h2) const {
  const auto& P = impl_->points;
  const Vector d1 = P[impl_->he_target[h1]] - P[impl_->he_source[h1]];
  const Vector d2 = P[impl_->he_target[h2]] - P[impl_->he_source[h2]];
  return static_cast<int>(CGAL::sign(CGAL::determinant(d1, d2)));
}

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
      for (std::size_t k = from; k < walk.size(); ++k) ring.push_back(s.points[walk[k]]);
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
  cg::Set result;
  if (!loops.empty()) result.symmetric_difference(loops.begin(), loops.end());
  return wrap(std::move(result));
}

}  // namespace viscon
