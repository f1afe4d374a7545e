// Strong and weak backprojections by an exact arrangement and a fixed point over its cells.
//
// 1. Pass 1: the arrangement of the free-space boundary (region 0), the watched and goal
//    regions, the early-firing zones, the goal and watched segments, and short markers
//    that split contact edges at goal end points.
// 2. From every free vertex of pass 1, the two reversed cone rays −d_left and −d_right,
//    each cut just past the first curve that stops a motion (the free-space boundary,
//    the watched segments or the watched region's boundary). Pass 2 adds them. By
//    Erdmann's argument the boundary of the backprojection consists of pieces of these
//    curves, so each face of pass 2 is wholly inside or wholly outside it.
// 3. Every free face, edge and vertex is a node; its successors are the cells a motion
//    from it can enter next, plus two sinks GOOD (terminated in G) and BAD (terminated
//    outside G, stuck, or touched the bounds). The strong backprojection is the greatest
//    fixed point "no successor is bad" (the complement of what can reach BAD); cycles in
//    the cell graph are harmless because s = x·v* increases along every motion that does
//    not stick, so no motion stays in a cycle of cells for ever. The weak backprojection is
//    what can reach GOOD. Both are linear in the size of the graph.
#include "viscon/planning/backprojection.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/geometry/subdivision.h"

namespace viscon {

namespace {

constexpr double kPi = std::numbers::pi;
// Angular slack of the floating-point direction tests: each test errs on the side of more
// behaviours, which keeps the result conservative.
constexpr double kAngleSlack = 1e-9;

// kRayLeft/kRayRight: rays along −d_left / −d_right (exactly parallel to that direction).
enum Label : int { kRayLeft = 0, kGoal = 1, kWatched = 2, kMarker = 3, kRayRight = 4 };

double angleOf(const Vec2& d) { return std::atan2(d.y(), d.x()); }

// Angle from a to b going counter-clockwise, in [0, 2π).
double ccwAngle(double a, double b) {
  double d = b - a;
  while (d < 0.0) d += 2.0 * kPi;
  while (d >= 2.0 * kPi) d -= 2.0 * kPi;
  return d;
}

// Is angle x within the counter-clockwise arc from a spanning `width`, widened by `slack`
// on both sides?
bool inArc(double x, double a, double width, double slack) {
  const double off = ccwAngle(a - slack, x);
  return off <= width + 2.0 * slack;
}

// The graph of cells: nodes are faces, edges, vertices of the subdivision and two sinks.
struct CellGraph {
  std::size_t faces = 0, edges = 0, vertices = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;  // (from, to)
  std::vector<char> active;  // free cells that take part

  std::uint32_t face(std::size_t f) const { return static_cast<std::uint32_t>(f); }
  std::uint32_t edge(std::size_t e) const { return static_cast<std::uint32_t>(faces + e); }
  std::uint32_t vertex(std::size_t v) const {
    return static_cast<std::uint32_t>(faces + edges + v);
  }
  std::uint32_t good() const { return static_cast<std::uint32_t>(faces + edges + vertices); }
  std::uint32_t bad() const { return good() + 1; }
  std::size_t size() const { return faces + edges + vertices + 2; }
  void arc(std::uint32_t from, std::uint32_t to) { arcs.emplace_back(from, to); }

  // Nodes that can reach `sink` (backward breadth-first search).
  std::vector<char> reaching(std::uint32_t sink) const {
    const std::size_t n = size();
    std::vector<std::uint32_t> start(n + 1, 0);
    for (const auto& [from, to] : arcs) ++start[to + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<std::uint32_t> preds(arcs.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& [from, to] : arcs) preds[fill[to]++] = from;
    std::vector<char> mark(n, 0);
    std::vector<std::uint32_t> stack{sink};
    mark[sink] = 1;
    while (!stack.empty()) {
      const std::uint32_t x = stack.back();
      stack.pop_back();
      for (std::uint32_t k = start[x]; k < start[x + 1]; ++k) {
        const std::uint32_t p = preds[k];
        if (!mark[p]) {
          mark[p] = 1;
          stack.push_back(p);
        }
      }
    }
    return mark;
  }
};

struct VertexStar;

// An arrangement built under the options' deadline: its cancellation is the backprojection's.
template <class Build>
Subdivision underDeadline(Build build) {
  try {
    return build();
  } catch (const SubdivisionCancelled&) {
    throw BackprojectionCancelled();
  }
}

}  // namespace

// The direction-independent first pass and what it was built from.
struct BackprojectionSetup::Impl {
  const CSpace* cspace = nullptr;
  Termination term;
  Goal goal;
  BackprojectionOptions options;
  std::optional<std::size_t> watched_region, goal_region;
  std::vector<std::pair<std::size_t, std::size_t>> zones;  // (zone, allowed)
  std::optional<Subdivision> base;
};

namespace {

class Builder {
 public:
  Builder(const CSpace& cspace, const MotionModel& motion, const Termination& termination,
          const Goal& goal, const BackprojectionOptions& options)
      : cspace_(cspace), motion_(motion), term_(termination), goal_(goal), options_(options) {
    scale_ = (cspace_.bounds().hi() - cspace_.bounds().lo()).norm();
    tol_ = 1e-9 * scale_;
  }

  // The first pass (validates the goal), into `setup`.
  void prepare(BackprojectionSetup::Impl& setup);
  Backprojection run(const BackprojectionSetup::Impl& setup);

 private:
  // Region indices in the subdivision.
  static constexpr std::size_t kFree = 0;
  std::optional<std::size_t> watched_region_, goal_region_;
  std::vector<std::pair<std::size_t, std::size_t>> zones_;  // (zone, allowed)

