// Plans in the physics world: sensed termination in MuJoCo, checked on ground truth.
#include "viscon/physics/physics_executor.h"

#include <mujoco/mujoco.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/random.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/release_detector.h"

namespace viscon::physics {

namespace {

// Frames in a row without P̂'s image before a servo gives up.
constexpr int kMissingFrames = 10;

// Vision + force pushes into the sensed normal at this fraction of |v*|.
constexpr double kVisionForcePush = 0.5;

// The control error of one move: a direction inside the cone, changing at switch times.
struct ConePolicy {
  std::vector<double> times;   // switch instants (relative to the step start)
  std::vector<double> angles;  // angle in force from times[i]
  std::string kind;
  double at(double t) const {
    std::size_t i = 0;
    while (i + 1 < times.size() && t >= times[i + 1]) ++i;
    return angles[i];
  }
  double lastSwitch() const { return times.back(); }
  // Time since the direction last changed (the step's start counts as a change).
  double sinceChange(double t) const {
    std::size_t i = 0;
    while (i + 1 < times.size() && t >= times[i + 1]) ++i;
    return t - times[i];
  }
};

ConePolicy drawPolicy(SplitMix64& rng, double theta, double period) {
  ConePolicy p;
  const double u = rng.uniform(0, 1);
  p.times.push_back(0.0);
  if (u < 0.2) {
    p.kind = "cone extreme −θ";
    p.angles.push_back(-theta);
  } else if (u < 0.4) {
    p.kind = "cone extreme +θ";
    p.angles.push_back(theta);
  } else if (u < 0.7) {
    p.kind = "constant direction";
    p.angles.push_back(rng.uniform(-theta, theta));
  } else {
    p.kind = "switching between the extremes";
    double t = 0.0;
    double a = rng.uniform(0, 1) < 0.5 ? -theta : theta;
    p.angles.push_back(a);
    const int switches = 1 + static_cast<int>(rng.uniform(0, 4));
    for (int k = 0; k < switches; ++k) {
      t += rng.uniform(0.05, 0.5) * period;
      a = -a;
      p.times.push_back(t);
      p.angles.push_back(a);
    }
  }
  return p;
}

// An obstacle edge in configuration space (shifted by −P̂'s offset) with its outward unit
// normal: where the robot rests on it, its reference point lies the sphere's radius along n.
struct ContactEdge {
  Vec2 a, b, n;
};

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

struct PhysicsExecutor::Impl {
  Impl(const Scene& s, const Plan& p, const PhysicsOptions& o)
      : scene(s), plan(p), options(o), model(s, p, [&] {
          ExecutorOptions e;
          e.inflate = o.inflate;
          return e;
        }()) {}
  Scene scene;
  Plan plan;
  PhysicsOptions options;
  Executor model;
  std::optional<Camera2D> camera;
  std::vector<double> feature_px;  // predicted image of each feature (calibrated camera)
  RayShooter obstacles{{Segment{Vec2(1e30, 1e30), Vec2(2e30, 1e30)}}};  // the map's edges
  PlanarWorldOptions world;        // with the derived values
  double diagonal = 1.0;
  double slack = 0.0;
  int filter_window = 20;           // the force and speed filters' samples: 10 ms
  std::vector<int> release_window;  // per step: the release predicate's filter (samples)
  double pixel_ratio = 1.0;         // the world's image pixels per scene camera pixel
  std::vector<ContactEdge> contact_edges;  // for calibrating the position sensor on contacts
  std::vector<std::vector<Segment>> region_edges;  // per step: its stop region's boundary
};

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

// The instant where P̂'s image offset w (pixels) reaches 0, extrapolated linearly from two
// frames (w0 exposed at t0, w1 at t1), if it falls before `horizon`; NaN otherwise.
double predictedCrossing(double w0, double t0, double w1, double t1, double horizon) {
  if (!(std::isfinite(w0) && std::isfinite(t0) && t1 > t0)) return std::nan("");
  const double rate = (w1 - w0) / (t1 - t0);
  if (!(rate * w1 < 0)) return std::nan("");  // not approaching the feature's image
  const double t = t1 - w1 / rate;
  return t <= horizon ? t : std::nan("");
}

// How far the image is shifted from what a camera model known to 1 cm / 1° predicts: the
// offset s (pixels, |s| ≤ kMaxShift) that lays the most predicted obstacle vertices within
// 1.5 px of a measured edge (ties: the smallest |s|). Pose errors of that size move every
// image point by nearly the same amount, so s registers the model on the image before the
// features are looked for within their usual 3 px.
constexpr double kMaxShift = 60.0;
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

// A frictionless contact's force lies along its edge's normal: where a contact step ends
// with the sensed force (the filtered, 10 ms mean) within 3° of the normal of one of the
// step's terminal edges (the side facing the force; 3°: about the most the arm's 1° joint
// offsets turn its tool frame in the plane), the angle between the two is the force sensor
// frame's error, and the world turns its readings back by it (a force further off is a
// corner's, between its edges' normals). On the arm the wrist
// force reaches the world frame through the wrong model's tool orientation, 0.3°–0.8° off
// in start_above_hole's failed trials: the admittance's answer B⁻¹F then had a tangential
// part as large as the sliding command's (0.87 % of |v*|, the planner's 0.5° margin), and
// the tool stuck on the block's top.
void calibrateOnContact(ExecutionWorld& w, const PlanStep& s, const Vec2& force, double f_contact) {
  if (!(force.norm() > f_contact)) return;
  const Vec2 f = force.normalized();
  double best = 3.0 * std::numbers::pi / 180.0;
  std::optional<double> turn;
  for (const Segment& e : s.expected_segments) {
    const Vec2 d = e.b - e.a;
    if (d.norm() == 0.0) continue;
    Vec2 n = rotateCcw90(Vec2(d.normalized()));
    if (n.dot(f) < 0) n = -n;
    const double angle = std::atan2(cross2(n, f), n.dot(f));
    if (std::abs(angle) < best) {
      best = std::abs(angle);
      turn = angle;
    }
  }
  if (turn) w.calibrateForceFrame(*turn);
}

}  // namespace

// Where vision + force must bring P̂'s image: the interval of pixels [lo, hi] whose points
// on the goal segment `g` are in it for every camera pose the executor allows, and the
// pixel it servoes to (its middle). The executor's camera model, when calibrated (or with
// geometric images); else the poses within the model's error that fit the frame without
// the robot (imageRanges), and failing that, the measured image of the feature nearest to
// the goal plus the model's offset between the two, taken as exact.
struct GoalImage {
  double target = 0.0, lo = 0.0, hi = 0.0;
};
static GoalImage goalImage(const PhysicsExecutor::Impl& m, const Camera2D& cam, const Segment& g,
                           const std::vector<double>& predicted_features,
                           std::vector<double>& feature_px,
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

namespace {

// How a step ended: on its predicate (done), or early, with the reason and a sentence.
struct StepEnd {
  bool done = false;
  FailureReason reason = FailureReason::kBudget;
  std::string why;
};

// P̂'s image in a camera frame: rendered and extracted, or predicted from the true P̂ plus
// an image error η. A frame without P̂ (occluded at the end of a line, or a sub-threshold
// marker) keeps the last command; more than kMissingFrames in a row end the step.
struct MarkerTrack {
  int missing = 0;
  std::optional<double> px;  // the last frame's reading
  bool fresh() const { return missing == 0 && px.has_value(); }
};

// The witness of a visual crossing: P̂'s image offset from the feature's, pixels; or P̂
// vanishing right next to the feature's image (it passed behind the occluding feature: the
// crossing of the feature's own ray).
struct Witness {
  double value = std::nan("");
  bool vanished = false;  // P̂ disappeared right next to the feature's image
  bool lost = false;      // P̂ not seen, elsewhere
};

bool crossed(double before, const Witness& now) {
  return now.vanished ||
         (std::isfinite(before) && std::isfinite(now.value) && (before > 0) != (now.value > 0));
}

// What a guarded move keeps from frame to frame.
struct MoveState {
  ConePolicy policy;
  double normal_error = 0.0;  // the sensed normal's rotation, within [−Kδ, Kδ]
  Vec2 v0 = Vec2::Zero();     // commanded unit direction
  std::optional<ReleaseDetector> release;
  // A visual crossing's witness and the frames it came from.
  int feature = -1;
  double eta = 0.0, last_w = std::nan("");
  bool frame_state = false;  // a frame's state saved to roll back to
  double last_marker = std::nan("");
  double last_exposure = std::nan(""), stop_at = std::nan("");
  double last_w_exposure = std::nan("");  // the exposure of the frame last_w is from
  bool was_visible = false;               // P̂ seen in the previous frame
  double last_halfwidth = 0.0;
  double contact_since = std::nan("");    // when the contact sensed now began
};

int featureIndex(const Scene& scene, const std::string& name) {
  for (std::size_t f = 0; f < scene.features.size(); ++f)
    if (scene.features[f].name == name) return static_cast<int>(f);
  return -1;
}

}  // namespace

// One trial of a plan in one world (DESIGN §7): the trial's errors, drawn in a fixed order
// from its seed, the filtered sensors, the camera's readings, and one runner per kind of
// step, each of which ends only on sensed quantities.
class PhysicsTrial {
 public:
  PhysicsTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
               std::uint64_t trial, bool record, bool trace, const StepEndHook* on_step_end);
  /// The trial, with the world's figures of it (ExecutionWorld::trialFigures).
  TrialResult run();

 private:
  TrialResult runSteps();
  void tracePoint();
  void sense();
  void advance();
  Vec2 filteredForce() const;
  // The sensed configuration: the world's sensed position, calibrated on contacts, plus this
  // step's sensing error.
  Vec2 sensed() const { return calibrated() + step_error_; }
  Vec2 calibrated() const { return w_.sensedPosition() - offset_; }
  void calibratePosition();
  double residualError(const Vec2& normal) const;
  bool inContact() const { return filteredForce().norm() > f_contact_; }
  bool stuck() const;
  LineReading measure(bool with_robot);
  const LineReading& measureFeatures();
  bool readMarker(MarkerTrack& track, double eta);
  Witness witness(MoveState& s);
  bool overBudget(StepEnd& end) const;
  bool atBounds(StepEnd& end) const;
  StepEnd move(const PlanStep& s, std::size_t k);
  bool moveStops(const PlanStep& s, MoveState& st, double t);
  bool crossingStops(MoveState& st);
  bool inRegion(const PlanStep& s, const Vec2& x) const;
  bool localiseCrossing(MoveState& st, bool frame_crossed);
  StepEnd alongSurface(const PlanStep& s);
  StepEnd visionForce(const PlanStep& s);
  bool finishStep(std::size_t k, const StepEnd& end);
  std::string report(const std::string& what) const;

  const PhysicsExecutor::Impl& m_;
  const Scene& scene_;
  ExecutionWorld& w_;
  const std::uint64_t trial_;
  const bool record_, trace_;
  const StepEndHook* on_step_end_;
  // The scene's bounds times K, and the controller's constants.
  double theta_, eps_, delta_, visual_px_, speed_, h_, max_time_, f_contact_, v_stuck_;
  int frame_steps_, window_;
  long record_every_, trace_every_, ticks_ = 0;
  SplitMix64 rng_;
  TrialResult r_;
  // The running step: its number, position error, start time and what its report adds.
  int running_ = 0;
  Vec2 step_error_ = Vec2::Zero();
  double t0_ = 0.0;
  std::string seen_;
  // The camera: the controller's model, the features' images, the last frame.
  std::optional<Camera2D> believed_;
  const Camera2D* model_camera_ = nullptr;
  std::vector<double> predicted_features_, feature_px_;
  LineImage image_;
  bool rendered_ = false;
  double exposure_ = 0.0;  // of the last frame read
  bool features_measured_ = false;
  LineReading empty_;  // the frame without the robot
  LineReadingOptions marker_only_;
  // Filtered sensors: the contact force and the speed averaged over the last window steps.
  std::deque<Vec2> forces_;
  std::deque<double> speeds_;
  Vec2 force_sum_ = Vec2::Zero();
  double speed_sum_ = 0.0;
  bool bounds_ = false;
  // The position sensor's calibration on contacts: the world's error bound and its growth
  // per unit of motion, the offset taken off its readings, where it was last corrected.
  double position_bound_ = 0.0, error_growth_ = 0.0, friction_angle_ = 0.0;
  Vec2 offset_ = Vec2::Zero();
  struct Calibration {
    Vec2 n, at;  // the contact's normal and where the reading was last corrected along it
  };
  std::vector<Calibration> calibrations_;  // at most two, their normals over 30° apart
  double contact_since_ = std::nan("");    // when the contact sensed now began
  // When the force frame's calibration last turned it by a noticeable amount (over 0.1°).
  double frame_turned_at_ = -std::numeric_limits<double>::infinity();
  double frame_turn_ = 0.0;  // the force frame's calibration so far (within ±3°)
};

PhysicsTrial::PhysicsTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
                           std::uint64_t trial, bool record, bool trace,
                           const StepEndHook* on_step_end)
    : m_(m), scene_(m.scene), w_(w), trial_(trial), record_(record), trace_(trace),
      on_step_end_(on_step_end), rng_(Executor::trialSeed(seed, trial)) {
  const double K = m.options.inflate;
  const SceneUncertainty& u = scene_.uncertainty;
  theta_ = K * u.control_cone_deg * std::numbers::pi / 180.0;
  eps_ = K * u.position_sensing;
  delta_ = K * u.force_normal_deg * std::numbers::pi / 180.0;
  visual_px_ = K * u.visual_px;
  speed_ = m.world.speed;
  h_ = w.timestep();
  frame_steps_ = std::max(1, static_cast<int>(std::lround(1.0 / (m.options.camera_rate * h_))));
  max_time_ = m.options.max_time * m.diagonal / speed_;
  f_contact_ = 0.02 * w.gain() * speed_;  // 2 % of a head-on push
  v_stuck_ = 0.004 * speed_;  // below sin(0.5°): the planner's robust margin
  window_ = m.filter_window;  // 10 ms
  record_every_ = std::max(1L, static_cast<long>(0.01 * m.diagonal / (speed_ * h_)));
  trace_every_ = std::max(1L, std::lround(m.options.trace_period / h_));
  w.beginTrial(Executor::trialSeed(seed, trial) ^ 0x9e3779b97f4a7c15ULL);
  marker_only_.edges = false;
  position_bound_ = w.positionErrorBound();
  error_growth_ = w.positionErrorGrowth();
  friction_angle_ = std::atan(u.friction);
}

