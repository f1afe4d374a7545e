// Pieces of segments: clipping to a region, total length, thin rectangles (planner helpers).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "planner_internal.h"

namespace viscon::planning_detail {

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

namespace {

// Exact sensing: the predicate watches Q = P ⊖ δ (δ = 1e-7 of P's box diagonal), not P
// itself. A motion can first meet the closed set P at a boundary point from which the next
// step fails (on the workspace bounds, at a convex corner); Q's points all lie inside P.
PolygonSet exactSensingRegion(const PolygonSet& region) {
  if (region.empty()) return region;
  const Box box = region.boundingBox();
  // Rounding Q's vertices to doubles moves them by far less than δ: Q stays inside P.
  return region.eroded(1e-7 * (box.hi() - box.lo()).norm(), 4).roundedToDoubles();
}

// More than the distance by which rounding the vertices of a set in `box` to the nearest
// doubles can move a point (half a unit in the last place of each coordinate).
double roundingMargin(const Box& box) {
  const double m = std::max({std::abs(box.lo().x()), std::abs(box.lo().y()), std::abs(box.hi().x()),
                             std::abs(box.hi().y())});
  return 4.0 * std::numeric_limits<double>::epsilon() * m;
}

// The watched region's erosion radius: the 32-gon that erodes P circumscribes the disc of
// radius ε / cos(π/32).
double watchedRadius(double epsilon) { return epsilon / std::cos(std::numbers::pi / 32); }

}  // namespace

PositionSubgoal positionSubgoal(const PolygonSet& region, double epsilon) {
  if (epsilon <= 0.0) {
    const PolygonSet q = exactSensingRegion(region);
    return {q, q, q};
  }
  PositionSubgoal q;
  q.watched = region.eroded(watchedRadius(epsilon));
  if (q.watched.empty()) return q;
  q.goal = positionGoal(region, epsilon);
  q.terminal = q.watched.dilated(epsilon);
  return q;
}

// (P ⊖ A) ⊖ D = P ⊖ (A ⊕ D). A (the watched region's 32-gon, inradius ε' = watchedRadius)
// ⊕ the disc of radius ε lies in the aligned 32-gon C of inradius ε' + ε, so eroding P once
// by C (inflated by 1e-12 against the rounding of its vertices) gives a set every point of
// which has its whole ε-disc of sensed positions in the watched region.
// The goal is then rounded to doubles, so that its backprojections compare doubles instead
// of the erosion's exact vertices (half their cost). Eroding by C ⊕ D_μ first, μ the rounding
// margin, keeps that sound: (P ⊖ (C ⊕ D_μ)) ⊕ D_μ ⊆ P ⊖ C, and rounding moves no point by μ.
PolygonSet positionGoal(const PolygonSet& region, double epsilon) {
  if (epsilon <= 0.0) return exactSensingRegion(region);
  if (region.empty()) return region;
  const double r = (watchedRadius(epsilon) + epsilon) * (1.0 + 1e-12);
  return region.eroded(r + roundingMargin(region.boundingBox().expanded(r))).roundedToDoubles();
}

namespace {

// Andrew's monotone chain: the convex hull counter-clockwise, collinear points dropped; its
// vertices are points of the cloud (nothing constructed).
Polygon hullOf(std::vector<Vec2> cloud, const char* what) {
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
  return Polygon(hull, what);
}

double widenedReach(double travel, double theta) { return std::max(travel, 1e-12) / std::cos(theta); }

}  // namespace

Polygon releaseWidening(const std::vector<Vec2>& pts, const Vec2& d, double theta,
                        double travel) {
  const Vec2 u = d.normalized();
  const double len = widenedReach(travel, theta);
  const Vec2 left = rotated(u, theta) * len, right = rotated(u, -theta) * len;
  std::vector<Vec2> cloud;
  for (const Vec2& p : pts) cloud.insert(cloud.end(), {p, Vec2(p + left), Vec2(p + right)});
  return hullOf(std::move(cloud), "release widening");
}

std::optional<Polygon> releaseFan(const std::vector<Vec2>& pts, const std::vector<Vec2>& dirs,
                                  double theta, double travel) {
  if (dirs.empty()) return std::nullopt;
  const Vec2 ref = dirs.front().normalized();
  double lo = 0.0, hi = 0.0;
  for (const Vec2& d : dirs) {
    const double a = std::atan2(cross2(ref, d), ref.dot(d));
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  // The cones' boundary directions, and a microradian more, so that each widening's outer
  // vertices lie strictly inside the fan.
  lo -= theta + 1e-6;
  hi += theta + 1e-6;
  if (hi - lo >= 0.9 * std::numbers::pi) return std::nullopt;
  const int steps = static_cast<int>(std::ceil((hi - lo) / (std::numbers::pi / 12)));
  const double step = (hi - lo) / steps;
  // Chords between offsets at reach / cos(step / 2) stay beyond the arc of radius reach.
  const double reach = widenedReach(travel, theta) / std::cos(0.5 * step);
  std::vector<Vec2> cloud;
  for (const Vec2& p : pts) {
    cloud.push_back(p);
    for (int j = 0; j <= steps; ++j) cloud.push_back(p + rotated(ref, lo + j * step) * reach);
  }
  return hullOf(std::move(cloud), "release fan");
}

}  // namespace viscon::planning_detail