  void checkDeadline() const {
    if (options_.deadline && std::chrono::steady_clock::now() > *options_.deadline)
      throw BackprojectionCancelled();
  }
  void validateGoal();
  std::vector<LabeledSegment> baseSegments() const;
  std::vector<VertexRay> rays(const Subdivision& base) const;
  void classify(const Subdivision& s, CellGraph& g) const;
  void classifyFace(const Subdivision& s, std::size_t f, CellGraph& g) const;
  void classifyEdge(const Subdivision& s, std::size_t e, CellGraph& g) const;
  void classifyVertex(const Subdivision& s, std::size_t v, CellGraph& g) const;
  void sweepVertex(const Subdivision& s, std::size_t v, std::uint32_t stick_sink,
                   CellGraph& g) const;
  VertexStar vertexStar(const Subdivision& s, std::size_t v) const;
  std::vector<double> vertexProbes(const VertexStar& st) const;

  // Exact sign of cross(dir(h), d) for d = ±cone direction, short-cut for the rays that are
  // parallel to it by construction (the exact kernel would have to prove the zero).
  int side(const Subdivision& s, std::size_t h, const Vec2& d) const {
    const std::size_t e = h / 2;
    if ((d == cone_.left || d == -cone_.left) && hasLabel(s, e, kRayLeft)) return 0;
    if ((d == cone_.right || d == -cone_.right) && hasLabel(s, e, kRayRight)) return 0;
    return s.side(h, d);
  }
  bool hasLabel(const Subdivision& s, std::size_t e, int label) const {
    const auto l = s.labels(e);
    return std::binary_search(l.begin(), l.end(), label);
  }
  bool onBoundsBox(const Vec2& p) const {
    const Box& b = cspace_.bounds();
    return p.x() == b.lo().x() || p.x() == b.hi().x() || p.y() == b.lo().y() ||
           p.y() == b.hi().y();
  }
  // Edge on the free-space boundary; its half-edge with free space on the left.
  std::optional<std::size_t> freeSide(const Subdivision& s, std::size_t e) const {
    const int side = s.regionSide(e, kFree);
    if (side == 0) return std::nullopt;
    return side > 0 ? 2 * e : 2 * e + 1;
  }
  bool boundsEdge(const Subdivision& s, std::size_t e) const {
    const Vec2 a = s.point(s.source(2 * e)), b = s.point(s.target(2 * e));
    const Box& box = cspace_.bounds();
    return (a.x() == b.x() && (a.x() == box.lo().x() || a.x() == box.hi().x())) ||
           (a.y() == b.y() && (a.y() == box.lo().y() || a.y() == box.hi().y()));
  }
  bool goalContactEdge(const Subdivision& s, std::size_t e) const;
  // The goal lies on the C-obstacle boundary (contact, stick, release).
  bool onBoundaryGoal() const {
    return term_.on == StopOn::kContact || term_.on == StopOn::kStick ||
           term_.on == StopOn::kRelease;
  }
  // A contact cell: a free-side edge or a vertex on a C-obstacle edge (not the bounds).
  bool contactVertex(const Subdivision& s, std::size_t v) const;
  bool goalPoint(const Vec2& p) const;
  // A contact vertex in G (see Goal::closed).
  bool vertexInGoal(const Subdivision& s, std::size_t v) const;
  // kRelease: a motion that leaves contact ends there, so every arc from a contact cell
  // to a cell off the boundary becomes an arc to GOOD (the cell is in G) or BAD.
  void releaseArcs(const Subdivision& s, CellGraph& g) const;
  void boundaryCells(const Subdivision& full, const CellGraph& graph,
                     const std::vector<char>& to_bad, Backprojection& out) const;
  std::vector<Polygon> closureCuts(const Subdivision& full, const CellGraph& graph,
                                   const std::vector<char>& to_bad,
                                   const std::vector<char>& strong) const;
  // Does contact with an edge of free-space tangent `t` end a kContact motion?
  enum class Fires { kNever, kMaybe, kCertain };
  Fires contactFires(const Vec2& t) const {
    if (term_.normal.norm() == 0.0) return Fires::kCertain;
    const Vec2 n = rotateCcw90(t.normalized());
    const Vec2 w = term_.normal.normalized();
    const double a = std::abs(std::atan2(cross2(w, n), w.dot(n)));
    const double slack = 1e-9;
    if (a + term_.normal_error <= term_.normal_cone - slack) return Fires::kCertain;
    if (a - term_.normal_error <= term_.normal_cone + slack) return Fires::kMaybe;
    return Fires::kNever;
  }
  bool inZoneHazard(const Subdivision& s, char kind, std::size_t i) const;
  // Termination of a cell by the region predicate: nullopt if none, else whether in G.
  std::optional<bool> regionStop(const Subdivision& s, char kind, std::size_t i) const;

