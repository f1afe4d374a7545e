// An exact planar subdivision (arrangement) of region boundaries and labelled segments,
// with index-based access for the classification algorithms that run over its cells.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "viscon/geometry/polygon_set.h"
#include "viscon/geometry/ray_shooting.h"

namespace viscon {

/// An input segment of a Subdivision with a caller-defined label (≥ 0).
struct LabeledSegment {
  Segment segment;
  int label = 0;
};

/// A ray cast from a vertex of a Subdivision: the exact segment from the vertex's exact
/// point p to p + length · direction (the doubles are taken as exact rationals, so rays
/// from one direction are exactly parallel).
struct VertexRay {
  std::size_t vertex = 0;
  Vec2 direction = Vec2::UnitX();
  double length = 0.0;
  int label = 0;
};

/// Thrown by Subdivision's construction when its deadline has passed.
struct SubdivisionCancelled : std::runtime_error {
  SubdivisionCancelled() : std::runtime_error("subdivision: the deadline passed") {}
};

/// How a Subdivision computes its arrangement; both give the same exact arrangement.
/// kFiltered (the default) settles the sweep's exact identities (a point shared by two
/// curves, a point constructed on a curve) combinatorially and rounds vertices to doubles
/// from extended-precision enclosures where those decide the rounding; kReference is the
/// plain exact sweep with every vertex rounded from its exact value (the baseline of tests
/// and benchmarks).
enum class SubdivisionMode { kFiltered, kReference };

/// The arrangement of the boundaries of a few closed regions (region r = index in the
/// input) and of labelled segments, in exact rational arithmetic (CGAL Epeck); every
/// intersection is a vertex, overlapping pieces share one edge that carries all their
/// labels. Cells are numbered: vertices 0..V−1, edges 0..E−1, faces 0..F−1; edge e has the
/// two half-edges 2e and 2e + 1 (twins), each with the face on its LEFT.
///
/// Construction by one sweep (O((n + k) log n) for n segments and k intersections); rays
/// are added by a new sweep or, in the filtered mode, inserted into the built arrangement.
/// Immutable after construction; like PolygonSet, used by one thread at a time (the exact
/// numbers are evaluated lazily, without synchronisation).
class Subdivision {
 public:
  /// At most 32 regions. Segments must have distinct end points (InputError). With a
  /// deadline, the sweep checks the clock every 256 events and throws SubdivisionCancelled
  /// once it has passed.
  Subdivision(std::span<const PolygonSet> regions, std::span<const LabeledSegment> segments,
              SubdivisionMode mode = SubdivisionMode::kFiltered,
              std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);
  /// The same input plus rays from this subdivision's vertices (a new arrangement, in the
  /// same mode; the deadline as for the constructor).
  Subdivision withRays(std::span<const VertexRay> rays,
                       std::optional<std::chrono::steady_clock::time_point> deadline =
                           std::nullopt) const;

  /// True when withRays made this subdivision by inserting the rays into its base's
  /// arrangement (filtered mode, every crossing certified in interval arithmetic); false
  /// when it ran a new sweep (the reference mode, the constructor, or an input the filters
  /// could not decide). Both give the same arrangement.
  bool raysInserted() const;

  std::size_t vertexCount() const;
  std::size_t edgeCount() const;
  std::size_t faceCount() const;
  std::size_t regionCount() const;

  /// Vertex v's exact point rounded to doubles (toward zero, as the exact kernel converts;
  /// the same doubles in either mode).
  Vec2 point(std::size_t v) const;
  /// Outgoing half-edges of vertex v in counter-clockwise order.
  std::span<const std::uint32_t> outgoing(std::size_t v) const;
  /// Is vertex v in the closed region r?
  bool vertexInRegion(std::size_t v, std::size_t r) const;

  std::size_t source(std::size_t h) const;
  std::size_t target(std::size_t h) const;
  std::size_t face(std::size_t h) const;
  static std::size_t twin(std::size_t h) { return h ^ 1u; }
  /// The next half-edge along the boundary of face(h) (face on the left).
  std::size_t next(std::size_t h) const;
  /// Exact sign of cross(target(h) − source(h), d): +1 if d points to the left of h.
  int side(std::size_t h, const Vec2& d) const;
  /// Exact sign of (target(h) − source(h)) · d.
  int along(std::size_t h, const Vec2& d) const;
  /// Exact sign of cross(dir(h1), dir(h2)).
  int turn(std::size_t h1, std::size_t h2) const;
  /// Where direction d leaves vertex v: the index i into outgoing(v) such that d lies
  /// strictly inside the counter-clockwise sector from outgoing(v)[i] to the next one (the
  /// sector of face(outgoing(v)[i])); nullopt when d runs along an edge or v has none.
  std::optional<std::size_t> sectorOf(std::size_t v, const Vec2& d) const;

  /// Labels of the input segments (and rays) that contain edge e, ascending, no repeats.
  std::span<const int> labels(std::size_t e) const;
  /// Whether edge e lies on the boundary of region r, and on which side of half-edge 2e
  /// the region lies: +1 left, −1 right, 0 not on r's boundary.
  int regionSide(std::size_t e, std::size_t r) const;
  /// Is edge e in the closed region r (on its boundary or inside)?
  bool edgeInRegion(std::size_t e, std::size_t r) const;

  /// Is face f in region r (faces are wholly inside or outside)?
  bool faceInRegion(std::size_t f, std::size_t r) const;
  bool faceUnbounded(std::size_t f) const;
  /// All half-edges with face f on their left (outer and inner boundaries).
  std::span<const std::uint32_t> faceHalfedges(std::size_t f) const;

  /// The union of the faces with selected[f] != 0, exactly (its boundary consists of the
  /// edges between selected and unselected faces). selected.size() == faceCount().
  PolygonSet unionOfFaces(std::span<const char> selected) const;

  struct Impl;

 private:
  explicit Subdivision(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace viscon
