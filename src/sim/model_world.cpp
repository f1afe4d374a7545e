#include "viscon/sim/model_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"
#include "watch_geometry.h"

namespace viscon {

namespace {

std::vector<Segment> segmentsOf(const std::vector<BoundaryEdge>& edges) {
  std::vector<Segment> out;
  out.reserve(edges.size());
  for (const BoundaryEdge& e : edges) out.push_back({e.a, e.b});
  return out;
}

// Clockwise angle in (0, 2π] from direction u to direction w.
double clockwiseAngle(const Vec2& u, const Vec2& w) {
  double a = std::atan2(cross2(w, u), w.dot(u));
  if (a <= 0.0) a += 2.0 * std::numbers::pi;
  return a;
}

// Is direction u in the closed free wedge between edge A (ending at the vertex) and B
// (starting there), up to a small angular slack? Used only to pick a wedge at a pinch vertex.
bool inWedge(const BoundaryEdge& A, const BoundaryEdge& B, int turn, const Vec2& u) {
  constexpr double kSlack = -1e-12;
  const double a = u.dot(A.normal), b = u.dot(B.normal);
  return turn < 0 ? (a >= kSlack || b >= kSlack) : (a >= kSlack && b >= kSlack);
}

}  // namespace

ModelWorld::ModelWorld(const CSpace& cspace)
    : bounds_(cspace.bounds()),
      edges_(cspace.boundaryEdges()),
      shooter_(segmentsOf(edges_)),
      diagonal_((bounds_.hi() - bounds_.lo()).norm()),
      tolerance_(1e-9 * diagonal_) {
  const std::size_t n = edges_.size();
  length_.resize(n);
  next_.assign(n, -1);
  prev_.assign(n, -1);
  turn_.assign(n, 0);
  pinch_.assign(n, 0);
  // Outgoing edges sorted by start point, to find the successors of every edge.
  std::vector<int> by_start(n);
  for (std::size_t i = 0; i < n; ++i) {
    by_start[i] = static_cast<int>(i);
    length_[i] = (edges_[i].b - edges_[i].a).norm();
  }
  std::sort(by_start.begin(), by_start.end(),
            [&](int i, int j) { return lexLess(edges_[i].a, edges_[j].a); });
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = edges_[i].b;
    auto it = std::lower_bound(by_start.begin(), by_start.end(), v,
                               [&](int j, const Vec2& p) { return lexLess(edges_[j].a, p); });
    // The successor bounds the same free wedge: the first outgoing edge met turning
    // clockwise from the reversed incoming direction (several only at a pinch vertex).
    double best = 10.0;
    int count = 0;
    for (; it != by_start.end() && edges_[*it].a == v; ++it, ++count) {
      const double angle = clockwiseAngle(-edges_[i].tangent, edges_[*it].tangent);
      if (angle < best) {
        best = angle;
        next_[i] = *it;
      }
    }
    VISCON_CHECK(next_[i] >= 0, "free-space boundary edge without a successor");
    pinch_[i] = count > 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const BoundaryEdge& B = edges_[static_cast<std::size_t>(next_[i])];
    prev_[static_cast<std::size_t>(next_[i])] = static_cast<int>(i);
    turn_[i] = static_cast<int>(orientation(edges_[i].a, edges_[i].b, B.b));
  }
}

Containment ModelWorld::locate(const Vec2& q) const {
  int winding = 0;
  for (const BoundaryEdge& e : edges_) {
    const Orientation o = orientation(e.a, e.b, q);
    if (o == Orientation::kCollinear && onSegment(e.a, e.b, q)) return Containment::kBoundary;
    if (e.a.y() <= q.y()) {
      if (e.b.y() > q.y() && o == Orientation::kCounterClockwise) ++winding;
    } else if (e.b.y() <= q.y() && o == Orientation::kClockwise) {
      --winding;
    }
  }
  return winding != 0 ? Containment::kInside : Containment::kOutside;
}

Contact ModelWorld::contactAt(const Vec2& q) const {
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const int e = static_cast<int>(i);
    if (q == edges_[i].b) return {e, next_[i]};
    if (q == edges_[i].a) return {prev_[i], e};
    if (onSegment(edges_[i].a, edges_[i].b, q)) return {e, -1};
  }
  return {};
}

bool ModelWorld::touchesBounds(const Contact& c) const {
  if (c.free()) return false;
  return edges_[static_cast<std::size_t>(c.edge)].kind == BoundaryEdge::kBounds ||
         (c.atVertex() && edges_[static_cast<std::size_t>(c.next)].kind == BoundaryEdge::kBounds);
}