  const CSpace& cspace_;
  const MotionModel& motion_;
  const Termination& term_;
  const Goal& goal_;
  const BackprojectionOptions& options_;
  ConeDirections cone_;
  double scale_ = 1.0;
  double tol_ = 1e-9;
  std::vector<char> goal_edge_cache_;
};

void Builder::validateGoal() {
  for (std::size_t i = 0; i < goal_.segments.size(); ++i) {
    const Segment& s = goal_.segments[i];
    requireFinite(s.a, "goal segment start");
    requireFinite(s.b, "goal segment end");
    if ((s.a - s.b).norm() <= tol_)
      throw InputError("backprojection: goal segment " + std::to_string(i) +
                       " has zero length (" + format(s.a) + ")");
    if (onBoundaryGoal()) {
      // It must lie on a C-obstacle edge of the free-space boundary.
      bool on = false;
      for (const BoundaryEdge& be : cspace_.boundaryEdges()) {
        if (be.kind != BoundaryEdge::kObstacle) continue;
        const Segment es{be.a, be.b};
        if (distanceToSegment(s.a, es) <= tol_ && distanceToSegment(s.b, es) <= tol_) {
          on = true;
          break;
        }
      }
      if (!on)
        throw InputError("backprojection: goal segment " + std::to_string(i) + " from " +
                         format(s.a) + " to " + format(s.b) +
                         " does not lie on one C-obstacle edge of the free-space boundary");
    }
  }
  for (std::size_t i = 0; i < goal_.points.size(); ++i) {
    requireFinite(goal_.points[i], "goal point");
    if (!onBoundaryGoal())
      throw InputError("backprojection: goal points are only meaningful for contact, stick and "
                       "release goals");
    bool on = false;
    for (const BoundaryEdge& be : cspace_.boundaryEdges())
      on = on || (be.kind == BoundaryEdge::kObstacle &&
                  distanceToSegment(goal_.points[i], Segment{be.a, be.b}) <= tol_);
    if (!on)
      throw InputError("backprojection: goal point " + std::to_string(i) + " at " +
                       format(goal_.points[i]) + " is not on a C-obstacle edge");
  }
  if (term_.on == StopOn::kRegion && goal_.region.empty())
    throw InputError("backprojection: the region predicate needs a non-empty goal region");
  if (onBoundaryGoal() && goal_.segments.empty() && goal_.points.empty())
    throw InputError("backprojection: the goal has no segments or points");
  if (term_.on == StopOn::kCrossing && goal_.segments.empty())
    throw InputError("backprojection: the goal has no segments");
}

std::vector<LabeledSegment> Builder::baseSegments() const {
  std::vector<LabeledSegment> out;
  if (term_.on == StopOn::kCrossing) {
    // A goal piece that lies along a watched segment is not inserted itself (its rounded
    // end points are off the segment's exact line, which would leave a sliver between
    // them): short markers across the watched segment split it at the goal's end points,
    // and the pieces of the watched segment along the goal are labelled goal afterwards.
    const double m = 1e-7 * scale_;
    for (const Segment& g : goal_.segments) {
      bool along = false;
      for (const Segment& w : term_.crossings) {
        if ((w.a - w.b).norm() <= tol_) continue;
        if (distanceToSegment(g.a, w) > tol_ || distanceToSegment(g.b, w) > tol_) continue;
        along = true;
        const Vec2 n = rotateCcw90((w.b - w.a).normalized());
        for (const Vec2& p : {g.a, g.b})
          if ((p - w.a).norm() > tol_ && (p - w.b).norm() > tol_)
            out.push_back({Segment{p - m * n, p + m * n}, kMarker});
      }
      if (!along) out.push_back({g, kGoal});
    }
    for (const Segment& s : term_.crossings)
      if ((s.a - s.b).norm() > tol_) out.push_back({s, kWatched});
  } else if (onBoundaryGoal()) {
    // Goal end points split their contact edge: a short marker across the edge there.
    const double m = 1e-7 * scale_;
    std::vector<Vec2> ends = goal_.points;
    for (const Segment& s : goal_.segments) ends.insert(ends.end(), {s.a, s.b});
    for (const Vec2& p : ends) {
      for (const BoundaryEdge& be : cspace_.boundaryEdges()) {
        if (be.kind != BoundaryEdge::kObstacle) continue;
        if (distanceToSegment(p, Segment{be.a, be.b}) > tol_) continue;
        if ((p - be.a).norm() <= tol_ || (p - be.b).norm() <= tol_) continue;
        out.push_back({Segment{p - m * be.normal, p + m * be.normal}, kMarker});
      }
    }
  }
  return out;
}

std::vector<VertexRay> Builder::rays(const Subdivision& base) const {
  // Curves that stop a motion, for the first hit of each ray.
  std::vector<Segment> blocking;
  for (const BoundaryEdge& be : cspace_.boundaryEdges()) blocking.push_back({be.a, be.b});
  if (term_.on == StopOn::kCrossing) {
    for (const Segment& s : goal_.segments) blocking.push_back(s);
    for (const Segment& s : term_.crossings)
      if ((s.a - s.b).norm() > tol_) blocking.push_back(s);
  }
  if (term_.on == StopOn::kRegion && watched_region_) {
    for (std::size_t e = 0; e < base.edgeCount(); ++e)
      if (base.regionSide(e, *watched_region_) != 0)
        blocking.push_back({base.point(base.source(2 * e)), base.point(base.target(2 * e))});
  }
  // Pieces that rounding collapsed to a point cannot block anything.
  std::erase_if(blocking, [&](const Segment& x) { return (x.b - x.a).norm() <= tol_; });
  const RayShooter shooter(std::move(blocking));
  const double lead = 1e-9 * scale_;      // start a little upstream of the vertex
  const double overshoot = 1e-9 * scale_;  // end a little past the hit
  const double diag = (cspace_.bounds().hi() - cspace_.bounds().lo()).norm();

  std::vector<std::pair<Vec2, int>> dirs{{cone_.left, kRayLeft}};
  if (cone_.right != cone_.left) dirs.push_back({cone_.right, kRayRight});
  std::vector<VertexRay> out;
  for (std::size_t v = 0; v < base.vertexCount(); ++v) {
    if (!base.vertexInRegion(v, kFree)) continue;
    const auto out_he = base.outgoing(v);
    // Marker tips are not vertices of the problem.
    bool real = false;
    for (const std::uint32_t h : out_he) {
      const std::size_t e = h / 2;
      const auto l = base.labels(e);
      bool marker_only = !l.empty();
      for (const int x : l) marker_only = marker_only && x == kMarker;
      bool region_edge = false;
      for (std::size_t r = 0; r < base.regionCount(); ++r)
        region_edge = region_edge || base.regionSide(e, r) != 0;
      if (!marker_only || region_edge) real = true;
    }
    if (!real) continue;
    const Vec2 p = base.point(v);
    for (const auto& [d, ray_label] : dirs) {
      const Vec2 u = -d;
      // Only rays that start into free space (not along an existing edge: nothing new).
      bool into_free = true;
      if (!out_he.empty()) {
        const auto sector = base.sectorOf(v, u);
        const std::size_t f = sector ? base.face(out_he[*sector]) : 0;
        into_free = sector && base.faceInRegion(f, kFree) && !base.faceUnbounded(f);
      }
      if (!into_free) continue;
      // Shoot from slightly upstream of p so that the curves through p do not count.
      const auto hit = shooter.shoot(p + lead * u, u);
      const double length = hit ? lead + hit->t + overshoot : diag;
      out.push_back(VertexRay{v, u, length, ray_label});
    }
  }
  return out;
}

bool Builder::goalContactEdge(const Subdivision& s, std::size_t e) const {
  const Vec2 a = s.point(s.source(2 * e)), b = s.point(s.target(2 * e));
  const Vec2 mid = 0.5 * (a + b);
  for (const Segment& g : goal_.segments)
    if (distanceToSegment(mid, g) <= tol_ && distanceToSegment(a, g) <= tol_ &&
        distanceToSegment(b, g) <= tol_)
      return true;
  return false;
}

// kind: 'f' face, 'e' edge, 'v' vertex.
std::optional<bool> Builder::regionStop(const Subdivision& s, char kind, std::size_t i) const {
  if (term_.on != StopOn::kRegion || !watched_region_) return std::nullopt;
  const auto in = [&](std::size_t r) {
    return kind == 'f' ? s.faceInRegion(i, r) : kind == 'e' ? s.edgeInRegion(i, r)
                                                            : s.vertexInRegion(i, r);
  };
  if (!in(*watched_region_)) return std::nullopt;
  return in(*goal_region_);
}

bool Builder::inZoneHazard(const Subdivision& s, char kind, std::size_t i) const {
  for (const auto& [zone, allowed] : zones_) {
    if (kind == 'f') {
      if (s.faceInRegion(i, zone) && !s.faceInRegion(i, allowed)) return true;
    } else if (kind == 'e') {
      // Closed sets: an edge on the allowed set's boundary is allowed.
      if (s.edgeInRegion(i, zone) && !s.edgeInRegion(i, allowed)) return true;
    } else {
      if (s.vertexInRegion(i, zone) && !s.vertexInRegion(i, allowed)) return true;
    }
  }
  return false;
}

void Builder::classifyFace(const Subdivision& s, std::size_t f, CellGraph& g) const {
  const auto node = g.face(f);
  if (const auto stop = regionStop(s, 'f', f)) {
    g.arc(node, *stop ? g.good() : g.bad());
    return;
  }
  if (inZoneHazard(s, 'f', f)) {
    g.arc(node, g.bad());
    return;
  }
  const Vec2 nl = -cone_.left, nr = -cone_.right;
  for (const std::uint32_t h : s.faceHalfedges(f)) {
    // Out through the edge of h: some direction points to the right of h.
    if (side(s, h, cone_.left) < 0 || side(s, h, cone_.right) < 0) g.arc(node, g.edge(h / 2));
    // Straight into the vertex at the end of h: some reversed direction lies strictly
    // inside the face's corner there (from next(h) counter-clockwise to twin(h)).
    const std::size_t a = s.next(h), b = h ^ 1u;
    const auto strictlyInside = [&](const Vec2& u) {
      if (a == b) return !(side(s, a, u) == 0 && s.along(a, u) > 0);
      const int t = s.turn(a, b);
      if (t > 0) return side(s, a, u) > 0 && side(s, b, u) < 0;
      if (t < 0) return !(side(s, b, u) >= 0 && side(s, a, u) <= 0);
      return side(s, a, u) > 0;  // a straight corner
    };
    const auto inReversedCone = [&](std::size_t x) {
      return side(s, x, nr) <= 0 && side(s, x, nl) >= 0 && s.along(x, nr) > 0;
    };
    if (strictlyInside(nl) || strictlyInside(nr) || (inReversedCone(a) && inReversedCone(b)))
      g.arc(node, g.vertex(s.target(h)));
  }
}

void Builder::classifyEdge(const Subdivision& s, std::size_t e, CellGraph& g) const {
  const auto node = g.edge(e);
  if (const auto stop = regionStop(s, 'e', e)) {
    g.arc(node, *stop ? g.good() : g.bad());
    return;
  }
  if (inZoneHazard(s, 'e', e)) {
    g.arc(node, g.bad());
    return;
  }
  if (term_.on == StopOn::kCrossing && (hasLabel(s, e, kWatched) || hasLabel(s, e, kGoal))) {
    g.arc(node, goal_edge_cache_[e] ? g.good() : g.bad());
    return;
  }
  if (const auto hf = freeSide(s, e)) {
    if (boundsEdge(s, e)) {
      g.arc(node, g.bad());
      return;
    }
    const bool goal = goal_edge_cache_[e] != 0;
    const Vec2 a = s.point(s.source(*hf)), b = s.point(s.target(*hf));
    if (term_.on == StopOn::kContact) {
      const Fires fires = contactFires(b - a);
      if (fires != Fires::kNever) g.arc(node, goal ? g.good() : g.bad());
      if (fires == Fires::kCertain) return;
    }
    const EdgeModes m = edgeModes((b - a).normalized(), motion_);
    if (m.can_stick) g.arc(node, term_.on == StopOn::kStick && goal ? g.good() : g.bad());
    if (m.slides_forward) g.arc(node, g.vertex(s.target(*hf)));
    if (m.slides_backward) g.arc(node, g.vertex(s.source(*hf)));
    if (m.can_leave) g.arc(node, g.face(s.face(*hf)));
    return;
  }
  // A passable curve in free space (a ray, a marker, an unwatched region boundary).
  for (const std::size_t h : {2 * e, 2 * e + 1}) {
    if (side(s, h, cone_.left) > 0 || side(s, h, cone_.right) > 0) g.arc(node, g.face(s.face(h)));
    const bool along = side(s, h, cone_.right) <= 0 && side(s, h, cone_.left) >= 0 &&
                       (s.along(h, cone_.left) > 0 || s.along(h, cone_.right) > 0);
    if (along) g.arc(node, g.vertex(s.target(h)));
  }
}

void Builder::classifyVertex(const Subdivision& s, std::size_t v, CellGraph& g) const {
  const auto node = g.vertex(v);
  if (const auto stop = regionStop(s, 'v', v)) {
    g.arc(node, *stop ? g.good() : g.bad());
    return;
  }
  if (inZoneHazard(s, 'v', v)) {
    g.arc(node, g.bad());
    return;
  }
  const Vec2 p = s.point(v);
  if (onBoundsBox(p)) {
    g.arc(node, g.bad());
    return;
  }
  const auto out = s.outgoing(v);
  bool on_watched = false, on_goal = false, on_contact = false;
  bool fires_all = true, fires_any = false;  // kContact: over the incident contact edges
  std::size_t contact_edges = 0, goal_edges = 0;
  for (const std::uint32_t h : out) {
    const std::size_t e = h / 2;
    if (term_.on == StopOn::kCrossing) {
      on_watched = on_watched || hasLabel(s, e, kWatched) || hasLabel(s, e, kGoal);
      on_goal = on_goal || goal_edge_cache_[e] != 0;
    }
    if (const auto hf = freeSide(s, e); hf && !boundsEdge(s, e)) {
      on_contact = true;
      ++contact_edges;
      if (term_.on != StopOn::kCrossing && goal_edge_cache_[e] != 0) ++goal_edges;
      if (term_.on == StopOn::kContact) {
        const Fires f = contactFires(s.point(s.target(*hf)) - s.point(s.source(*hf)));
        fires_all = fires_all && f == Fires::kCertain;
        fires_any = fires_any || f != Fires::kNever;
      }
    }
  }
  // On the boundary: in G when it is a goal point, between two goal edges, or (closed goal
  // segments) at the end of one.
  if (term_.on != StopOn::kCrossing && on_contact)
    on_goal = goalPoint(p) || (goal_.closed ? goal_edges > 0 : goal_edges >= 2 && goal_edges == contact_edges);
  if (term_.on == StopOn::kCrossing && on_watched) {
    g.arc(node, on_goal ? g.good() : g.bad());
    return;
  }
  if (term_.on == StopOn::kContact && on_contact) {
    if (fires_any) g.arc(node, on_goal ? g.good() : g.bad());
    if (fires_all) return;
  }
  const std::uint32_t stick_sink = term_.on == StopOn::kStick && on_goal ? g.good() : g.bad();
  if (out.empty()) {
    g.arc(node, stick_sink);
    return;
  }
  sweepVertex(s, v, stick_sink, g);
}

// The star of vertex v: its outgoing half-edges, their directions and angles, which sectors
// between them are free (sector i runs counter-clockwise from out[i] to out[i+1], face of
// out[i]), and the obstacle wedges (maximal runs of non-free sectors, from out[from] to
// out[to]).
struct VertexStar {
  struct Wedge {
    std::size_t from, to;  // indices into out
    double start, width;
  };
  std::vector<std::uint32_t> out;
  std::vector<Vec2> dir;
  std::vector<double> ang;
  std::vector<char> free_sector;
  std::vector<Wedge> wedges;
  bool any_free = false;
};

VertexStar Builder::vertexStar(const Subdivision& s, std::size_t v) const {
  VertexStar st;
  const Vec2 p = s.point(v);
  const auto out = s.outgoing(v);
  st.out.assign(out.begin(), out.end());
  const std::size_t k = st.out.size();
  st.free_sector.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t f = s.face(st.out[i]);
    st.free_sector[i] = s.faceInRegion(f, kFree) && !s.faceUnbounded(f);
    st.any_free = st.any_free || st.free_sector[i];
  }
  if (!st.any_free) return st;
  st.dir.resize(k);
  st.ang.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    st.dir[i] = (s.point(s.target(st.out[i])) - p).normalized();
    st.ang[i] = angleOf(st.dir[i]);
  }
  for (std::size_t i = 0; i < k; ++i) {
    if (st.free_sector[i] || !st.free_sector[(i + k - 1) % k]) continue;  // run starts at i
    std::size_t j = i;
    while (!st.free_sector[j]) j = (j + 1) % k;
    st.wedges.push_back({i, j, st.ang[i], ccwAngle(st.ang[i], st.ang[j])});
  }
  return st;
}

// The directions of the cone (angles relative to v̂*) to probe at a vertex: its extremes
// and every direction inside it at which an outcome can change, with the midpoints between
// them; outcomes are constant between consecutive candidates.
std::vector<double> Builder::vertexProbes(const VertexStar& st) const {
  const double mu = motion_.friction;
  const double phi = std::atan(mu);
  const Vec2 c = cone_.centre;
  const double theta = motion_.cone_half_angle;
  std::vector<double> cand{-theta, theta};
  const auto addDir = [&](const Vec2& w) {
    if (w.norm() == 0.0) return;
    const Vec2 u = w.normalized();
    const double r = std::atan2(cross2(c, u), c.dot(u));
    if (std::abs(r) <= theta) cand.push_back(r);
  };
  for (const Vec2& d : st.dir) addDir(d);
  for (const VertexStar::Wedge& w : st.wedges) {
    const Vec2 tA = -st.dir[w.from], tB = st.dir[w.to];
    const Vec2 nA = rotateCcw90(tA), nB = rotateCcw90(tB);
    // ... and where the two slides are equally fast (the damper's choice changes there).
    const Vec2 tie = tA + tB + mu * (nB - nA);
    for (const Vec2& x : {tA, tB, nA, nB, Vec2(tB + mu * nB), Vec2(-tA + mu * nA), tie}) {
      addDir(rotateCcw90(x));
      addDir(-rotateCcw90(x));
    }
    for (const Vec2& n : {nA, nB})
      for (const double sgn : {-1.0, 1.0}) addDir(-rotated(n, sgn * phi));
  }
  std::sort(cand.begin(), cand.end());
  std::vector<double> probes;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    probes.push_back(cand[i]);
    if (i + 1 < cand.size()) probes.push_back(0.5 * (cand[i] + cand[i + 1]));
  }
  return probes;
}

