// Pieces of segments: clipping to a region, total length, thin rectangles (planner helpers).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "planner_internal.h"

namespace viscon::planning_detail {

// The pieces of the closed segment s inside the closed region `region`.
std::vector<Segment> clipSegment(const Segment& s, const PolygonSet& region) {
  std::vector<Segment> out;
  if (region.empty()) return out;
  switch (region.classifySegment(s.a, s.b)) {
    case SegmentPlacement::kInside: return {s};
    case SegmentPlacement::kOutside: return out;
    case SegmentPlacement::kCrosses: break;
  }
  std::vector<double> ts{0.0, 1.0};
  const Vec2 d = s.b - s.a;
  for (const PolygonWithHoles& p : region.polygons()) {
    std::vector<const Polygon*> rings{&p.outer()};
    for (const Polygon& h : p.holes()) rings.push_back(&h);
    for (const Polygon* r : rings) {
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Vec2 a = r->vertex(i), b = r->vertex(i + 1);
        const Vec2 e = b - a;
        const double den = cross2(d, e);
        if (den == 0.0) {
          // Collinear overlap: its end points.
          if (std::abs(cross2(a - s.a, d)) <= 1e-15 * d.squaredNorm()) {
            for (const Vec2& q : {a, b}) {
              const double t = (q - s.a).dot(d) / d.squaredNorm();
              if (t > 0.0 && t < 1.0) ts.push_back(t);
            }
          }
          continue;
        }
        const double t = cross2(a - s.a, e) / den;
        const double u = cross2(a - s.a, d) / den;
        if (t > 0.0 && t < 1.0 && u >= -1e-12 && u <= 1.0 + 1e-12) ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  const double len = d.norm();
  std::optional<double> open;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * len < 1e-12) continue;
    const bool in = region.contains(s.a + 0.5 * (ts[i] + ts[i + 1]) * d);
    if (in && !open) open = ts[i];
    if (!in && open) {
      out.push_back({s.a + *open * d, s.a + ts[i] * d});
      open.reset();
    }
  }
  if (open) out.push_back({s.a + *open * d, s.b});
  // Keep pieces that are really inside (classifySegment is exact).
  std::vector<Segment> kept;
  for (const Segment& piece : out)
    if ((piece.b - piece.a).norm() > 1e-12 * std::max(1.0, len) &&
        region.classifySegment(piece.a, piece.b) == SegmentPlacement::kInside)
      kept.push_back(piece);
  return kept;
}

double totalLength(const std::vector<Segment>& segments) {
  double l = 0.0;
  for (const Segment& s : segments) l += (s.b - s.a).norm();
  return l;
}

// A thin closed rectangle around each segment.
PolygonSet thicken(const std::vector<Segment>& segments, double half_width) {
  std::vector<Polygon> rects;
  for (const Segment& s : segments) {
    const Vec2 t = (s.b - s.a).normalized();
    const Vec2 n = rotateCcw90(t) * half_width;
    const Vec2 a = s.a - t * half_width, b = s.b + t * half_width;
    rects.push_back(Polygon({a - n, b - n, b + n, a + n}, "surface piece"));
  }
  return PolygonSet::unionOf(rects);
}

PositionSubgoal positionSubgoal(const PolygonSet& region, double epsilon) {
  if (epsilon <= 0.0) {
    // Exact sensing: the predicate watches Q = P ⊖ δ (δ = 1e-7 of P's box diagonal), not P
    // itself. A motion can first meet the closed set P at a boundary point from which the
    // next step fails (on the workspace bounds, at a convex corner); Q's points all lie
    // inside P.
    if (region.empty()) return {region, region, region};
    const Box box = region.boundingBox();
    const PolygonSet q = region.eroded(1e-7 * (box.hi() - box.lo()).norm(), 4);
    return {q, q, q};
  }
  PositionSubgoal q;
  q.watched = region.eroded(epsilon / std::cos(std::numbers::pi / 32));
  if (q.watched.empty()) return q;
  q.goal = q.watched.eroded(epsilon);
  q.terminal = q.watched.dilated(epsilon);
  return q;
}

Polygon releaseWidening(const std::vector<Vec2>& pts, const Vec2& d, double theta,
                         double travel) {
  const Vec2 u = d.normalized();
  const double len = std::max(travel, 1e-12) / std::cos(theta);
  const Vec2 left = rotated(u, theta) * len, right = rotated(u, -theta) * len;
  std::vector<Vec2> cloud;
  for (const Vec2& p : pts) cloud.insert(cloud.end(), {p, Vec2(p + left), Vec2(p + right)});
  // Andrew's monotone chain: the hull counter-clockwise, collinear points dropped.
  std::sort(cloud.begin(), cloud.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> hull(2 * cloud.size());
  std::size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = k;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Vec2& q = pass == 0 ? cloud[i] : cloud[cloud.size() - 1 - i];
      while (k >= floor + 2 && cross2(hull[k - 1] - hull[k - 2], q - hull[k - 2]) <= 0.0) --k;
      hull[k++] = q;
    }
    --k;  // the last point starts the other chain
  }
  hull.resize(k);
  return Polygon(hull, "release widening");
}

}  // namespace viscon::planning_detail
