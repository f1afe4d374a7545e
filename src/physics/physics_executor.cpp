// Plans in the physics world: sensed termination in MuJoCo, checked on ground truth. The
// plan prepared for trials, the camera's registration on the frame without the robot, and
// the Monte Carlo runs; a trial itself is physics_trial.cpp.
#include "viscon/physics/physics_executor.h"

#include <tbb/enumerable_thread_specific.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "physics_trial.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/release_detector.h"

namespace viscon::physics {

namespace {

std::vector<ContactEdge> contactEdges(const Scene& scene) {
  std::vector<ContactEdge> out;
  for (const SceneObstacle& o : scene.obstacles) {
    const std::size_t m = o.polygon.size();
    double area = 0.0;
    for (std::size_t i = 0; i < m; ++i) area += cross2(o.polygon[i], o.polygon[(i + 1) % m]);
    for (std::size_t i = 0; i < m; ++i) {
      const Vec2 a = o.polygon[i] - scene.robot.point, b = o.polygon[(i + 1) % m] - scene.robot.point;
      if ((b - a).norm() == 0.0) continue;
      const Vec2 n = rotateCcw90(Vec2((b - a).normalized()));  // outward for a clockwise ring
      out.push_back({a, b, area > 0 ? Vec2(-n) : n});
    }
  }
  return out;
}

}  // namespace

bool PhysicsOptions::isValid(std::string* why) const {
  const auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (!(std::isfinite(inflate) && inflate > 0)) return bad("inflate must be finite and > 0");
  if (!(std::isfinite(camera_rate) && camera_rate > 0)) return bad("camera_rate must be > 0");
  if (!(std::isfinite(servo_gain) && servo_gain > 0)) return bad("servo_gain must be > 0");
  if (!(std::isfinite(max_time) && max_time > 0)) return bad("max_time must be > 0");
  if (line_pixels < 0 || line_pixels > (1 << 24)) return bad("line_pixels must be in [0, 2^24]");
  if (!(std::isfinite(trace_period) && trace_period > 0)) return bad("trace_period must be > 0");
  if (!(std::isfinite(camera_position_error) && camera_position_error >= 0 &&
        std::isfinite(camera_angle_error) && camera_angle_error >= 0 && camera_angle_error < 0.5))
    return bad("camera_position_error must be >= 0 and camera_angle_error in [0, 0.5) rad");
  return world.isValid(why);
}
namespace {

// The release predicate's filter window of every step: its delay keeps the travel between
// losing contact and the firing within the step's stop_travel (docs/simulation.md).
std::vector<int> releaseWindows(const Plan& plan, const PlanarWorldOptions& world, double diagonal,
                                int max_window) {
  std::vector<int> out(plan.steps.size(), 0);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& s = plan.steps[k];
    if (s.stop != StopOn::kRelease) continue;
    const double travel = s.stop_travel > 0 ? s.stop_travel : kReleaseTravelFraction * diagonal;
    out[k] = ReleaseDetector::windowFor(travel, world.speed, world.timestep, max_window);
    if (out[k] < ReleaseDetector::kMinWindow)
      throw InputError("plan step " + std::to_string(k + 1) + ": the release travel " +
                       format(travel) + " is shorter than the physics world can sense (" +
                       format(2.0 * ReleaseDetector::kMinWindow * world.speed * world.timestep) +
                       ": twice the travel during the force filter's shortest window)");
  }
  return out;
}
// The camera model `cam` with its centre moved by (dx, dy) and its look direction turned by
// da radians.
Camera2D movedCamera(const Camera2D& cam, double dx, double dy, double da) {
  return Camera2D::fromCentre(cam.centre() + Vec2(dx, dy), rotated(Vec2(-cam.axisK()), da),
                              cam.focalLength(), cam.sensor());
}

// The pose change (dx, dy, da; da fixed at `angle` unless `unknowns` = 3) that puts
// `points`' images from `cam` moved by it on `measured` (pixels): Gauss–Newton from the
// model's pose. Nothing when it leaves more than 1 px of error.
std::optional<Eigen::Vector3d> fitPose(const Camera2D& cam, const std::vector<Vec2>& points,
                                       const std::vector<double>& measured, int unknowns,
                                       double angle = 0.0) {
  const auto n = static_cast<Eigen::Index>(points.size());
  const auto residuals = [&](const Eigen::Vector3d& p) {
    const Camera2D c = movedCamera(cam, p[0], p[1], p[2]);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i)
      r[i] = c.projectToPixel(points[static_cast<std::size_t>(i)]).value_or(1e9) -
             measured[static_cast<std::size_t>(i)];
    return r;
  };
  Eigen::Vector3d x(0.0, 0.0, angle);
  const double h = 1e-7 * cam.focalLength();
  // A pairing far from the truth can send an iterate behind or far off the camera.
  const double far = 1e3 * cam.focalLength();
  for (int it = 0; it < 8; ++it) {
    if (!(x.allFinite() && x.head<2>().norm() < far && std::abs(x[2]) < 1.0)) return std::nullopt;
    const Eigen::VectorXd r = residuals(x);
    Eigen::MatrixXd J(n, unknowns);
    for (int k = 0; k < unknowns; ++k) {
      Eigen::Vector3d d = x;
      d[k] += h;
      J.col(k) = (residuals(d) - r) / h;
    }
    x.head(unknowns) -= J.colPivHouseholderQr().solve(r);
  }
  if (!(x.allFinite() && x.head<2>().norm() < far && std::abs(x[2]) < 1.0)) return std::nullopt;
  if (!(residuals(x).cwiseAbs().maxCoeff() < 1.0)) return std::nullopt;
  return x;
}