// Ground truth beside the sensed position of the running step.
void PhysicsTrial::tracePoint() {
  r_.trace.push_back({w_.time(), running_, w_.position(), sensed(),
                      w_.touch().force});
}

void PhysicsTrial::sense() {
  const PlanarTouch t = w_.touch();
  bounds_ = t.bounds;
  forces_.push_back(t.force);
  force_sum_ += t.force;
  const double v = w_.sensedVelocity().norm();
  speeds_.push_back(v);
  speed_sum_ += v;
  if (static_cast<int>(forces_.size()) > window_) {
    force_sum_ -= forces_.front();
    forces_.pop_front();
    speed_sum_ -= speeds_.front();
    speeds_.pop_front();
  }
}

void PhysicsTrial::advance() {
  w_.step(1);
  sense();
  if (!inContact()) contact_since_ = std::nan("");
  else if (std::isnan(contact_since_)) contact_since_ = w_.time();
  if (position_bound_ > 0 && inContact()) calibratePosition();
  ++ticks_;
  if (record_ && ticks_ % record_every_ == 0) r_.path.push_back(w_.position());
  if (trace_ && ticks_ % trace_every_ == 0) tracePoint();
}

Vec2 PhysicsTrial::filteredForce() const {
  return Vec2(force_sum_ / double(std::max<std::size_t>(forces_.size(), 1)));
}