// The directions of the cone at vertex v: which faces, edges and slides a motion from v can
// enter, and whether it can stick (to `stick_sink`).
void Builder::sweepVertex(const Subdivision& s, std::size_t v, std::uint32_t stick_sink,
                          CellGraph& g) const {
  const VertexStar st = vertexStar(s, v);
  if (!st.any_free) return;  // not a free vertex
  const auto node = g.vertex(v);
  const std::size_t k = st.out.size();
  const double mu = motion_.friction;
  const double sl = kAngleSlack;
  if (st.wedges.empty()) {
    // Every sector free (a vertex off the C-obstacles, such as two rays' crossing): a motion
    // enters each sector and runs along each edge that the cone meets, as the probes below
    // would find (the cone's extremes and every direction of the star inside it are probes).
    const double lo = angleOf(cone_.centre) - motion_.cone_half_angle;
    const double width = 2.0 * motion_.cone_half_angle;
    for (std::size_t i = 0; i < k; ++i) {
      const double w = k == 1 ? 2.0 * kPi : ccwAngle(st.ang[i], st.ang[(i + 1) % k]);
      const bool edge_in_cone = inArc(st.ang[i], lo, width, sl);
      if (edge_in_cone || inArc(lo, st.ang[i], w, sl)) g.arc(node, g.face(s.face(st.out[i])));
      if (edge_in_cone && s.edgeInRegion(st.out[i] / 2, kFree)) g.arc(node, g.edge(st.out[i] / 2));
    }
    return;
  }
  for (const double r : vertexProbes(st)) {
    const Vec2 d = rotated(cone_.centre, r);
    const double a = angleOf(d);
    bool strictly_free = false;
    for (std::size_t i = 0; i < k; ++i) {
      const double width = ccwAngle(st.ang[i], st.ang[(i + 1) % k]);
      const double w = k == 1 ? 2.0 * kPi : width;
      if (st.free_sector[i] && inArc(a, st.ang[i], w, sl)) g.arc(node, g.face(s.face(st.out[i])));
      if (st.free_sector[i] && inArc(a, st.ang[i], w, -sl)) strictly_free = true;
      const double off = std::abs(std::remainder(a - st.ang[i], 2.0 * kPi));
      if (off <= sl && s.edgeInRegion(st.out[i] / 2, kFree)) g.arc(node, g.edge(st.out[i] / 2));
    }
    for (const VertexStar::Wedge& w : st.wedges) {
      if (!inArc(a, w.start, w.width, sl)) continue;
      const Vec2 tA = -st.dir[w.from], tB = st.dir[w.to];
      const Vec2 nA = rotateCcw90(tA), nB = rotateCcw90(tB);
      const double dnA = d.dot(nA), dtA = d.dot(tA), dnB = d.dot(nB), dtB = d.dot(tB);
      const double e = 1e-9;
      // Sliding away from v along B (+tB) or back along A (−tA). When both are feasible the
      // generalized damper takes the faster one (the smaller velocity correction), as the
      // model world does; both count within the slack of a tie.
      const bool okB = dnB <= e && dtB > mu * std::max(0.0, -dnB) - e;
      const bool okA = dnA <= e && -dtA > mu * std::max(0.0, -dnA) - e;
      const double speedB = dtB - mu * std::max(0.0, -dnB), speedA = -dtA - mu * std::max(0.0, -dnA);
      if (okB && (!okA || speedB >= speedA - e)) g.arc(node, g.edge(st.out[w.to] / 2));
      if (okA && (!okB || speedA >= speedB - e)) g.arc(node, g.edge(st.out[w.from] / 2));
      // It sticks only when no slide is feasible under friction and it cannot leave, as at
      // any other contact (past a convex corner it leaves or slides on).
      const bool slides_strictly = (dnB <= 0.0 && dtB > mu * (-dnB) + e) ||
                                   (dnA <= 0.0 && -dtA > mu * (-dnA) + e) || strictly_free;
      if (!slides_strictly) g.arc(node, stick_sink);
    }
  }
}