// The obstacle vertices in view matched to the measured edges of the frame without the
// robot: every pairing of two vertices with two edges gives a pose change of the model's
// centre (fitPose); the one that lays the most vertices within 1.5 px of an edge wins (ties:
// the smallest change, at most 10 % of the vertices' depth). A pose known to about 1 cm / 1°
// puts points at different depths off by different amounts (the parallax of the centre's
// error: about 8 px between fig4's L at depth 0.65 and its floor at 0.8), which one image
// shift cannot register. Fewer than two: nothing matched.
void matchVertices(const Camera2D& cam, const LineReading& empty, const std::vector<Vec2>& vertices,
                   std::vector<Vec2>& matched, std::vector<double>& measured) {
  std::vector<Vec2> points;
  double depth = 0.0;
  for (const Vec2& v : vertices)
    if (const auto px = cam.projectToPixel(v); px && *px > 0 && *px < cam.sensor().pixels) {
      points.push_back(v);
      depth = std::max(depth, std::abs(cam.depth(v)));
    }
  const auto matchesOf = [&](const Camera2D& c, std::vector<Vec2>* pts, std::vector<double>* px) {
    int count = 0;
    for (const Vec2& v : points)
      if (const auto p = measureFeature(empty, c.projectToPixel(v).value_or(-1e9), 1.5)) {
        ++count;
        if (pts) pts->push_back(v);
        if (px) px->push_back(*p);
      }
    return count;
  };
  int best_count = 0;
  double best_change = 0.0;
  std::optional<Eigen::Vector3d> best;
  const std::size_t nv = points.size(), ne = empty.edges.size();
  for (std::size_t i = 0; i < nv; ++i)
    for (std::size_t j = i + 1; j < nv; ++j)
      for (std::size_t a = 0; a < ne; ++a)
        for (std::size_t b = 0; b < ne; ++b) {
          if (a == b) continue;
          const auto x = fitPose(cam, {points[i], points[j]}, {empty.edges[a].px, empty.edges[b].px}, 2);
          if (!x || x->head<2>().norm() > 0.1 * depth) continue;
          const int count = matchesOf(movedCamera(cam, (*x)[0], (*x)[1], 0.0), nullptr, nullptr);
          const double change = x->head<2>().norm();
          if (count > best_count || (count == best_count && change < best_change)) {
            best_count = count;
            best_change = change;
            best = x;
          }
        }
  matched.clear();
  measured.clear();
  if (best && best_count >= 2) matchesOf(movedCamera(cam, (*best)[0], (*best)[1], 0.0), &matched, &measured);
}

// Where the images of `targets` can be, pixels ([min, max] each), over the camera poses that
// the model allows (its centre within `position_error`, its look within `angle_error`) and
// that fit the matched vertices (fitPose of the centre at 21 angles across the bound):
// two matched vertices leave one degree of freedom of the pose unobserved (with fig4's L and
// floor corner, its distance to the floor: ±12 px at the goal for 1 cm), so the goal's image
// is a range. Nothing when no such pose fits.
std::optional<std::vector<std::pair<double, double>>> imageRanges(
    const Camera2D& cam, const std::vector<Vec2>& matched, const std::vector<double>& measured,
    const std::vector<Vec2>& targets, double position_error, double angle_error) {
  if (matched.size() < 2) return std::nullopt;
  std::vector<std::pair<double, double>> out(targets.size(), {1e300, -1e300});
  bool any = false;
  constexpr int kAngles = 21;
  for (int k = 0; k < kAngles; ++k) {
    const double a = angle_error * (2.0 * k / (kAngles - 1) - 1.0);
    const auto x = fitPose(cam, matched, measured, 2, a);
    if (!x || x->head<2>().norm() > position_error) continue;
    const Camera2D c = movedCamera(cam, (*x)[0], (*x)[1], (*x)[2]);
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const auto px = c.projectToPixel(targets[t]);
      if (!px) return std::nullopt;
      out[t] = {std::min(out[t].first, *px), std::max(out[t].second, *px)};
    }
    any = true;
  }
  if (!any) return std::nullopt;
  return out;
}

}  // namespace