// The position sensor calibrated on contacts, in a world whose own position sensing is off
// (ExecutionWorld::positionErrorBound: the arm's wrong kinematic model). Resting on an
// obstacle edge, the reference point lies the sphere's radius off the edge's line along its
// outward normal, so the reading's component along that normal is known. The edge is the one
// whose normal lies within 3° plus the friction angle of the sensed force (the force of a
// frictionless contact lies along it; 3° for the sensor frame's error) and whose segment
// passes within the error bound of the calibrated reading; where edges of different lines
// qualify (a corner, faces closer together than the bound), nothing is corrected. The
// offset's component along the edge is kept. On a frictionless edge the same contact
// calibrates the force sensor's frame (the force lies along the normal: the angle between
// them is the frame's error, as calibrateOnContact at a contact step's end), once the contact
// has lasted twice the force filter's window (the impact's spike is over) and until twice
// the world's response time, a fiftieth of the angle a step (the filtered force holds the
// last 10 ms of readings, turned by the earlier corrections), ±3° in all. Not later: sliding
// into a corner at sin(0.5°) of |v*|, the corner's second edge pushes so gently at first
// that the force turns from the first edge's normal by hundredths of a degree per second,
// and a calibration that followed it turned fig3's frame by 90° (the arm climbed the
// block's side). While it turns the frame by more than 0.1° the admittance's answer is
// changing, and sticking is not sensed (as after a new command). Sliding along the edge,
// the command's tangential part is what moves the robot, and a sensor frame turned by ψ
// adds |v*| sin ψ to it through the admittance (the arm's wrong Jacobian turns the command
// and the admittance's answer alike, and the surface takes the normal part: to first order
// only ψ is left): fig3's force-only slide toward the block at 0.5° (the planner's margin)
// ran the wrong way where ψ exceeded 0.5° (trials 5 and 14: 0.79° and 0.94°), and stopped
// as stuck where it nearly cancelled it (trial 9: 0.41°).
void PhysicsTrial::calibratePosition() {
  const Vec2 f = filteredForce().normalized();
  const double cos_tol = std::cos(3.0 * std::numbers::pi / 180.0 + friction_angle_);
  const Vec2 x = calibrated();
  const ContactEdge* found = nullptr;
  double gap = 0.0;
  for (const ContactEdge& e : m_.contact_edges) {
    if (e.n.dot(f) < cos_tol) continue;
    const double len = (e.b - e.a).norm();
    const double along = (x - e.a).dot(e.b - e.a) / len;
    const double g = e.n.dot(x - e.a) - m_.world.robot_radius;
    if (along < -position_bound_ || along > len + position_bound_ || std::abs(g) > position_bound_)
      continue;
    const bool collinear = found && found->n.dot(e.n) > 1.0 - 1e-9 &&
                           std::abs(e.n.dot(e.a - found->a)) < 1e-9 * m_.diagonal;
    if (found && !collinear) return;  // ambiguous
    found = &e;
    gap = g;
  }
  if (!found) return;
  const double turn = std::atan2(cross2(found->n, f), found->n.dot(f));
  const double age = w_.time() - contact_since_, max_turn = 3.0 * std::numbers::pi / 180.0;
  if (scene_.uncertainty.friction == 0.0 && age >= 2 * window_ * h_ &&
      age <= 2 * w_.responseTime() && std::abs(turn) < max_turn) {
    const double step = std::clamp(0.02 * turn, -max_turn - frame_turn_, max_turn - frame_turn_);
    w_.calibrateForceFrame(step);
    frame_turn_ += step;
    if (std::abs(turn) > 0.1 * std::numbers::pi / 180.0) frame_turned_at_ = w_.time();
  }
  // Corrected along n, keeping the component measured along another normal, if any.
  const double cos30 = std::cos(std::numbers::pi / 6);
  Vec2 change = gap * found->n;
  std::erase_if(calibrations_, [&](const Calibration& c) { return std::abs(c.n.dot(found->n)) >= cos30; });
  if (!calibrations_.empty()) {
    const Vec2 keep = rotateCcw90(calibrations_.front().n);  // moves nothing along it
    change = gap / found->n.dot(keep) * keep;
  }
  offset_ += change;
  calibrations_.push_back({found->n, calibrated()});
}

