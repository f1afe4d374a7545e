// Module-internal: the representation behind Subdivision (index arrays over the cells of an
// exact arrangement) and the helpers its two builders share. Included only by the CGAL
// translation units cgal_subdivision.cpp (the surface sweep) and ray_insertion.cpp (rays
// added to a built subdivision).
#pragma once

#include <gmpxx.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "cgal_bridge.h"
#include "viscon/geometry/subdivision.h"

namespace viscon {

namespace subdivision_detail {

// One input curve: a region boundary piece (region on the left of a → b) or a labelled
// segment. Curves are identified in the arrangement by their index here.
struct CurveInfo {
  bool region = false;
  int id = 0;  // region index or label
  cg::Point a, b;
  // The supporting line in doubles, when it has such a description: through the double
  // points from and to (kSegment), or through from along the double direction to (kRay,
  // exact: a ray's end is from + length · to). For the intersections' intervals.
  enum Line : char { kNone, kSegment, kRay } line = kNone;
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  double length = 0.0;  // kRay: b = from + length · to

  // The direction a → b of the double line, exactly (up to a positive factor); line ≠ kNone.
  void lineDirection(mpq_class& x, mpq_class& y) const {
    x = line == kRay ? mpq_class(to.x()) : mpq_class(to.x()) - mpq_class(from.x());
    y = line == kRay ? mpq_class(to.y()) : mpq_class(to.y()) - mpq_class(from.y());
  }
};

// Is p exactly a pair of doubles (its interval approximation a single point)?
bool isDoublePoint(const cg::Point& p);
// The ray of `ray` as an input curve (its exact end constructed from p).
CurveInfo rayCurve(const cg::Point& p, const VertexRay& ray);
// The exact intersection of two curves' supporting lines rounded toward zero, where an
// extended-precision enclosure decides it (c2 null: the far end of the ray c1); each
// coordinate is decided on its own (x_known, y_known are set, x and y written, for the
// ones that are). False when the lines may be parallel or a curve has no double line.
bool roundedMeet(const CurveInfo& c1, const CurveInfo* c2, double& out_x, double& out_y,
                 bool& x_known, bool& y_known);

}  // namespace subdivision_detail

struct Subdivision::Impl {
  using CurveInfo = subdivision_detail::CurveInfo;
  std::vector<CurveInfo> curves;
  std::size_t regions = 0;
  SubdivisionMode mode = SubdivisionMode::kFiltered;
  std::optional<std::chrono::steady_clock::time_point> deadline;  // of build()
  bool inserted = false;  // rays added by insertRays

  // Per vertex: the exact point, or (deferred[v] != 0) the two curves whose supporting
  // lines meet there, constructed on first use by exactPoint.
  mutable std::vector<cg::Point> points;
  mutable std::vector<char> deferred;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> meets;
  std::vector<Vec2> rounded;                     // per vertex, nearest doubles
  std::vector<std::uint32_t> vertex_start, vertex_out;  // CSR: outgoing, CCW
  std::vector<std::uint32_t> vertex_regions;     // bit r: in closed region r

  std::vector<std::uint32_t> he_source, he_target, he_face, he_next;  // per half-edge
  std::vector<std::uint32_t> edge_curve;  // per edge: one input curve that contains it
  std::vector<std::int8_t> edge_along;     // +1: half-edge 2e runs along that curve, −1 against

  std::vector<std::uint32_t> edge_label_start;  // CSR over edges
  std::vector<int> edge_labels;
  std::vector<std::int8_t> region_side;  // edges × regions
  std::vector<std::uint32_t> edge_regions;  // bit r: edge in closed region r

  std::vector<std::uint32_t> face_regions;
  std::vector<char> face_unbounded;
  std::vector<std::uint32_t> face_start, face_he;  // CSR

  std::size_t vertexCount() const { return rounded.size(); }
  const cg::Point& exactPoint(std::size_t v) const;
  // The exact direction of half-edge h up to a positive factor, from the double
  // description of its curve (see CurveInfo::line); false when it has none.
  bool exactDirection(std::size_t h, mpq_class& x, mpq_class& y) const;
  // Exact signs, as Subdivision::side, along and turn.
  int side(std::size_t h, const Vec2& d) const;
  int along(std::size_t h, const Vec2& d) const;
  int turn(std::size_t h1, std::size_t h2) const;
  // As Subdivision::sectorOf.
  std::optional<std::size_t> sectorOf(std::size_t v, const Vec2& u) const;

  void build();
  template <class Arr>
  void flatten(Arr& arr);
  template <class Arr>
  void flattenRotations(Arr& arr);  // outgoing half-edges of each vertex, counter-clockwise
  template <class Arr>
  void flattenEdges(Arr& arr);
  template <class Vertex>
  Vec2 filteredDoubles(const Vertex& v, const std::vector<double>& vertical_x,
                       const std::vector<double>& horizontal_y) const;
  // From the half-edges (he_*, vertex_start/out) and the edges' region sides, given the
  // number of faces (he_face set) and the unbounded one: the faces' half-edges, region
  // membership of faces, edges and vertices.
  void finishCells(std::size_t faces, std::size_t outer);
  // Rays added to `base` (same curves plus one per ray), without a new sweep; false where
  // the floating-point filters cannot certify every decision (then build() is used).
  bool insertRays(const Impl& base, std::span<const VertexRay> rays);
};

}  // namespace viscon