namespace detail {

double imageShift(const LineReading& reading, const std::vector<double>& predicted) {
  double best = 0.0;
  int best_count = 0;
  for (const double p : predicted)
    for (const LineEdge& e : reading.edges) {
      const double s = e.px - p;
      if (std::abs(s) > kMaxShift) continue;
      int count = 0;
      for (const double q : predicted)
        for (const LineEdge& f : reading.edges)
          if (std::abs(q + s - f.px) < 1.5) {
            ++count;
            break;
          }
      if (count > best_count || (count == best_count && std::abs(s) < std::abs(best))) {
        best = s;
        best_count = count;
      }
    }
  return best;
}

GoalImage goalImage(const PhysicsExecutor::Impl& m, const Camera2D& cam, const Segment& g,
                    const std::vector<double>& predicted_features, std::vector<double>& feature_px,
                    const std::function<const LineReading&()>& measure_features) {
  const Vec2 off = m.scene.robot.point;
  const Vec2 centre = 0.5 * (g.a + g.b) + off;
  const auto exact = [&](double shift) {
    const double a = *cam.projectToPixel(g.a + off) + shift, b = *cam.projectToPixel(g.b + off) + shift;
    return GoalImage{*cam.projectToPixel(centre) + shift, std::min(a, b), std::max(a, b)};
  };
  if (m.options.calibrated_camera || !m.options.rendered) return exact(0.0);
  const LineReading& empty = measure_features();
  std::vector<Vec2> vertices, matched;
  std::vector<double> measured;
  for (const SceneObstacle& o : m.scene.obstacles)
    vertices.insert(vertices.end(), o.polygon.begin(), o.polygon.end());
  matchVertices(cam, empty, vertices, matched, measured);
  if (const auto r = imageRanges(cam, matched, measured, {g.a + off, g.b + off}, m.options.camera_position_error,
                                 m.options.camera_angle_error)) {
    const std::pair<double, double>& a = (*r)[0];
    const std::pair<double, double>& b = (*r)[1];
    // The goal's ends' images keep their order across the allowed poses (they are far apart).
    const double lo = a.first < b.first ? a.second : b.second;
    const double hi = a.first < b.first ? b.first : a.first;
    return GoalImage{0.5 * (lo + hi), lo, hi};
  }
  const double predicted = *cam.projectToPixel(centre);
  const std::vector<double>& pf = predicted_features;
  int best = -1;
  for (std::size_t f = 0; f < pf.size(); ++f)
    if (std::isfinite(pf[f]) &&
        (best < 0 || std::abs(pf[f] - predicted) <
                         std::abs(pf[static_cast<std::size_t>(best)] - predicted)))
      best = static_cast<int>(f);
  if (best < 0) return exact(0.0);
  const auto b = static_cast<std::size_t>(best);
  return exact(feature_px[b] - pf[b]);
}

}  // namespace detail