// What the calibration leaves of the world's position error along `normal` here: the
// error's growth times the distance moved since the reading was last corrected along a
// normal within 30° of it; 0 where it never was (the plan's ε is then all the executor
// knows of).
double PhysicsTrial::residualError(const Vec2& normal) const {
  double r = 0.0;
  for (const Calibration& c : calibrations_)
    if (std::abs(c.n.dot(normal)) >= std::cos(std::numbers::pi / 6))
      r = std::max(r, error_growth_ * (calibrated() - c.at).norm());
  return r;
}

bool PhysicsTrial::stuck() const {
  return static_cast<int>(speeds_.size()) >= window_ &&
         speed_sum_ / double(speeds_.size()) < v_stuck_;
}

// A frame with the robot is read for P̂ alone; the edges come from the frame without it.
LineReading PhysicsTrial::measure(bool with_robot) {
  exposure_ = w_.senseLine(image_, with_robot);
  return with_robot ? readLineImage(*model_camera_, image_, marker_only_)
                    : readLineImage(*model_camera_, image_);
}

// The features' images, measured once with the robot hidden (the camera and features are
// static), from a rendered frame; predicted from the calibrated camera otherwise.
const LineReading& PhysicsTrial::measureFeatures() {
  if (!rendered_ || features_measured_) return empty_;
  empty_ = measure(false);
  std::vector<double> vertices;
  if (!m_.options.calibrated_camera)
    for (const SceneObstacle& o : scene_.obstacles)
      for (const Vec2& v : o.polygon)
        if (const auto px = model_camera_->projectToPixel(v)) vertices.push_back(*px);
  for (std::size_t f = 0; f < feature_px_.size(); ++f) {
    if (!std::isfinite(feature_px_[f])) continue;
    // Registered on the vertices near the feature's image: the shift varies across the
    // image with depth (parallax of the centre's error).
    std::vector<double> near;
    for (const double v : vertices)
      if (std::abs(v - feature_px_[f]) < 2 * kMaxShift) near.push_back(v);
    const double shift = near.empty() ? 0.0 : imageShift(empty_, near);
    feature_px_[f] = measureFeature(empty_, feature_px_[f] + shift).value_or(feature_px_[f] + shift);
  }
  features_measured_ = true;
  return empty_;
}