bool Builder::contactVertex(const Subdivision& s, std::size_t v) const {
  if (onBoundsBox(s.point(v))) return false;
  for (const std::uint32_t h : s.outgoing(v))
    if (freeSide(s, h / 2) && !boundsEdge(s, h / 2)) return true;
  return false;
}

bool Builder::goalPoint(const Vec2& p) const {
  for (const Vec2& q : goal_.points)
    if ((p - q).norm() <= tol_) return true;
  return false;
}

bool Builder::vertexInGoal(const Subdivision& s, std::size_t v) const {
  const Vec2 p = s.point(v);
  if (goalPoint(p)) return true;
  std::size_t contact_edges = 0, goal_edges = 0;
  for (const std::uint32_t h : s.outgoing(v))
    if (freeSide(s, h / 2) && !boundsEdge(s, h / 2)) {
      ++contact_edges;
      goal_edges += goal_edge_cache_[h / 2] != 0;
    }
  return goal_.closed ? goal_edges > 0 : goal_edges >= 2 && goal_edges == contact_edges;
}

void Builder::releaseArcs(const Subdivision& s, CellGraph& g) const {
  std::vector<char> contact(g.size(), 0), in_goal(g.size(), 0);
  for (std::size_t e = 0; e < s.edgeCount(); ++e)
    if (freeSide(s, e) && !boundsEdge(s, e)) {
      contact[g.edge(e)] = 1;
      in_goal[g.edge(e)] = goal_edge_cache_[e];
    }
  for (std::size_t v = 0; v < s.vertexCount(); ++v)
    if (contactVertex(s, v)) {
      contact[g.vertex(v)] = 1;
      in_goal[g.vertex(v)] = vertexInGoal(s, v);
    }
  // Faces, passable edges and free vertices are off contact.
  for (auto& [from, to] : g.arcs)
    if (to < g.good() && contact[from] && !contact[to]) to = in_goal[from] ? g.good() : g.bad();
}

