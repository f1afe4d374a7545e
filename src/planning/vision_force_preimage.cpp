// Goal-driven vision + force (paper §5): the contact pieces from which the law converges
// on the goal, and the Fig. 4 preimage comparison.
#include "viscon/planning/vision_force_preimage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner_internal.h"
#include "viscon/common/error.h"
#include "viscon/planning/backprojection.h"

namespace viscon {

using planning_detail::candidateDirections;

namespace {

// Total length of segments, overlapping collinear pieces counted once.
double unionLength(const std::vector<Segment>& segs) {
  struct Piece {
    Vec2 n;
    double offset, lo, hi;
  };
  std::vector<Piece> pieces;
  for (const Segment& s : segs) {
    Vec2 t = (s.b - s.a).normalized();
    if (t.x() < 0 || (t.x() == 0 && t.y() < 0)) t = -t;
    const Vec2 n = rotateCcw90(t);
    double lo = s.a.dot(t), hi = s.b.dot(t);
    if (lo > hi) std::swap(lo, hi);
    pieces.push_back({n, s.a.dot(n), lo, hi});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    if (std::abs(a.n.x() - b.n.x()) > 1e-9) return a.n.x() < b.n.x();
    if (std::abs(a.n.y() - b.n.y()) > 1e-9) return a.n.y() < b.n.y();
    if (std::abs(a.offset - b.offset) > 1e-9) return a.offset < b.offset;
    return a.lo < b.lo;
  });
  double total = 0.0;
  for (std::size_t i = 0; i < pieces.size();) {
    std::size_t j = i;
    double lo = pieces[i].lo, hi = pieces[i].hi;
    while (++j < pieces.size() && (pieces[j].n - pieces[i].n).norm() <= 1e-9 &&
           std::abs(pieces[j].offset - pieces[i].offset) <= 1e-9) {
      if (pieces[j].lo > hi) {
        total += hi - lo;
        lo = pieces[j].lo;
      }
      hi = std::max(hi, pieces[j].hi);
    }
    total += hi - lo;
    i = j;
  }
  return total;
}

// On [near, far] with ok(near) and not ok(far): the point `margin` before the last point
// that is ok (bisection to 2⁻⁶⁰ of the piece). The cut is where P̂ leaves the view or the
// image distance stops growing; its own point may fail (with the image error the servo sees
// P̂ out of view), so the piece keeps the closure margin away from it.
template <class Ok>
Vec2 lastGood(const Vec2& near, const Vec2& far, const Ok& ok, double margin) {
  double lo = 0.0, hi = 1.0;  // ok at lo (near), not at hi
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ok(near + mid * (far - near)) ? lo : hi) = mid;
  }
  const double back = margin / (far - near).norm();
  return near + std::max(0.0, lo - back) * (far - near);
}

}  // namespace