bool PhysicsTrial::readMarker(MarkerTrack& track, double eta) {  // false: P̂ lost
  track.px.reset();
  if (rendered_) {
    track.px = measure(true).marker_px;
  } else if (const auto p = m_.camera->projectToPixel(w_.position() + scene_.robot.point)) {
    track.px = *p + eta;
  }
  track.missing = track.px ? 0 : track.missing + 1;
  return track.missing <= kMissingFrames;
}

std::string PhysicsTrial::report(const std::string& what) const {
  return "step " + std::to_string(running_) + " " + what + " (sensed position " +
         format(sensed()) + seen_ + ")";
}

bool PhysicsTrial::overBudget(StepEnd& end) const {
  if (w_.time() - t0_ <= max_time_) return false;
  end.reason = FailureReason::kBudget;
  end.why = "ran out of its time budget at " + format(w_.position());
  return true;
}

bool PhysicsTrial::atBounds(StepEnd& end) const {
  if (!bounds_) return false;
  end.reason = FailureReason::kBounds;
  end.why = "touched the workspace bounds at " + format(w_.position());
  return true;
}

TrialResult PhysicsTrial::run() {
  TrialResult r = runSteps();
  r.figures = w_.trialFigures();
  return r;
}

TrialResult PhysicsTrial::runSteps() {
  const Vec2 start = m_.model.startCentre() + rng_.inDisc(m_.model.startRadius(), 0.2);
  w_.place(start);
  w_.step(1);
  if (const PlanarTouch touch = w_.touch(); touch.obstacle || touch.bounds) {
    // Not free: in the physics world the robot's body overlaps an obstacle.
    if (trace_) r_.trace.push_back({w_.time(), 0, start, w_.sensedPosition(), touch.force});
    return r_.failed(1, FailureReason::kStartNotFree, start, start,
                     "the start " + format(start) + " is not in free space (the robot touches an obstacle)");
  }
  if (record_) r_.path.push_back(start);
  if (trace_) tracePoint();
  if (on_step_end_) (*on_step_end_)(trial_, 0, true, w_);
  // The controller's camera model: the world's own belief (a camera known to 1 cm / 1°), or
  // the scene's camera.
  believed_ = w_.cameraModel();
  model_camera_ = believed_ ? &*believed_ : (m_.camera ? &*m_.camera : nullptr);
  predicted_features_ = m_.feature_px;
  if (believed_)
    for (std::size_t f = 0; f < scene_.features.size(); ++f)
      predicted_features_[f] = believed_->projectToPixel(scene_.features[f].point).value_or(std::nan(""));
  feature_px_ = predicted_features_;
  rendered_ = m_.options.rendered && m_.camera.has_value();
  for (std::size_t k = 0; k < m_.plan.steps.size(); ++k) {
    const PlanStep& s = m_.plan.steps[k];
    running_ = static_cast<int>(k + 1);
    step_error_ = rng_.inDisc(eps_, 0.3);  // position sensing error of this step
    t0_ = w_.time();
    seen_.clear();
    const StepEnd end = s.action == PlanStep::Action::kMove           ? move(s, k)
                        : s.action == PlanStep::Action::kAlongSurface ? alongSurface(s)
                                                                      : visionForce(s);
    if (!finishStep(k, end)) return r_;
  }
  const Vec2 x = w_.position();
  if (!m_.model.inGoal(x, m_.slack))
    return r_.failed(static_cast<int>(m_.plan.steps.size()), FailureReason::kMissedGoal, x, x,
                     "the last step ended at " + format(x) + ", in its expected set but not in the goal");
  r_.success = true;
  r_.point = x;
  r_.sensed = x;
  if (record_) r_.path.push_back(x);
  return r_;
}

// After a step: the checks on the simulator's ground truth (false: the trial failed).
bool PhysicsTrial::finishStep(std::size_t k, const StepEnd& end) {
  const PlanStep& s = m_.plan.steps[k];
  if (end.done && s.action == PlanStep::Action::kMove && s.stop == StopOn::kContact &&
      scene_.uncertainty.friction == 0.0)
    calibrateOnContact(w_, s, filteredForce(), f_contact_);
  const Vec2 x = w_.position();
  if (record_) r_.step_ends.push_back(x);
  const bool in_set = end.done && m_.model.inTerminalSet(static_cast<int>(k), x, m_.slack);
  if (trace_) tracePoint();
  if (on_step_end_) (*on_step_end_)(trial_, running_, in_set, w_);
  // What the executor sensed: the world's own reading (the arm's model) plus the step's error.
  const Vec2 sensed = this->sensed();
  if (!end.done) {
    r_.failed(running_, end.reason, x, sensed, report(end.why));
    return false;
  }
  if (!in_set) {
    r_.failed(running_, FailureReason::kOutsideExpected, x, sensed,
              report("ended at " + format(x) + ", " +
                     format(m_.model.distanceToTerminalSet(static_cast<int>(k), x)) +
                     " from its expected set"));
    return false;
  }
  return true;
}