void Builder::classify(const Subdivision& s, CellGraph& g) const {
  g.faces = s.faceCount();
  g.edges = s.edgeCount();
  g.vertices = s.vertexCount();
  for (std::size_t f = 0; f < s.faceCount(); ++f)
    if (s.faceInRegion(f, kFree) && !s.faceUnbounded(f)) classifyFace(s, f, g);
  for (std::size_t e = 0; e < s.edgeCount(); ++e)
    if (s.edgeInRegion(e, kFree)) classifyEdge(s, e, g);
  for (std::size_t v = 0; v < s.vertexCount(); ++v)
    if (s.vertexInRegion(v, kFree)) classifyVertex(s, v, g);
}

// The free-space boundary pieces with their modes and whether they succeed, and the good
// contact vertices.
void Builder::boundaryCells(const Subdivision& full, const CellGraph& graph,
                            const std::vector<char>& to_bad, Backprojection& out) const {
  for (std::size_t e = 0; e < full.edgeCount(); ++e) {
    const auto hf = freeSide(full, e);
    if (!hf || boundsEdge(full, e)) continue;
    BoundaryPiece piece;
    piece.segment = Segment{full.point(full.source(*hf)), full.point(full.target(*hf))};
    piece.modes = edgeModes((piece.segment.b - piece.segment.a).normalized(), motion_);
    piece.mode = summarize(piece.modes);
    piece.goal = goal_edge_cache_[e] != 0;
    piece.good = !to_bad[graph.edge(e)];
    out.boundary.push_back(piece);
  }
  for (std::size_t v = 0; v < full.vertexCount(); ++v)
    if (full.vertexInRegion(v, kFree) && contactVertex(full, v) && !to_bad[graph.vertex(v)])
      out.good_vertices.push_back(full.point(v));
  // In an order of their own, not the arrangement's numbering (which depends on how it
  // was built).
  std::sort(out.boundary.begin(), out.boundary.end(), [&](const BoundaryPiece& p, const BoundaryPiece& q) {
    if (p.segment.a != q.segment.a) return lexLess(p.segment.a, q.segment.a);
    return lexLess(p.segment.b, q.segment.b);
  });
  std::sort(out.good_vertices.begin(), out.good_vertices.end(), lexLess);
}

