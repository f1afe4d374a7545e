#include "viscon/geometry/cspace.h"

#include <algorithm>

namespace viscon {

namespace {

// Is the edge a → b on one side of the box (both end points on the same side, exactly)?
bool onBounds(const Box& box, const Vec2& a, const Vec2& b) {
  return (a.x() == box.lo().x() && b.x() == box.lo().x()) ||
         (a.x() == box.hi().x() && b.x() == box.hi().x()) ||
         (a.y() == box.lo().y() && b.y() == box.lo().y()) ||
         (a.y() == box.hi().y() && b.y() == box.hi().y());
}

void addRing(const std::vector<Vec2>& v, bool reverse, const Box& box,
             std::vector<BoundaryEdge>& out) {
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = reverse ? n - 1 - k : k;
    const std::size_t j = reverse ? (i + n - 1) % n : (i + 1) % n;
    BoundaryEdge e;
    e.a = v[i];
    e.b = v[j];
    e.tangent = (e.b - e.a).normalized();
    e.normal = rotateCcw90(e.tangent);
    e.kind = onBounds(box, e.a, e.b) ? BoundaryEdge::kBounds : BoundaryEdge::kObstacle;
    out.push_back(e);
  }
}

// Free space on the left: outer rings as stored (counter-clockwise), holes walked backwards.
std::vector<BoundaryEdge> boundaryOf(const PolygonSet& free, const Box& box) {
  std::vector<BoundaryEdge> out;
  for (const PolygonWithHoles& p : free.polygons()) {
    addRing(p.outer().vertices(), false, box, out);
    for (const Polygon& h : p.holes()) addRing(h.vertices(), true, box, out);
  }
  return out;
}

std::vector<Segment> segmentsOf(const std::vector<BoundaryEdge>& edges) {
  std::vector<Segment> out;
  out.reserve(edges.size());
  for (const BoundaryEdge& e : edges) out.push_back({e.a, e.b});
  return out;
}

}  // namespace

CSpace::CSpace(const Box& bounds, std::vector<Polygon> obstacles, std::optional<Polygon> robot)
    : bounds_(bounds),
      obstacles_(std::move(obstacles)),
      robot_(std::move(robot)),
      cobstacles_(cObstacleUnion(obstacles_, robot_)),
      free_(PolygonSet(bounds_).difference(cobstacles_)),
      edges_(boundaryOf(free_, bounds_)),
      shooter_(segmentsOf(edges_)) {}

}  // namespace viscon
