// The scene turned into what the planner works on: C-space, start ball, goal, and the
// C-space visual constraint surfaces with their resolution bands (DESIGN §6).
#include "viscon/planning/planning_problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "viscon/camera/camera2d.h"
#include "viscon/common/error.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/surfaces/point_surface2d.h"

namespace viscon {

namespace {

// The band's end edges cross the surface segment within rounding of its end points; each
// end point that lies that close to an edge of the band polygon becomes a vertex of it, so
// that the band's and the segment's vertices there coincide instead of lying a few units
// of the last place apart (near-coincident vertices defeat the arrangements' filters).
void withSegmentEnds(std::vector<Vec2>& poly, const Segment& segment, double tol) {
  for (const Vec2& q : {segment.a, segment.b}) {
    if (std::find(poly.begin(), poly.end(), q) != poly.end()) continue;
    std::size_t best = poly.size();
    double best_d = tol;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const double d = distanceToSegment(q, Segment{poly[i], poly[(i + 1) % poly.size()]});
      if (d <= best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best < poly.size()) poly.insert(poly.begin() + static_cast<std::ptrdiff_t>(best + 1), q);
  }
}
// How far before a blocking obstacle a surface segment ends, relative to the workspace
// diagonal: far above rounding (1e-16), far below any length that matters.
constexpr double kEndPullBack = 4e-9;

// The segment split at the feature's configuration q when q lies strictly between its ends
// (the segment's line passes within rounding of it), so that q is exactly a vertex.
std::vector<Segment> throughFeature(const Segment& s, const Vec2& q, double diag) {
  const Vec2 d = s.b - s.a;
  const double len = d.norm();
  if (len == 0.0) return {s};
  const double t = (q - s.a).dot(d) / (len * len);
  const double off = std::abs(cross2(d, q - s.a)) / len;
  if (off > 1e-12 * diag || t * len <= 1e-9 * diag || (1.0 - t) * len <= 1e-9 * diag) return {s};
  return {Segment{s.a, q}, Segment{q, s.b}};
}

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The visible extent of the line of sight c + s·dir from the camera centre: up to where it
// first enters an obstacle's interior (beyond that, P̂ would be hidden). Returns the depth
// along the ray where it is blocked, and whether the feature at distance `sa` is visible.
std::pair<double, bool> lineOfSight(const Camera2D& camera, const Vec2& dir, double sa,
                                    const std::vector<Polygon>& obstacles, double diag) {
  std::vector<double> hits{sa};
  const Vec2 far = camera.centre() + dir * (2.0 * diag + sa);
  for (const Polygon& o : obstacles)
    for (std::size_t i = 0; i < o.size(); ++i)
      if (auto t = rayHitsSegment(camera.centre(), dir, Segment{o.vertex(i), o.vertex(i + 1)}))
        hits.push_back(*t);
  hits.push_back((far - camera.centre()).norm());
  std::sort(hits.begin(), hits.end());
  double block = hits.back();
  bool visible = true;
  for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
    const double mid = 0.5 * (hits[i] + hits[i + 1]);
    if (hits[i + 1] - hits[i] < 1e-12 * diag) continue;
    bool inside = false;
    for (const Polygon& o : obstacles)
      inside = inside || o.locate(camera.centre() + dir * mid) == Containment::kInside;
    if (inside) {
      block = hits[i];
      if (mid < sa) visible = false;
      break;
    }
  }
  return {block, visible};
}

// The C-space visual constraint surface of one feature, with its resolution band.
CSpaceSurface surfaceOf(const Scene& scene, const Camera2D& camera, const SceneFeature& f,
                        const std::vector<Polygon>& obstacles, const Box& bounds) {
  const SceneCamera& c = *scene.camera;
  const SceneUncertainty& u = scene.uncertainty;
  const double diag = (bounds.hi() - bounds.lo()).norm();
  CSpaceSurface s;
  s.name = f.name;
  const Vec2 to = f.point - camera.centre();
  const double sa = to.norm();
  if (sa == 0.0) throw InputError("feature " + f.name + ": at the camera centre");
  const Vec2 dir = to / sa;
  s.toward_camera = -dir;
  const auto [block, visible] = lineOfSight(camera, dir, sa, obstacles, diag);
  const PointSurface2D ws(camera, f.point, SurfaceOptions{0.0, 0.5, f.name});
  s.in_view = visible && ws.inFieldOfView();
  // Configuration-space segment: P̂ on the ray from just in front of the camera to the
  // block, translated by −p̂, clipped to the bounds.
  const Vec2 off = -scene.robot.point;
  // The surface starts in front of the image plane: at depth (distance along the
  // optical axis) 1.001 d_f, i.e. 1.001 d_f / cos α along a ray α off the axis.
  const double cos_alpha = dir.dot(c.look.normalized());
  if (!(cos_alpha > 0.0)) s.in_view = false;
  const double near = std::max(c.focal_length * 1.001 / std::max(cos_alpha, 1e-6), 1e-6 * diag);
  if (near >= block) s.in_view = false;  // nothing of the ray is in front of the image plane
  Vec2 a = camera.centre() + dir * near + off,
       b = camera.centre() + dir * std::max(block, near * (1 + 1e-9)) + off;
  // Clip [a, b] to the bounds (Liang–Barsky).
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  bool empty = false;
  for (int k = 0; k < 2 && !empty; ++k) {
    const double lo = bounds.lo()[k], hi = bounds.hi()[k];
    if (d[k] == 0.0) {
      if (a[k] < lo || a[k] > hi) empty = true;
      continue;
    }
    double ta = (lo - a[k]) / d[k], tb = (hi - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) empty = true;
  }
  if (empty) {
    s.in_view = false;
    s.segment = Segment{a, b};
  } else {
    s.segment = Segment{a + t0 * d, a + t1 * d};
  }
  // Where an obstacle blocks the line of sight, the inserted pieces end a little before it
  // (the rounded end would otherwise lie a unit of the last place beside the obstacle's
  // edge, and the band's end edge with it); the band reaches as far past it, so that every
  // configuration where a crossing can be seen stays in the band.
  const double pull = kEndPullBack * diag;
  const bool pulled = !empty && t1 == 1.0 && (s.segment.b - s.segment.a).norm() > 4.0 * pull;
  s.pieces = throughFeature(Segment{s.segment.a, pulled ? Vec2(s.segment.b - pull * dir) : s.segment.b},
                            f.point + off, diag);
  // Band: the wedge of image half-width visual_px pixels, over the same depths.
  if (u.visual_px > 0.0 && s.in_view) {
    const double sigma = ws.sigma();
    const auto lambdaAt = [&](double dist) { return (sa - dist) / (sigma * sa); };
    const double d0 = (s.segment.a - off - camera.centre()).norm();
    const double d1 = (s.segment.b - off - camera.centre()).norm() + (pulled ? pull : 0.0);
    const double lmax = std::min(lambdaAt(d0), 0.999 / sigma);
    const double lmin = lambdaAt(d1);
    if (lmax > lmin) {
      const PointSurface2D band_surface(camera, f.point, SurfaceOptions{lmin, lmax, f.name});
      std::vector<Vec2> poly = band_surface.configurationSpace(scene.robot.point).bandPolygon(u.visual_px);
      withSegmentEnds(poly, s.segment, 1e-9 * diag);
      s.band = PolygonSet(Polygon::anyOrientation(poly, "band of " + f.name));
      s.band_half_width =
          u.visual_px * camera.sensor().pixel_width * (d1 + 1e-9) / c.focal_length;
    }
  }
  return s;
}

}  // namespace