// A guarded move: the commanded direction turned by the trial's cone policy until the
// step's predicate holds on sensed data.
StepEnd PhysicsTrial::move(const PlanStep& s, std::size_t k) {
  MoveState st;
  st.policy = drawPolicy(rng_, theta_, m_.diagonal / speed_);
  seen_ = ", policy " + st.policy.kind;
  // Normal condition: the sensed normal rotated by an error in [−Kδ, Kδ].
  st.normal_error = rng_.symmetric(delta_, 0.3);
  if (s.stop == StopOn::kCrossing) {
    st.feature = featureIndex(scene_, s.stop_surface);
    VISCON_CHECK(st.feature >= 0 && m_.camera, "a crossing of an unknown surface");
    measureFeatures();
    if (!rendered_) st.eta = rng_.symmetric(visual_px_, 0.3);
  }
  st.v0 = s.velocity.normalized();
  // The release detector starts with the force sensed so far.
  if (s.stop == StopOn::kRelease) st.release.emplace(f_contact_, m_.release_window[k], forces_);
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    const double t = w_.time() - t0_;
    w_.command(speed_ * rotated(st.v0, st.policy.at(t)));
    if (s.stop == StopOn::kCrossing && rendered_ && w_.rewindable() && ticks_ % frame_steps_ == 0) {
      w_.saveState();
      st.frame_state = true;
    }
    advance();
    if (atBounds(end)) break;
    if (!inContact()) st.contact_since = std::nan("");
    else if (std::isnan(st.contact_since)) st.contact_since = w_.time();
    end.done = moveStops(s, st, t);
    if (!end.done && s.stop != StopOn::kStick && inContact() && stuck() &&
        w_.time() - t0_ > st.policy.lastSwitch() + std::max(0.1, w_.responseTime())) {
      end.reason = FailureReason::kStuck;
      end.why = "stuck at " + format(w_.position());
      break;
    }
  }
  return end;
}

// The guarded move's stop predicate after one physics step commanded at step time t.
bool PhysicsTrial::moveStops(const PlanStep& s, MoveState& st, double t) {
  switch (s.stop) {
    case StopOn::kContact: {
      if (!inContact()) return false;
      if (s.stop_normal.isZero()) return true;
      const Vec2 n = rotated(filteredForce().normalized(), st.normal_error);
      const double angle = std::acos(std::clamp(n.dot(s.stop_normal.normalized()), -1.0, 1.0));
      return angle <= s.stop_normal_cone;
    }
    case StopOn::kStick:
      // Not while the robot's velocity is still settling on a new direction: a speed
      // passing through zero on its way from the last command to this one, or from the
      // rebound of landing on a surface to the slide along it, is not sticking (an arm
      // takes w.responseTime() to get there).
      return inContact() && stuck() && st.policy.sinceChange(t) >= w_.responseTime() &&
             w_.time() - st.contact_since >= w_.responseTime() &&
             w_.time() - frame_turned_at_ >= w_.responseTime();
    case StopOn::kRegion:
      return ticks_ % 4 == 0 && inRegion(s, sensed());
    case StopOn::kRelease:
      return st.release->update(forces_.back());
    case StopOn::kCrossing:
      return crossingStops(st);
  }
  return false;
}

// A position stop's predicate: the sensed position in the region, and at least the
// calibration's residual error across each of its edges (residualError along the edge's
// normal) inside it, so that the true position is in the region too.
bool PhysicsTrial::inRegion(const PlanStep& s, const Vec2& x) const {
  if (!s.stop_region.contains(x)) return false;
  if (calibrations_.empty()) return true;
  for (const Segment& e : m_.region_edges[static_cast<std::size_t>(running_ - 1)]) {
    const Vec2 d = e.b - e.a;
    if (d.norm() == 0.0) continue;
    if (distanceToSegment(x, e) < residualError(rotateCcw90(Vec2(d.normalized())))) return false;
  }
  return true;
}

// P̂'s offset from the crossing's feature in a new frame.
Witness PhysicsTrial::witness(MoveState& st) {
  Witness out;
  const double fpx = feature_px_[static_cast<std::size_t>(st.feature)];
  if (!rendered_) {
    if (const auto p = m_.camera->projectToPixel(w_.position() + scene_.robot.point))
      out.value = *p + st.eta - fpx;
    return out;
  }
  const LineReading reading = measure(true);
  if (!reading.marker_px) {
    out.vanished =
        std::isfinite(st.last_marker) && std::abs(st.last_marker - fpx) < st.last_halfwidth + 2.0;
    out.lost = !out.vanished;
    return out;
  }
  st.last_marker = *reading.marker_px;
  st.last_halfwidth = 0.5 * reading.marker_coverage;
  out.value = *reading.marker_px - fpx;
  return out;
}

// A visual crossing, at a camera frame: a sign change of the witness or P̂ vanishing next
// to the feature between two frames.
bool PhysicsTrial::crossingStops(MoveState& st) {
  if (std::isfinite(st.stop_at) && w_.time() >= st.stop_at)
    return true;  // the crossing predicted from the last two frames
  if (rendered_ && ticks_ % frame_steps_ != 0) return false;
  const double prev_exposure = st.last_exposure;
  const Witness now = witness(st);
  st.last_exposure = exposure_;
  const bool visible_before = st.was_visible;
  st.was_visible = std::isfinite(now.value);
  if (std::isnan(st.last_w)) {
    st.last_w = now.value;
    st.last_w_exposure = exposure_;
    return false;
  }
  const bool frame_crossed = crossed(st.last_w, now);
  if (rendered_ && !w_.rewindable()) {
    // The camera's frame interval is not a whole number of physics steps: now and then the
    // executor reads a frame it has read already, which says nothing new (and would cancel
    // a predicted crossing: two frames of one exposure).
    if (exposure_ <= prev_exposure) return false;
    // No rolling back: a crossing seen in a (late) frame ends the step now; one that the
    // last two frames' image motion puts before the next frame ends it at that instant (a
    // witness extrapolated linearly in time).
    if (frame_crossed) return true;
    if (std::isfinite(now.value)) {
      st.stop_at = predictedCrossing(st.last_w, st.last_w_exposure, now.value, exposure_,
                                     w_.time() + 1.5 * frame_steps_ * h_);
      st.last_w = now.value;
      st.last_w_exposure = exposure_;
    }
    return false;
  }
  // A sign change or a disappearance next to the feature between two frames, or P̂ lost
  // since the last frame (it may have vanished behind the feature within the frame
  // interval): localise by restoring the earlier frame's state and stepping one physics
  // step at a time, rendering each.
  if (frame_crossed || (rendered_ && now.lost && visible_before))
    return localiseCrossing(st, frame_crossed);
  if (std::isfinite(now.value)) st.last_w = now.value;
  return false;
}