// The cut of the axis-aligned square of half-side h about c.
void squareCut(const Vec2& c, double h, std::vector<Polygon>& cuts) {
  cuts.push_back(Polygon::rectangle(Box(c - Vec2(h, h), c + Vec2(h, h))));
}

// The cut along a bad segment [a, b] on the closure: the band of half-width m, tapered to a
// point at a good end (the taper's half-angle is about 1e-3 rad) so that a good corner stays
// in the set, reached through the set's wedge there; a square around a short segment.
void bandCut(const Vec2& a, const Vec2& b, bool good_a, bool good_b, double m,
             std::vector<Polygon>& cuts) {
  const double len = (b - a).norm();
  if (len <= 4.0 * m) {
    squareCut(0.5 * (a + b), m + len, cuts);
    return;
  }
  const Vec2 u = (b - a) / len, n = rotateCcw90(u) * m;
  // Tapers over at most 0.4 of the edge each, so the two middle corners stay apart.
  const double taper = std::min(0.4 * len, 1e3 * m);
  // A bad end is passed by m, so that the band also covers the disc of radius m around it.
  const Vec2 a0 = a - m * u, b0 = b + m * u;
  std::vector<Vec2> ring;
  // Counter-clockwise: along −n from a to b, back along +n.
  if (good_a) ring.push_back(a);
  else ring.push_back(a0 - n);
  if (good_a) ring.push_back(a + taper * u - n);
  if (good_b) ring.push_back(b - taper * u - n);
  ring.push_back(good_b ? b : Vec2(b0 - n));
  if (!good_b) ring.push_back(b0 + n);
  if (good_b) ring.push_back(b - taper * u + n);
  if (good_a) ring.push_back(a + taper * u + n);
  else ring.push_back(a0 + n);
  cuts.push_back(Polygon::anyOrientation(std::move(ring), "closure cut"));
}

// The union of the good faces, minus the points near the bad edges and vertices of its
// closure (the bounds, watched pieces outside G, contact pieces and corners from which some
// motion fails, bad edges between two good faces): a closed set every point of which
// succeeds. A straight run of bad edges, through bad vertices where no other bad edge of the
// closure meets them (the rays and region edges split an obstacle's side into many), is
// covered by one band (bandCut) of half-width m = options_.closure_margin, which covers the
// disc of radius m around each of those vertices and, passing them by m, around its bad
// ends; a bad vertex on no bad edge of the closure by the square of half-side m. One band
// instead of a band per edge and a square per vertex makes the cuts' union and difference
// cheaper (they took about a fifth of fig3's force-only planning).
std::vector<Polygon> Builder::closureCuts(const Subdivision& full, const CellGraph& graph,
                                         const std::vector<char>& to_bad,
                                         const std::vector<char>& strong) const {
  const double m = options_.closure_margin;
  std::vector<Polygon> cuts;
  const auto onClosure = [&](std::size_t v) {
    const auto out = full.outgoing(v);
    return std::any_of(out.begin(), out.end(), [&](std::uint32_t h) { return strong[full.face(h)] != 0; });
  };
  const auto bad = [&](std::size_t v) { return to_bad[graph.vertex(v)] != 0; };
  // The bad edges on the closure (cut edges) and how many meet at each vertex: a bad vertex
  // where exactly two of them meet in one straight line lies inside the band of the run
  // they make.
  const auto cutEdge = [&](std::size_t e) {
    return (strong[full.face(2 * e)] || strong[full.face(2 * e + 1)]) && to_bad[graph.edge(e)];
  };
  constexpr std::uint32_t kNone = ~0u;
  std::vector<std::uint32_t> cut_edges;
  std::vector<int> at(full.vertexCount(), 0);
  for (std::size_t e = 0; e < full.edgeCount(); ++e) {
    if (!cutEdge(e)) continue;
    cut_edges.push_back(static_cast<std::uint32_t>(e));
    ++at[full.source(2 * e)];
    ++at[full.target(2 * e)];
  }
  // link[e][k]: the cut edge that continues e straight on through its end k (0: source).
  std::vector<std::array<std::uint32_t, 2>> link(full.edgeCount(), {kNone, kNone});
  for (const std::uint32_t e : cut_edges)
    for (int k = 0; k < 2; ++k) {
      const std::size_t v = k ? full.target(2 * e) : full.source(2 * e);
      if (at[v] != 2 || !bad(v)) continue;
      const std::size_t arriving = k ? 2 * e : 2 * e + 1;
      for (const std::uint32_t h : full.outgoing(v))
        if (h / 2 != e && cutEdge(h / 2) && full.turn(arriving, h) == 0) link[e][k] = h / 2;
    }
  std::vector<char> done(full.edgeCount(), 0);
  for (const std::uint32_t e : cut_edges) {
    if (done[e] || (link[e][0] != kNone && link[e][1] != kNone)) continue;  // not a run's end
    // Walk the run from e's free end.
    std::size_t from = link[e][0] == kNone ? full.source(2 * e) : full.target(2 * e);
    const std::size_t start = from;
    for (std::uint32_t cur = e; cur != kNone;) {
      done[cur] = 1;
      const int k = full.source(2 * cur) == from ? 1 : 0;  // the end we leave by
      from = k ? full.target(2 * cur) : full.source(2 * cur);
      cur = link[cur][k];
    }
    bandCut(full.point(start), full.point(from), !bad(start), !bad(from), m, cuts);
  }
  // A bad vertex on a cut edge is covered by that edge's band.
  for (std::size_t v = 0; v < full.vertexCount(); ++v)
    if (bad(v) && at[v] == 0 && onClosure(v)) squareCut(full.point(v), m, cuts);
  return cuts;
}