PlanningProblem makeProblem(const Scene& scene) {
  const Box bounds(Vec2(scene.bounds.xmin, scene.bounds.ymin),
                   Vec2(scene.bounds.xmax, scene.bounds.ymax), "world.bounds");
  std::vector<Polygon> obstacles;
  for (const SceneObstacle& o : scene.obstacles)
    obstacles.emplace_back(o.polygon, "obstacle " + o.name);
  std::optional<Polygon> robot;
  if (!scene.robot.isPoint()) robot = Polygon(scene.robot.shape, "robot.shape");
  PlanningProblem p{CSpace(bounds, obstacles, robot)};
  const SceneUncertainty& u = scene.uncertainty;
  p.motion.cone_half_angle = u.control_cone_deg * kDeg;
  p.motion.friction = u.friction;
  p.start = u.start_center;
  p.start_radius = u.start_radius;
  const double diag = (bounds.hi() - bounds.lo()).norm();
  const double r = std::max(u.start_radius, 1e-9 * diag);
  // The circumscribing 32-gon contains the disc: requiring it inside a preimage is safe.
  p.start_ball = PolygonSet(Polygon::regular(p.start, r / std::cos(kPi / 32), 32));
  if (scene.goal.kind == SceneGoal::Kind::kEdge) {
    p.goal.segments.push_back(Segment{scene.goal.from, scene.goal.to});
  } else {
    p.goal_is_region = true;
    p.goal.region = PolygonSet(Polygon(scene.goal.region, "goal.region"));
  }
  p.position_sensing = u.position_sensing;
  p.normal_error = u.force_normal_deg * kDeg;
  p.sensing = scene.planner.sensing;
  p.max_steps = scene.planner.max_steps;

  p.p_hat = scene.robot.point;
  if (scene.camera) {
    const SceneCamera& c = *scene.camera;
    const Camera2D camera = Camera2D::fromCentre(c.center, c.look, c.focal_length,
                                                 LineSensor::fromSize(c.width, c.pixels));
    p.camera = camera;
    for (const SceneFeature& f : scene.features)
      p.surfaces.push_back(surfaceOf(scene, camera, f, obstacles, bounds));
  }
  return p;
}

}  // namespace viscon