PhysicsExecutor::PhysicsExecutor(const Scene& scene, const Plan& plan, const PhysicsOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("physics options: " + why);
  impl_ = std::make_unique<Impl>(scene, plan, options);
  Impl& m = *impl_;
  m.diagonal = std::hypot(scene.bounds.width(), scene.bounds.height());
  m.world = options.world;
  if (m.world.speed == 0) m.world.speed = 0.1 * m.diagonal;
  if (m.world.robot_radius == 0) m.world.robot_radius = defaultRobotRadius(scene);
  m.slack = (scene.robot.isPoint() ? m.world.robot_radius : 0.0) + 5e-4 * m.diagonal;
  if (!scene.obstacles.empty()) m.obstacles = RayShooter(obstacleEdges(scene));
  m.contact_edges = contactEdges(scene);
  for (const PlanStep& s : plan.steps) {
    std::vector<Segment> edges;
    if (s.stop == StopOn::kRegion)
      for (const PolygonWithHoles& p : s.stop_region.polygons()) {
        std::vector<const Polygon*> rings{&p.outer()};
        for (const Polygon& h : p.holes()) rings.push_back(&h);
        for (const Polygon* r : rings)
          for (std::size_t i = 0; i < r->size(); ++i) edges.push_back({r->vertex(i), r->vertex(i + 1)});
      }
    m.region_edges.push_back(std::move(edges));
  }
  m.filter_window = std::max(4, static_cast<int>(std::lround(0.01 / m.world.timestep)));
  // The planner's default travel is a fraction of the configuration space's diagonal.
  m.release_window = releaseWindows(plan, m.world, m.model.world().diagonal(), m.filter_window);
  if (scene.camera) {
    const Camera2D nominal = sceneCamera(scene);
    const int pixels = options.line_pixels > 0 ? options.line_pixels : scene.camera->pixels;
    m.pixel_ratio = double(pixels) / scene.camera->pixels;
    m.camera.emplace(Camera2D::fromCentre(nominal.centre(), -nominal.axisK(),
                                          nominal.focalLength(),
                                          LineSensor::fromSize(scene.camera->width, pixels)));
    for (const SceneFeature& f : scene.features)
      m.feature_px.push_back(m.camera->projectToPixel(f.point).value_or(std::nan("")));
  }
  // An offscreen buffer wider than OpenGL's smallest guaranteed renderbuffer (16384) fails
  // inside MuJoCo, which then waits for a key press: refuse it here.
  constexpr int kMaxRenderedPixels = 16384;
  if (options.rendered && scene.camera && scene.camera->pixels > kMaxRenderedPixels)
    throw InputError("camera.pixels: " + std::to_string(scene.camera->pixels) +
                     "; rendered images are at most 16384 pixels wide (or run with the "
                     "geometric image model)");
  if (options.rendered && scene.camera) {
    bool vision = false;
    for (const PlanStep& s : plan.steps)
      vision = vision || s.stop == StopOn::kCrossing || s.action != PlanStep::Action::kMove;
    if (vision && !offscreenAvailable(&why))
      throw InputError("the plan uses vision, and rendered images need offscreen rendering: " +
                       why + " (or run with the geometric image model)");
  }
}

PhysicsExecutor::~PhysicsExecutor() = default;

PlanarWorld PhysicsExecutor::makeWorld() const {
  return PlanarWorld(impl_->scene, impl_->world);
}
double PhysicsExecutor::slack() const {
  return impl_->slack;
}
const Executor& PhysicsExecutor::model() const {
  return impl_->model;
}
const PhysicsOptions& PhysicsExecutor::options() const {
  return impl_->options;
}
TrialResult PhysicsExecutor::runTrial(ExecutionWorld& w, std::uint64_t seed, std::uint64_t trial,
                                      bool record, bool trace,
                                      const StepEndHook* on_step_end) const {
  return detail::runTrial(*impl_, w, seed, trial, record, trace, on_step_end);
}

MonteCarloResults runPhysicsMonteCarlo(const PhysicsExecutor& executor,
                                       const MonteCarloOptions& options) {
  return runPhysicsMonteCarlo(
      executor, options,
      [&executor] { return std::unique_ptr<ExecutionWorld>(new PlanarWorld(executor.makeWorld())); },
      "physics");
}

MonteCarloResults runPhysicsMonteCarlo(const PhysicsExecutor& executor,
                                       const MonteCarloOptions& options,
                                       const WorldFactory& make, const std::string& world_name,
                                       const StepEndHook& on_step_end) {
  tbb::enumerable_thread_specific<std::unique_ptr<ExecutionWorld>> worlds;
  const std::size_t chunk = std::min<std::size_t>(16, options.trials / 20 + 1);
  const auto run = [&](std::size_t i) {
    auto& world = worlds.local();
    if (!world) world = make();
    const bool kept = i < options.keep_paths;
    return executor.runTrial(*world, options.seed, i, kept, kept && options.keep_traces,
                             kept && on_step_end ? &on_step_end : nullptr);
  };
  std::vector<TrialPath> paths;
  std::vector<TrialTrace> traces;
  const auto keep = [&](std::size_t i, TrialResult& t) {
    if (i >= options.keep_paths) return;
    paths.push_back({i, t.success, std::move(t.path)});
    if (options.keep_traces)
      traces.push_back({i, t.success, std::move(t.trace), std::move(t.figures)});
  };
  MonteCarloResults r = runTrials(options, chunk, run, keep);
  r.paths = std::move(paths);
  r.traces = std::move(traces);
  r.world = world_name;
  r.scene = executor.model().scene().name;
  r.inflate = executor.options().inflate;
  return r;
}

}  // namespace viscon::physics