void Builder::prepare(BackprojectionSetup::Impl& setup) {
  validateGoal();
  std::vector<PolygonSet> regions{cspace_.free()};
  if (term_.on == StopOn::kRegion) {
    setup.watched_region = regions.size();
    regions.push_back(term_.region.unionWith(goal_.region));
    setup.goal_region = regions.size();
    regions.push_back(goal_.region);
  }
  for (const EarlyFiringZone& z : options_.early_firing) {
    setup.zones.emplace_back(regions.size(), regions.size() + 1);
    regions.push_back(z.zone);
    regions.push_back(z.allowed);
  }
  if (regions.size() > 32) throw InputError("backprojection: at most 15 early-firing zones");
  setup.base = underDeadline([&] {
    return Subdivision(regions, baseSegments(),
                       options_.reference_arrangement ? SubdivisionMode::kReference
                                                      : SubdivisionMode::kFiltered,
                       options_.deadline);
  });
  checkDeadline();
}

Backprojection Builder::run(const BackprojectionSetup::Impl& setup) {
  const auto t0 = std::chrono::steady_clock::now();
  cone_ = coneDirections(motion_);  // validates the motion
  watched_region_ = setup.watched_region;
  goal_region_ = setup.goal_region;
  zones_ = setup.zones;
  const Subdivision& base = *setup.base;
  const std::vector<VertexRay> ray_list = rays(base);
  checkDeadline();
  const Subdivision full =
      underDeadline([&] { return base.withRays(ray_list, options_.deadline); });
  checkDeadline();

  goal_edge_cache_.assign(full.edgeCount(), 0);
  if (onBoundaryGoal())
    for (std::size_t e = 0; e < full.edgeCount(); ++e)
      if (freeSide(full, e) && !boundsEdge(full, e)) goal_edge_cache_[e] = goalContactEdge(full, e);
  if (term_.on == StopOn::kCrossing)
    for (std::size_t e = 0; e < full.edgeCount(); ++e)
      goal_edge_cache_[e] = hasLabel(full, e, kGoal) ||
                            (hasLabel(full, e, kWatched) && goalContactEdge(full, e));

  CellGraph graph;
  classify(full, graph);
  checkDeadline();
  if (term_.on == StopOn::kRelease) releaseArcs(full, graph);
  const std::vector<char> to_bad = graph.reaching(graph.bad());

  Backprojection out;
  std::vector<char> strong(full.faceCount(), 0);
  std::size_t free_faces = 0;
  for (std::size_t f = 0; f < full.faceCount(); ++f) {
    if (!full.faceInRegion(f, kFree) || full.faceUnbounded(f)) continue;
    ++free_faces;
    strong[f] = !to_bad[graph.face(f)];
  }
  out.strong = full.unionOfFaces(strong);
  if (options_.closure_margin > 0.0 && !out.strong.empty()) {
    out.closure_cuts = closureCuts(full, graph, to_bad, strong);
    if (!options_.defer_closure_cut) {
      out.strong = withoutClosureCuts(out.strong, out.closure_cuts);
      out.closure_cuts.clear();
    }
  }
  if (options_.weak) {
    const std::vector<char> to_good = graph.reaching(graph.good());
    std::vector<char> weak(full.faceCount(), 0);
    for (std::size_t f = 0; f < full.faceCount(); ++f)
      if (full.faceInRegion(f, kFree) && !full.faceUnbounded(f)) weak[f] = to_good[graph.face(f)];
    out.weak = full.unionOfFaces(weak);
  }
  boundaryCells(full, graph, to_bad, out);
  out.stats.rays = ray_list.size();
  out.stats.faces = free_faces;
  out.stats.edges = full.edgeCount();
  out.stats.vertices = full.vertexCount();
  out.stats.rays_inserted = full.raysInserted();
  out.stats.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

BackprojectionSetup::BackprojectionSetup(const CSpace& cspace, const Termination& termination,
                                         const Goal& goal, const BackprojectionOptions& options) {
  auto impl = std::make_shared<Impl>();
  impl->cspace = &cspace;
  impl->term = termination;
  impl->goal = goal;
  impl->options = options;
  Builder(cspace, MotionModel{}, impl->term, impl->goal, impl->options).prepare(*impl);
  impl_ = std::move(impl);
}

Backprojection BackprojectionSetup::backproject(const MotionModel& motion) const {
  return Builder(*impl_->cspace, motion, impl_->term, impl_->goal, impl_->options).run(*impl_);
}

PolygonSet withoutClosureCuts(const PolygonSet& closure, std::span<const Polygon> cuts) {
  if (cuts.empty() || closure.empty()) return closure;
  return closure.difference(PolygonSet::unionOf(cuts));
}

Backprojection backproject(const CSpace& cspace, const MotionModel& motion,
                           const Termination& termination, const Goal& goal,
                           const BackprojectionOptions& options) {
  coneDirections(motion);  // the motion is checked first
  return BackprojectionSetup(cspace, termination, goal, options).backproject(motion);
}

}  // namespace viscon