std::vector<Segment> visionForceConvergence(const PlanningProblem& p) {
  if (p.goal_is_region || p.goal.segments.empty())
    throw InputError("vision + force preimage: the scene needs an edge goal");
  if (!p.camera) throw InputError("vision + force preimage: the scene has no camera");
  const Camera2D& cam = *p.camera;
  const Segment g = p.goal.segments.front();
  const auto image = [&](const Vec2& q) -> std::optional<double> {
    const Vec2 P = q + p.p_hat;
    if (!cam.inFieldOfView(P)) return std::nullopt;
    const auto pr = cam.project(P);
    if (pr.status != ProjectionStatus::kOk) return std::nullopt;
    return pr.image.xi;
  };
  const auto goal_image = image(0.5 * (g.a + g.b));
  if (!goal_image) throw InputError("vision + force preimage: the goal is not in the camera's view");
  const double gi = *goal_image;
  const Box& b = p.cspace.bounds();
  const double scale = (b.hi() - b.lo()).norm();
  const double tol = 1e-9 * scale;

  // The goal's boundary edge and its neighbours (free side on the left, chained a → b).
  const std::vector<BoundaryEdge>& edges = p.cspace.boundaryEdges();
  const auto onEdge = [&](const Vec2& q, const BoundaryEdge& e) {
    const Vec2 d = e.b - e.a;
    const double t = (q - e.a).dot(d) / d.squaredNorm();
    return t >= -1e-12 && t <= 1 + 1e-12 && (q - (e.a + t * d)).norm() <= tol;
  };
  std::size_t e0 = edges.size();
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].kind == BoundaryEdge::kObstacle && onEdge(g.a, edges[i]) && onEdge(g.b, edges[i])) e0 = i;
  if (e0 == edges.size()) throw InputError("vision + force preimage: the goal is not on a C-obstacle edge");
  const auto following = [&](std::size_t e, bool forward) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (i == e || edges[i].kind != BoundaryEdge::kObstacle) continue;
      if (forward ? (edges[i].a - edges[e].b).norm() <= tol : (edges[i].b - edges[e].a).norm() <= tol) return i;
    }
    return std::nullopt;
  };

  std::vector<Segment> converging{g};
  for (const bool forward : {true, false}) {
    // Walk away from the goal: each piece runs from `near` (toward G) to `far`.
    const Vec2 t0 = edges[e0].tangent;
    const bool g_forward = (g.b - g.a).dot(t0) > 0;
    Vec2 near = forward ? (g_forward ? g.b : g.a) : (g_forward ? g.a : g.b);
    std::size_t e = e0;
    double last = *image(near) - gi;
    for (int guard = 0; guard < 10000; ++guard) {
      const Vec2 far = forward ? edges[e].b : edges[e].a;
      // Keep the part of [near, far] in view with the image distance growing away from G.
      const auto ok = [&](const Vec2& q) {
        const auto x = image(q);
        if (!x) return false;
        const double d = *x - gi;
        return (d == 0.0 || last == 0.0 || (d > 0) == (last > 0)) && std::abs(d) >= std::abs(last) - 1e-15;
      };
      Vec2 end = far;
      bool cut = false;
      if (!ok(far)) {
        end = lastGood(near, far, ok, planning_detail::kClosureMargin * scale);
        cut = true;
      }
      if ((end - near).norm() > tol) converging.push_back(Segment{near, end});
      if (cut) break;
      last = *image(far) - gi;
      const auto next = following(e, forward);
      if (!next) break;
      // Across a concave corner only: free space on the left, a left turn walking forward.
      const Vec2 t_in = forward ? edges[e].tangent : Vec2(-edges[e].tangent);
      const Vec2 t_out = forward ? edges[*next].tangent : Vec2(-edges[*next].tangent);
      const double turn = cross2(t_in, t_out) * (forward ? 1.0 : -1.0);
      if (turn < -1e-12) break;  // convex: contact would be lost
      e = *next;
      near = far;
    }
  }

  return converging;
}

VisionForcePreimage visionForcePreimage(const PlanningProblem& p, const PlannerOptions& o) {
  const std::vector<Segment> converging = visionForceConvergence(p);
  const Box& b = p.cspace.bounds();
  const double tol = 1e-9 * (b.hi() - b.lo()).norm();
  // The compliant move: the direction with the largest sticking preimage.
  VisionForcePreimage out;
  double best = -1.0;
  Termination stick;
  stick.on = StopOn::kStick;
  BackprojectionOptions bo;
  bo.weak = false;
  // Every critical direction (no cap) besides the uniform ones.
  for (const Vec2& v : candidateDirections(p, p.goal.segments, o.uniform_directions,
                                           std::numeric_limits<std::size_t>::max())) {
    MotionModel mm = p.motion;
    mm.velocity = v;
    const Backprojection bp = backproject(p.cspace, mm, stick, p.goal, bo);
    const double area = bp.strong.area();
    if (area <= best) continue;
    best = area;
    out.velocity = mm.velocity;
    out.area_without = bp.strong;
    out.edges_without.clear();
    for (const BoundaryPiece& piece : bp.boundary)
      if (piece.good && (piece.segment.b - piece.segment.a).norm() > tol)
        out.edges_without.push_back(piece.segment);
  }
  out.edges_with = out.edges_without;
  out.edges_with.insert(out.edges_with.end(), converging.begin(), converging.end());
  out.length_without = unionLength(out.edges_without);
  out.length_with = unionLength(out.edges_with);
  // One guarded move with the same direction, ending in contact on a converging piece.
  Termination contact;
  contact.on = StopOn::kContact;
  Goal cg;
  cg.segments = converging;
  MotionModel mm = p.motion;
  mm.velocity = out.velocity;
  out.area_with = out.area_without.unionWith(backproject(p.cspace, mm, contact, cg, bo).strong);
  return out;
}

}  // namespace viscon