Vec2 ModelWorld::inwardNormal(const Contact& c) const {
  if (c.edge < 0) return Vec2::Zero();
  Vec2 inward = -edges_[static_cast<std::size_t>(c.edge)].normal;
  if (c.next >= 0) {
    const Vec2 both = inward - edges_[static_cast<std::size_t>(c.next)].normal;
    if (both.norm() > 1e-9) inward = both.normalized();
  }
  return inward;
}

bool ModelWorld::touchesObstacle(const Contact& c) const {
  if (c.free()) return false;
  return edges_[static_cast<std::size_t>(c.edge)].kind == BoundaryEdge::kObstacle ||
         (c.atVertex() && edges_[static_cast<std::size_t>(c.next)].kind == BoundaryEdge::kObstacle);
}

std::optional<ModelWorld::Hit> ModelWorld::shoot(const Vec2& q, const Vec2& d,
                                                 const Contact& leaving) const {
  std::optional<RayHit> hit = shooter_.shoot(q, d);
  double skipped = 0.0;
  if (!leaving.free() && !leaving.atVertex()) {
    // A point on an edge interior is rounded, so a ray leaving the edge may re-cross the
    // edge's own line at a tiny t. A ray crosses a line once, so any hit of that edge is
    // that spurious crossing: shoot again from just past it (the path itself is unchanged).
    for (int k = 0; k < 16 && hit && static_cast<int>(hit->segment) == leaving.edge; ++k) {
      skipped += hit->t + std::max(hit->t, 1e-13 * diagonal_);
      hit = shooter_.shoot(q + skipped * d, d);
    }
  }
  if (!hit) return std::nullopt;
  const int e = static_cast<int>(hit->segment);
  const BoundaryEdge& E = edges_[hit->segment];
  Hit out;
  out.t = skipped + hit->t;
  // Exactly through an end point (exact side tests); both only when the ray runs along the
  // edge's line, and then it meets the nearer end point first.
  const bool at_a = sideOfLine(q, d, E.a) == 0, at_b = sideOfLine(q, d, E.b) == 0;
  std::optional<Vec2> vertex;
  if (at_a && at_b)
    vertex = (E.a - q).squaredNorm() <= (E.b - q).squaredNorm() ? E.a : E.b;
  else if (at_a)
    vertex = E.a;
  else if (at_b)
    vertex = E.b;
  double along = 0.0;
  if (!vertex) {
    along = (hit->point - E.a).dot(E.tangent);
    if (along <= 0.0) vertex = E.a;
    const double len = length_[hit->segment];
    if (along >= len) vertex = E.b;
  }
  if (!vertex) {
    out.contact = {e, -1};
    out.point = E.a + along * E.tangent;
    out.along = along;
    return out;
  }
  out.point = *vertex;
  int A = *vertex == E.b ? e : prev_[hit->segment];
  // At a pinch vertex the ray arrives in one of several free wedges: the one that holds the
  // direction back along the ray.
  if (pinch_[static_cast<std::size_t>(A)]) {
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (edges_[i].b != *vertex) continue;
      if (inWedge(edges_[i], edges_[static_cast<std::size_t>(next_[i])], turn_[i], -d)) {
        A = static_cast<int>(i);
        break;
      }
    }
  }
  out.contact = {A, next_[static_cast<std::size_t>(A)]};
  return out;
}

ContactResponse ModelWorld::respond(const Contact& where, const Vec2& d, double mu) const {
  ContactResponse out;
  if (where.free()) return out;
  const BoundaryEdge& A = edges_[static_cast<std::size_t>(where.edge)];
  if (!where.atVertex()) {
    const double dn = d.dot(A.normal), dt = d.dot(A.tangent);
    if (dn >= 0.0) return out;
    if (std::abs(dt) <= mu * -dn) return {ContactResponse::kStick, -1, 0, 0.0};
    return {ContactResponse::kSlide, where.edge, dt > 0.0 ? 1 : -1, std::abs(dt) + mu * dn};
  }
  const BoundaryEdge& B = edges_[static_cast<std::size_t>(where.next)];
  const int turn = turn_[static_cast<std::size_t>(where.edge)];
  const double dnA = d.dot(A.normal), dnB = d.dot(B.normal);
  const bool free = turn < 0 ? (dnA >= 0.0 || dnB >= 0.0) : (dnA >= 0.0 && dnB >= 0.0);
  if (free) return out;
  // Slides that separate from the other edge: back along A, or forward along B.
  const double speedA = dnA < 0.0 ? -d.dot(A.tangent) + mu * dnA : 0.0;
  const double speedB = dnB < 0.0 ? d.dot(B.tangent) + mu * dnB : 0.0;
  if (speedB > 0.0 && speedB >= speedA) return {ContactResponse::kSlide, where.next, 1, speedB};
  if (speedA > 0.0) return {ContactResponse::kSlide, where.edge, -1, speedA};
  return {ContactResponse::kStick, -1, 0, 0.0};
}

}  // namespace viscon