// Back to the last frame's state, then one physics step and one frame at a time until the
// witness crosses (a witness function: never a frame late).
bool PhysicsTrial::localiseCrossing(MoveState& st, bool frame_crossed) {
  if (!rendered_ || !st.frame_state) return true;
  const double before = st.last_w;
  w_.restoreState();
  for (int i = 0; i < frame_steps_; ++i) {
    w_.command(speed_ * rotated(st.v0, st.policy.at(w_.time() - t0_)));
    w_.step(1);
    const Witness sub = witness(st);
    if (crossed(before, sub)) return true;
    if (sub.lost) break;  // lost elsewhere: go on from here
  }
  return frame_crossed;
}

// Where P̂ is across a Type II step's target ray (the ray of the pixel the servo holds P̂'s
// image at), reckoned from the joints between fixes of P̂ on a known ray: the crossing that
// started the step (P̂ on the feature's ray), or a frame that saw P̂ (on its pixel's ray, at
// the exposure's instant, whose reading is kept for a second). Over the centimetres between
// fixes the reading's error changes by its growth (5 % on the arm) of the distance, where
// its absolute error (centimetres on the arm) would swamp the offset. A frame late, or with
// P̂ hidden behind the feature's corner right after the crossing (the arm carries on along
// the crossing step's direction for its response time: 0.009 across friction_vision's ray),
// the image says nothing; the joints still do.
namespace {
class CrossTrack {
 public:
  // The target ray is that of target_px; the feature's own ray, that of base_px, lies on
  // the hidden side of it.
  CrossTrack(const Camera2D& cam, double target_px, double base_px)
      : cam_(cam), direction_(cam.rayDirection(cam.fromPixel(target_px))),
        normal_(rotateCcw90(direction_)) {
    if (normal_.dot(cam.rayDirection(cam.fromPixel(base_px))) > 0) normal_ = -normal_;
  }
  // The unit normal of the target ray toward the clear side: the error's direction.
  const Vec2& normal() const { return normal_; }
  void record(double t, const Vec2& p) {
    history_.emplace_back(t, p);
    while (history_.front().first < t - 1.0) history_.pop_front();
  }
  // What the joints read at time t (the history's last reading by then).
  std::optional<Vec2> at(double t) const {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->first <= t + 1e-9) return it->second;
    return std::nullopt;
  }
  // P̂ on the ray of pixel `px` at time t, where the joints read `p` (at t from the history
  // when not given).
  void fix(double t, double px, std::optional<Vec2> p = std::nullopt) {
    if (!p) p = at(t);
    if (!p) return;
    anchor_ = *p;
    anchor_error_ = offset(px, *p);
  }
  // The signed distance from the target ray, at p's depth, of the ray of pixel px.
  double offset(double px, const Vec2& p) const {
    return (p - cam_.centre()).norm() * normal_.dot(cam_.rayDirection(cam_.fromPixel(px)));
  }
  // The signed distance of P̂ from the target ray along normal() where the joints read p.
  std::optional<double> error(const Vec2& p) const {
    if (!anchor_) return std::nullopt;
    return anchor_error_ + normal_.dot(p - *anchor_);
  }

 private:
  const Camera2D& cam_;
  Vec2 direction_, normal_;
  std::deque<std::pair<double, Vec2>> history_;
  std::optional<Vec2> anchor_;
  double anchor_error_ = 0.0;
};
}  // namespace

// Type II: hold P̂'s image at the feature's image while moving along the ray.
StepEnd PhysicsTrial::alongSurface(const PlanStep& s) {
  const int feature = featureIndex(scene_, s.surface);
  VISCON_CHECK(feature >= 0 && m_.camera, "Type II along an unknown surface");
  const double eta = rendered_ ? 0.0 : rng_.symmetric(visual_px_, 0.3);
  const Camera2D& cam = *model_camera_;
  // The servo holds P̂'s image inside the resolution band, 0.8 visual_px to the side whose
  // projection ray runs further before it meets an obstacle: the surface passes its
  // feature's corner, and a robot of any size would catch on it if the image were held on
  // the corner's own ray.
  const double base_px = feature_px_[static_cast<std::size_t>(feature)];
  const auto reach = [&](double px) {
    const Vec2 d = cam.rayDirection(cam.fromPixel(px));
    const auto hit = m_.obstacles.shoot(cam.centre(), d);
    return hit ? hit->t : std::numeric_limits<double>::infinity();
  };
  const double side = 0.8 * scene_.uncertainty.visual_px * m_.pixel_ratio;
  const double target_px =
      reach(base_px + side) >= reach(base_px - side) ? base_px + side : base_px - side;
  Vec2 correction = Vec2::Zero();
  MarkerTrack track;
  CrossTrack across(cam, target_px, base_px);
  const bool lags = w_.responseTime() > 0;
  const std::size_t k = static_cast<std::size_t>(running_ - 1);
  if (k > 0 && m_.plan.steps[k - 1].stop == StopOn::kCrossing && m_.plan.steps[k - 1].stop_surface == s.surface)
    across.fix(w_.time(), base_px, calibrated() + scene_.robot.point);  // P̂ on the feature's ray
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    if (lags) across.record(w_.time(), calibrated() + scene_.robot.point);
    if (ticks_ % frame_steps_ == 0) {
      if (!readMarker(track, eta)) {
        end.reason = FailureReason::kOutOfView;
        end.why = "lost P̂'s image at " + format(w_.position());
        break;
      }
      if (track.fresh()) {
        // Image error (metres on the image line) → a world correction ⊥ K at the depth of
        // the sensed position.
        const Vec2 sensed = this->sensed() + scene_.robot.point;
        const Projection pr = cam.project(sensed);
        const double err = cam.fromPixel(target_px) - cam.fromPixel(*track.px);
        correction = pr.ok() ? cam.correction(pr.image, err, m_.options.servo_gain) : Vec2::Zero();
        across.fix(exposure_, *track.px);
      } else if (const auto p = across.at(exposure_); p && lags) {
        // Not seen where the joints put P̂ clear of the feature's ray: it is behind it.
        if (const auto e = across.error(*p); e && *e > across.offset(base_px, *p))
          across.fix(exposure_, base_px);
      }
    }
    // P̂ hidden (behind the feature's corner, on the side the servo keeps it off): its
    // offset from the target ray reckoned from the joints since the last fix, nulled by a
    // PD law on the world's response time T (a world that lags: the arm): k_p = 4 / T, and
    // the sensed velocity across the ray cancelled (k_d = 1). Through the arm's 30 ms command
    // filter τ the error's poles are then real, τ s² + 2 s + k_p = 0: −12 and −54 /s,
    // where the image servo's 4 /s (held down by the camera's latency) took 0.3 s, the ten
    // frames P̂ may stay hidden, to bring it back from friction_vision's 0.009.
    if (!track.px && lags)
      if (const auto e = across.error(calibrated() + scene_.robot.point))
        correction = -(4.0 / w_.responseTime() * *e + across.normal().dot(w_.sensedVelocity())) *
                     across.normal();
    Vec2 dir = cam.rayDirection(cam.fromPixel(target_px));
    if (s.toward_camera) dir = -dir;
    w_.command(speed_ * dir + correction);
    advance();
    if (atBounds(end)) break;
    if (inContact()) end.done = true;
  }
  return end;
}

// Goal-driven vision + force (paper §5): push into the sensed normal, slide along the
// tangent toward the goal's image, stop (stick) where the image error vanishes.
StepEnd PhysicsTrial::visionForce(const PlanStep& s) {
  const Camera2D& cam = *model_camera_;
  // Done once P̂'s image is inside the goal's image interval (the pixels on the goal segment
  // for every allowed camera pose) by the image's error bound, visual_px in this image's
  // pixels; when that interval is empty, within a quarter pixel of its target. The servo
  // need not null the error: with friction μ its command stalls where gain × distance <
  // μ |v_n| (9 mm short with the arm's gain of 4 /s).
  const GoalImage goal = goalImage(m_, cam, s.expected_segments.front(), predicted_features_,
                                   feature_px_, [this]() -> const LineReading& { return measureFeatures(); });
  const double margin = visual_px_ * m_.pixel_ratio;
  const double tolerance = std::max(0.25, 0.5 * (goal.hi - goal.lo) - margin);
  const double eta = rendered_ ? 0.0 : rng_.symmetric(visual_px_, 0.3);
  const double tilt = std::abs(rng_.symmetric(theta_, 0.3));
  double tangential = 0.0;
  int lost = 0;
  Vec2 normal = filteredForce().norm() > 0 ? Vec2(filteredForce().normalized()) : Vec2(0, 1);
  MarkerTrack track;
  bool converged = false;  // the last image error measured is within the tolerance
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    const Vec2 f = filteredForce();
    // Contact lost for longer than the force filter's window, once the world has had its
    // response time to settle on this step's push (an arm landing at |v*| rebounds off the
    // surface for up to tens of milliseconds as the push begins).
    lost = f.norm() <= f_contact_ ? lost + 1 : 0;
    if (lost > window_ && w_.time() - t0_ >= w_.responseTime()) {
      end.reason = FailureReason::kLostContact;
      end.why = "lost the contact at " + format(w_.position());
      break;
    }
    // The last normal sensed in contact: a force under the contact threshold is noise, and
    // pushing "into" it would throw the tool off the surface.
    if (f.norm() > f_contact_) normal = f.normalized();
    const Vec2 t = rotateCcw90(normal);
    if (ticks_ % frame_steps_ == 0) {
      if (!readMarker(track, eta)) {
        end.reason = FailureReason::kOutOfView;
        end.why = "P̂ left the field of view at " + format(w_.position());
        break;
      }
      if (track.fresh()) {
        // dX'_I/ds along t at the sensed position: the image Jacobian.
        const Vec2 sensed = this->sensed() + scene_.robot.point;
        const double err = cam.fromPixel(goal.target) - cam.fromPixel(*track.px);
        const double dj = (cam.imageJacobian(sensed) * t)(0, 0);
        tangential = std::abs(dj) > 1e-12
                         ? std::clamp(m_.options.servo_gain * err / dj, -speed_, speed_)
                         : 0.0;
        converged = std::abs(*track.px - goal.target) < tolerance;
        if (converged) tangential = 0.0;
      }
    }
    // The force controller pushes into the contact, tilted by the control error.
    const Vec2 push = -rotated(normal, tangential >= 0 ? -tilt : tilt);
    w_.command(kVisionForcePush * speed_ * push + tangential * t);
    advance();
    if (atBounds(end)) break;
    if (converged && inContact() && stuck()) end.done = true;
  }
  return end;
}

TrialResult PhysicsExecutor::runTrial(ExecutionWorld& w, std::uint64_t seed, std::uint64_t trial,
                                      bool record, bool trace,
                                      const StepEndHook* on_step_end) const {
  return PhysicsTrial(*impl_, w, seed, trial, record, trace, on_step_end).run();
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
