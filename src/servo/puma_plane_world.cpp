// The PUMA 560 carrying a planar scene's P̂: the work cell's MJCF, the arm's controller
// (admittance, plane and orientation hold, damped least squares on the wrong model) and its
// sensors (joints, frames with latency, the wrist force/torque sensor).
#include "viscon/servo/puma_plane_world.h"

#include <mujoco/mujoco.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>
#include <sstream>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/physics/mujoco_simulation.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/planar_world.h"
#include "viscon/robot/puma560.h"
#include "viscon/sim/line_image.h"
#include "viscon/vision/marker_extractor.h"

namespace viscon {

namespace {

using physics::Frame;
using physics::ObjectKind;
using physics::Simulation;

constexpr double kToolLength = 0.1;  // P̂ on the tool's z axis, metres from the flange
constexpr double kForceFilter = 0.005;  // s, the admittance's force filter

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Vec3& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

// One frame in flight from the camera to the controller.
struct Pending {
  double exposure = 0;
  LineImage line;
  std::optional<Vec2> marker;  // P̂'s image (u, v), pixels
};

// The nominal 640×480 camera of the scene camera: its centre and look direction in the
// plane, I in the plane, J along ±n, the scene's horizontal field of view (width / d_f),
// square pixels; focal length and sensor scaled with the scene.
Camera cellCamera(const Scene& scene, const ScenePuma& p, int width, int height) {
  const Camera2D c = sceneCamera(scene);
  const Vec3 centre = p.toWorld(c.centre());
  const Vec3 K = (c.axisK().x() * p.x_axis + c.axisK().y() * p.y_axis).normalized();
  const Vec3 I = (c.axisI().x() * p.x_axis + c.axisI().y() * p.y_axis).normalized();
  const Vec3 J = K.cross(I);
  Mat3 R;
  R << I, J, K;
  const double w = scene.camera->width * p.scale;
  const Sensor s = Sensor::fromSize(w, w * height / width, width, height);
  return Camera::fromCentre(centre, R, scene.camera->focal_length * p.scale, s);
}

// A prism of a convex polygon (scene coordinates) across the plane, as MJCF mesh vertices.
std::string prismVertices(const ScenePuma& p, const std::vector<Vec2>& poly, double half) {
  std::string out;
  for (const double side : {-half, half})
    for (const Vec2& v : poly) out += vec(p.toWorld(v) + side * p.normal()) + " ";
  return out;
}

// The convex pieces of a scene polygon: itself when convex, else its ear-clipped triangles.
std::vector<std::vector<Vec2>> convexPieces(const std::vector<Vec2>& poly) {
  bool convex = true;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[(i + 1) % n] - poly[i], b = poly[(i + 2) % n] - poly[(i + 1) % n];
    if (a.x() * b.y() - a.y() * b.x() < 0) convex = false;
  }
  if (convex) return {poly};
  std::vector<std::vector<Vec2>> out;
  for (const auto& t : physics::triangulate(poly))
    out.push_back({poly[static_cast<std::size_t>(t[0])], poly[static_cast<std::size_t>(t[1])],
                   poly[static_cast<std::size_t>(t[2])]});
  return out;
}

}  // namespace

bool PumaPlaneOptions::isValid(std::string* why) const {
  const auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (!(std::isfinite(speed) && speed >= 0)) return bad("speed must be finite and >= 0");
  if (!(std::isfinite(marker_radius) && marker_radius >= 0))
    return bad("marker_radius must be finite and >= 0");
  if (!(std::isfinite(push_force) && push_force > 0)) return bad("push_force must be > 0");
  if (!(std::isfinite(command_filter) && command_filter >= 0))
    return bad("command_filter must be finite and >= 0");
  if (!(std::isfinite(plane_gain) && plane_gain >= 0)) return bad("plane_gain must be >= 0");
  if (!(std::isfinite(orientation_gain) && orientation_gain >= 0))
    return bad("orientation_gain must be >= 0");
  if (!(extrusion > 0 && extrusion < 0.8 * kToolLength))
    return bad("extrusion must be in (0, 0.08) m: less than the tool's length");
  if (!model_error.isValid(why) || !dls.isValid(why)) return false;
  try {
    world.validate();
  } catch (const InputError& e) {
    return bad(e.what());
  }
  return true;
}

double pumaMarkerRadius(const Scene& scene, int image_width) {
  const double diagonal = std::hypot(scene.bounds.width(), scene.bounds.height());
  if (!scene.camera) return 2e-3 * diagonal;
  // defaultRobotRadius's image is 0.9 scene-camera pixels wide at the farthest depth; the
  // arm's marker is kPumaMarkerPixels of the cell camera's (image_width over the same width).
  const double cell_per_scene_pixel = double(scene.camera->pixels) / image_width;
  const double r = physics::defaultRobotRadius(scene) * (kPumaMarkerPixels / 0.9) * cell_per_scene_pixel;
  return std::clamp(r, 1e-4 * diagonal, 2e-3 * diagonal);
}

double pumaMarkerRadius(const Scene& scene, const Plan& plan, int image_width) {
  double r = pumaMarkerRadius(scene, image_width);
  if (!scene.camera) return r;
  const Camera2D cam = sceneCamera(scene);
  const double pixel = scene.camera->width / scene.camera->pixels;
  for (const PlanStep& s : plan.steps) {
    if (s.action != PlanStep::Action::kAlongSurface) continue;
    for (const SceneFeature& f : scene.features)
      if (f.name == s.surface) {
        const double offset = 0.8 * scene.uncertainty.visual_px * pixel *
                              std::abs(cam.depth(f.point)) / cam.focalLength();
        r = std::min(r, 0.8 * offset);
      }
  }
  return r;
}

PumaPlaneOptions pumaOptionsFor(const Scene& scene, const Plan& plan) {
  PumaPlaneOptions o;
  o.marker_radius = pumaMarkerRadius(scene, plan, o.world.width);
  return o;
}

struct PumaPlaneWorld::Impl {
  Scene scene;
  ScenePuma plane;
  PumaPlaneOptions options;
  DhChain arm = puma560::model();  // the true arm
  DhChain model = puma560::model();  // the controller's
  Vec3 point_in_tool = Vec3(0, 0, kToolLength);
  std::optional<Camera> camera;        // the true camera (the scene's)
  std::optional<Camera> model_camera;  // the controller's belief: 1 cm / 1° off
  std::string mjcf;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<physics::OffscreenRenderer> renderer;
  DampedLeastSquares dls;
  Mat3 tool_rotation = Mat3::Identity();  // the tool's fixed orientation in the cell
  JointVector home = JointVector::Zero();
  int camera_id = -1, site = -1, tip = -1, servo = 0, force_adr = 0;
  std::vector<char> is_bound;
  std::vector<int> arm_geoms;
  double speed = 0, damping_b = 0, marker_radius = 0;
  mutable KinematicsWorkspace ws{puma560::model()};
  // Trial state.
  JointVector q_ref = JointVector::Zero(), qdot = JointVector::Zero();
  Vec2 v_cmd = Vec2::Zero();
  Vec2 v_shaped = Vec2::Zero();  // v_cmd through the command filter
  Mat3 hold = Mat3::Identity();  // the model's tool orientation to hold
  Vec3 plane_correction = Vec3::Zero();
  Vec3 force_filtered = Vec3::Zero();
  double force_turn = 0.0;  // the executor's correction of the force frame, radians
  std::deque<Pending> in_flight;
  Pending delivered;
  double next_frame = 0;
  std::optional<Vec2> last_marker;
  Frame frame;
  PumaTrialFigures figures;
  double error_bound = 0, error_growth = 0;  // positionErrorBound, positionErrorGrowth

  Impl(const Scene& s, const PumaPlaneOptions& o) : scene(s), plane(s.puma.value_or(ScenePuma{})), options(o), dls(o.dls) {}
  void buildModel();
  void writeCell(std::ostringstream& out) const;
  void expose();
  void control();
  Vec3 sensedForce() const;
};

void PumaPlaneWorld::Impl::writeCell(std::ostringstream& out) const {
  const double mu = scene.uncertainty.friction;
  const std::string contact = std::string("condim=\"") + (mu > 0 ? "3" : "1") + "\" friction=\"" +
                              num(mu) + " 0 0\" solref=\"0.004 1\" solimp=\"0.99 0.999 0.0001 0.5 2\"";
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const auto pieces = convexPieces(scene.obstacles[o].polygon);
    for (std::size_t k = 0; k < pieces.size(); ++k)
      out << "    <geom name=\"obstacle" << o << "_" << k << "\" type=\"mesh\" mesh=\"obstacle" << o
          << "_" << k << "\" material=\"obstacle\" contype=\"1\" conaffinity=\"1\" " << contact
          << "/>\n";
  }
  // The bounds: four invisible walls just outside, across the plane.
  const SceneBounds& b = scene.bounds;
  const double t = 0.1 * std::hypot(b.width(), b.height());
  const auto wall = [&](const char* name, Vec2 lo, Vec2 hi) {
    const Vec3 c = plane.toWorld(0.5 * (lo + hi));
    const Vec2 half = 0.5 * (hi - lo) * plane.scale;
    Mat3 R;
    R << plane.x_axis, plane.y_axis, plane.normal();
    const Eigen::Quaterniond q(R);
    out << "    <geom name=\"" << name << "\" type=\"box\" group=\"3\" rgba=\"0 0 0 0\" pos=\""
        << vec(c) << "\" quat=\"" << num(q.w()) << " " << num(q.x()) << " " << num(q.y()) << " "
        << num(q.z()) << "\" size=\"" << num(half.x()) << " " << num(half.y()) << " "
        << num(options.extrusion) << "\" contype=\"1\" conaffinity=\"1\" " << contact << "/>\n";
  };
  wall("bounds_left", Vec2(b.xmin - 2 * t, b.ymin - 2 * t), Vec2(b.xmin, b.ymax + 2 * t));
  wall("bounds_right", Vec2(b.xmax, b.ymin - 2 * t), Vec2(b.xmax + 2 * t, b.ymax + 2 * t));
  wall("bounds_bottom", Vec2(b.xmin, b.ymin - 2 * t), Vec2(b.xmax, b.ymin));
  wall("bounds_top", Vec2(b.xmin, b.ymax), Vec2(b.xmax, b.ymax + 2 * t));
}

void PumaPlaneWorld::Impl::buildModel() {
  const physics::PumaWorldOptions& w = options.world;
  std::ostringstream out;
  out << "<mujoco model=\"PUMA 560 carrying " << scene.name << "\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <option timestep=\"" << num(w.timestep)
      << "\" gravity=\"0 0 0\" integrator=\"implicit\" cone=\"elliptic\"/>\n"
      << "  <visual>\n    <global offwidth=\"" << w.width << "\" offheight=\"" << w.height
      << "\"/>\n    <quality offsamples=\"" << w.samples << "\" shadowsize=\"0\"/>\n"
      << "    <headlight ambient=\"0.2 0.2 0.2\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
      << "    <map znear=\"0.01\" zfar=\"20\"/>\n  </visual>\n"
      << "  <default>\n    <geom contype=\"0\" conaffinity=\"0\" rgba=\"0.72 0.72 0.75 1\"/>\n"
      << "    <joint type=\"hinge\" axis=\"0 0 1\" limited=\"true\" armature=\"" << num(w.armature)
      << "\" damping=\"0\"/>\n  </default>\n  <asset>\n"
      << "    <material name=\"marker\" rgba=\"1 0 0 1\" emission=\"1\" specular=\"0\" "
         "shininess=\"0\" reflectance=\"0\"/>\n"
      << "    <material name=\"obstacle\" rgba=\"0.8 0.8 0.8 1\" specular=\"0\" shininess=\"0\"/>\n";
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const auto pieces = convexPieces(scene.obstacles[o].polygon);
    for (std::size_t k = 0; k < pieces.size(); ++k)
      out << "    <mesh name=\"obstacle" << o << "_" << k << "\" vertex=\""
          << prismVertices(plane, pieces[k], options.extrusion) << "\"/>\n";
  }
  out << "  </asset>\n  <worldbody>\n";
  if (camera) {
    const Camera& c = *camera;
    const double fovy = 2.0 * std::atan(0.5 * c.sensor().height() / c.focalLength()) * 180.0 / M_PI;
    out << "    <camera name=\"camera\" mode=\"fixed\" pos=\"" << vec(c.centre()) << "\" xyaxes=\""
        << vec(c.axisI()) << " " << vec(c.axisJ()) << "\" fovy=\"" << num(fovy) << "\"/>\n";
    const Vec3 l = (c.axisK() + 0.6 * c.axisI()).normalized();
    out << "    <light directional=\"true\" castshadow=\"false\" pos=\"" << vec(c.centre())
        << "\" dir=\"" << vec(-l) << "\" diffuse=\"0.6 0.6 0.6\" specular=\"0 0 0\"/>\n";
  }
  writeCell(out);
  const double mu = scene.uncertainty.friction;
  out << physics::pumaArmMjcf(arm, point_in_tool, marker_radius * plane.scale,
                              std::string("condim=\"") + (mu > 0 ? "3" : "1") + "\" friction=\"" +
                                  num(mu) + " 0 0\"")
      << "  </worldbody>\n"
      << physics::pumaActuatorMjcf(w.kp, w.kv)
      << "  <sensor>\n    <force name=\"wrist_force\" site=\"wrist\"/>\n  </sensor>\n</mujoco>\n";
  mjcf = out.str();
}

namespace {

// ω that turns rotation `now` toward `want` (both world frame): half the sum of the axes'
// cross products, the small-angle rotation vector of want · nowᵀ.
Vec3 rotationError(const Mat3& want, const Mat3& now) {
  return 0.5 * (now.col(0).cross(want.col(0)) + now.col(1).cross(want.col(1)) +
                now.col(2).cross(want.col(2)));
}

}  // namespace

PumaPlaneWorld::PumaPlaneWorld(const Scene& scene, const PumaPlaneOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("PUMA world options: " + why);
  Impl& m = *impl_;
  if (!scene.robot.isPoint())
    throw InputError("scene '" + scene.name +
                     "': the PUMA carries a point robot (P̂'s sphere on its tool); this scene's "
                     "robot is a polygon");
  const double diagonal = std::hypot(scene.bounds.width(), scene.bounds.height());
  m.speed = options.speed > 0 ? options.speed : 0.1 * diagonal;
  m.marker_radius =
      options.marker_radius > 0 ? options.marker_radius : pumaMarkerRadius(scene, options.world.width);
  // B of the admittance: a head-on push at |v*| (world m/s) reads push_force newtons.
  m.damping_b = options.push_force / (m.speed * m.plane.scale);
  if (scene.camera) m.camera = cellCamera(scene, m.plane, options.world.width, options.world.height);
  // The tool points across the plane, away from the arm's base, its x axis along the
  // scene's −y: P̂ reaches the plane while the arm stays behind it.
  const Vec3 n = m.plane.normal();
  const Vec3 z = m.plane.offPlane(Vec3::Zero()) < 0 ? n : Vec3(-n);
  const Vec3 x = -m.plane.y_axis;
  m.tool_rotation << x, z.cross(x), z;
  m.buildModel();
  m.sim = std::make_unique<Simulation>(m.mjcf, "the PUMA work cell of scene '" + scene.name + "'");
  if (m.camera) m.camera_id = m.sim->id(ObjectKind::kCamera, "camera");
  m.site = m.sim->id(ObjectKind::kSite, "phat");
  m.tip = m.sim->id(ObjectKind::kGeom, "tip");
  m.servo = m.sim->id(ObjectKind::kActuator, "servo_q1");
  const mjModel* model = m.sim->model();
  m.force_adr = model->sensor_adr[mj_name2id(model, mjOBJ_SENSOR, "wrist_force")];
  m.is_bound.assign(static_cast<std::size_t>(model->ngeom), 0);
  for (const char* name : {"bounds_left", "bounds_right", "bounds_bottom", "bounds_top"})
    m.is_bound[static_cast<std::size_t>(m.sim->id(ObjectKind::kGeom, name))] = 1;
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_bodyid[g] != 0) m.arm_geoms.push_back(g);
  const Vec2 centre(0.5 * (scene.bounds.xmin + scene.bounds.xmax),
                    0.5 * (scene.bounds.ymin + scene.bounds.ymax));
  // A seed with the elbow up and the wrist bent, the forearm toward the plane.
  JointVector seed;
  seed << -0.6, 0.4, -2.6, 0.0, -0.8, 0.0;
  std::optional<JointVector> home;
  for (const double q1 : {-0.6, -1.0, -0.3, 0.3})
    for (const double q5 : {-0.8, 0.8}) {
      seed[0] = q1;
      seed[4] = q5;
      if (!home) home = solve(centre, seed);
    }
  if (!home)
    throw InputError("scene '" + scene.name + "': the PUMA cannot reach the centre of the "
                     "scene's bounds " + format(centre) + " (work cell " +
                     format(m.plane.toWorld(centre)) + " m); move puma.origin or reduce puma.scale");
  m.home = *home;
  boundModelError();
  beginTrial(0);
  place(centre);
}

PumaPlaneWorld::~PumaPlaneWorld() = default;

// The model's position error from its tolerances, not a trial's draw (positionErrorBound):
// 64 arms perturbed within PumaPlaneOptions::model_error, each compared with the true arm at
// the reachable points of a 5 × 5 grid over the bounds (the cells' centres). The growth is
// the error's derivative along the plane there: moving P̂ by dp in the plane (the tool's
// orientation held) takes dq = J_true⁻¹ [dp; 0], and the model's reading moves by
// J_model dq, so the error changes by (J_model J_true⁻¹ − I) dp; its largest singular value
// in the plane.
void PumaPlaneWorld::boundModelError() {
  Impl& m = *impl_;
  const SceneBounds& b = m.scene.bounds;
  std::vector<JointVector> grid;
  constexpr int kGrid = 5;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Vec2 q(b.xmin + (i + 0.5) / kGrid * b.width(), b.ymin + (j + 0.5) / kGrid * b.height());
      if (const auto joints = solve(q, m.home)) grid.push_back(*joints);
    }
  std::mt19937_64 rng(0x9e3779b97f4a7c15ULL);
  KinematicsWorkspace true_ws(m.arm);
  const ScenePuma& p = m.plane;
  double bound = 0, growth = 0;
  for (int k = 0; k < 64; ++k) {
    const DhChain model = perturbArm(m.arm, m.options.model_error, rng);
    KinematicsWorkspace ws(model);
    for (const JointVector& q : grid) {
      const PointKinematics t = m.arm.pointKinematics(q, m.point_in_tool, true_ws);
      const PointKinematics e = model.pointKinematics(q, m.point_in_tool, ws);
      bound = std::max(bound, (p.toScene(e.point) - p.toScene(t.point)).norm());
      const auto qr = t.jacobian.colPivHouseholderQr();
      Eigen::Matrix2d G;
      for (int c = 0; c < 2; ++c) {
        const Vec3 axis = c == 0 ? p.x_axis : p.y_axis;
        Vec6 dp;
        dp << axis, Vec3::Zero();
        const Vec3 dm = e.jacobian.topRows<3>() * qr.solve(dp);
        G.col(c) = Eigen::Vector2d(dm.dot(p.x_axis), dm.dot(p.y_axis)) - Eigen::Vector2d::Unit(c);
      }
      growth = std::max(growth, Eigen::JacobiSVD<Eigen::Matrix2d>(G).singularValues()[0]);
    }
  }
  m.error_bound = 1.25 * bound;
  m.error_growth = 1.25 * growth;
}

double PumaPlaneWorld::positionErrorBound() const {
  return impl_->error_bound;
}
double PumaPlaneWorld::positionErrorGrowth() const {
  return impl_->error_growth;
}

const ScenePuma& PumaPlaneWorld::plane() const {
  return impl_->plane;
}
const std::string& PumaPlaneWorld::mjcf() const {
  return impl_->mjcf;
}
const JointVector& PumaPlaneWorld::homeJoints() const {
  return impl_->home;
}
double PumaPlaneWorld::markerRadius() const {
  return impl_->marker_radius;
}
const PumaTrialFigures& PumaPlaneWorld::figures() const {
  return impl_->figures;
}
std::vector<std::pair<std::string, double>> PumaPlaneWorld::trialFigures() const {
  const PumaTrialFigures& f = impl_->figures;
  return {{"max_out_of_plane_drift_m", f.max_drift},
          {"max_dls_damping", f.max_damping},
          {"min_jacobian_singular_value", f.min_singular},
          {"frames", static_cast<double>(f.frames)},
          {"frames_without_marker", static_cast<double>(f.marker_lost)}};
}
const physics::Frame& PumaPlaneWorld::lastFrame() const {
  return impl_->frame;
}

std::optional<JointVector> PumaPlaneWorld::solve(const Vec2& q, const JointVector& seed,
                                                 double* min_singular) const {
  const Impl& m = *impl_;
  const Vec3 target = m.plane.toWorld(q + m.scene.robot.point);
  KinematicsWorkspace ws(m.arm);
  JointVector x = seed;
  double err = 1;
  for (int it = 0; it < 300 && err > 1e-11; ++it) {
    const PointKinematics k = m.arm.pointKinematics(x, m.point_in_tool, ws);
    Vec6 e;
    e << target - k.point, rotationError(m.tool_rotation, k.tool.rotation);
    err = e.norm();
    if (err > 0.05) e *= 0.05 / err;  // small steps keep Newton in one branch
    x += m.dls.solve(k.jacobian, e).qdot;
  }
  const PointKinematics k = m.arm.pointKinematics(x, m.point_in_tool, ws);
  if (min_singular) *min_singular = m.dls.solve(k.jacobian, Vec6::Zero()).min_singular_value;
  if (!((k.point - target).norm() < 1e-6) || !m.arm.limits().contains(x)) return std::nullopt;
  return x;
}

void PumaPlaneWorld::beginTrial(std::uint64_t seed) {
  Impl& m = *impl_;
  m.force_turn = 0.0;
  std::mt19937_64 rng(seed);
  const bool exact = seed == 0;
  m.model = exact ? m.arm : perturbArm(m.arm, m.options.model_error, rng);
  m.ws = KinematicsWorkspace(m.model);
  if (!m.camera) return;
  // The camera stands where the scene says; the controller believes it 1 cm and 1° off.
  m.model_camera = exact ? *m.camera : perturbCamera(*m.camera, m.options.model_error, rng);
}

std::optional<Camera2D> PumaPlaneWorld::cameraModel() const {
  const Impl& m = *impl_;
  if (!m.model_camera) return std::nullopt;
  const ScenePuma& p = m.plane;
  const Vec3 look = -m.model_camera->axisK();
  const Vec2 l(look.dot(p.x_axis), look.dot(p.y_axis));
  return Camera2D::fromCentre(p.toScene(m.model_camera->centre()), l.normalized(),
                              m.scene.camera->focal_length,
                              LineSensor::fromSize(m.scene.camera->width, m.options.world.width));
}

void PumaPlaneWorld::place(const Vec2& q) {
  Impl& m = *impl_;
  const std::optional<JointVector> joints = solve(q, m.home);
  if (!joints)
    throw InputError("the PUMA cannot reach the configuration " + format(q) + " (work cell " +
                     format(m.plane.toWorld(q + m.scene.robot.point)) + " m)");
  m.sim->reset();
  mjData* d = m.sim->data();
  for (int i = 0; i < kArmJoints; ++i) d->qpos[i] = (*joints)[i];
  m.q_ref = *joints;
  m.qdot.setZero();
  m.v_cmd.setZero();
  m.v_shaped.setZero();
  m.plane_correction.setZero();
  m.force_filtered.setZero();
  m.hold = m.model.pointKinematics(*joints, m.point_in_tool, m.ws).tool.rotation;
  for (int i = 0; i < kArmJoints; ++i) {
    d->ctrl[m.servo + i] = m.q_ref[i];
    d->ctrl[m.servo + kArmJoints + i] = 0;
  }
  m.sim->forward();
  m.figures = PumaTrialFigures{};
  m.in_flight.clear();
  m.last_marker.reset();
  m.next_frame = 0;
  if (m.camera) {
    // The camera has been running while the arm stood still: the frame of the start pose
    // is already delivered.
    m.expose();
    m.delivered = m.in_flight.back();
    m.in_flight.clear();
  }
}

Vec2 PumaPlaneWorld::position() const {
  const Impl& m = *impl_;
  const double* p = m.sim->data()->site_xpos + 3 * m.site;
  return m.plane.toScene(Vec3(p[0], p[1], p[2])) - m.scene.robot.point;
}

double PumaPlaneWorld::drift() const {
  const Impl& m = *impl_;
  const double* p = m.sim->data()->site_xpos + 3 * m.site;
  return m.plane.offPlane(Vec3(p[0], p[1], p[2]));
}

Vec2 PumaPlaneWorld::sensedPosition() const {
  const Impl& m = *impl_;
  const JointVector q = Eigen::Map<const JointVector>(m.sim->data()->qpos);
  return m.plane.toScene(m.model.pointPosition(q, m.point_in_tool, m.ws)) - m.scene.robot.point;
}

Vec2 PumaPlaneWorld::sensedVelocity() const {
  const Impl& m = *impl_;
  const JointVector q = Eigen::Map<const JointVector>(m.sim->data()->qpos);
  const JointVector v = Eigen::Map<const JointVector>(m.sim->data()->qvel);
  const Vec3 p = m.model.positionJacobian(q, m.point_in_tool, m.ws) * v;
  return Vec2(p.dot(m.plane.x_axis), p.dot(m.plane.y_axis)) / m.plane.scale;
}

void PumaPlaneWorld::command(const Vec2& v) {
  impl_->v_cmd = v;
}

double PumaPlaneWorld::time() const {
  return impl_->sim->time();
}
double PumaPlaneWorld::timestep() const {
  return impl_->options.world.timestep;
}
double PumaPlaneWorld::gain() const {
  return impl_->damping_b * impl_->plane.scale;
}
double PumaPlaneWorld::responseTime() const {
  return 5.0 * impl_->options.command_filter + 0.05;
}
int PumaPlaneWorld::linePixels() const {
  return impl_->options.world.width;
}

// The wrist sensor's force on the tool from the rest of the world, turned into the world
// frame by the model's tool orientation (the sensor's frame is the tool frame).
Vec3 PumaPlaneWorld::Impl::sensedForce() const {
  const double* f = sim->data()->sensordata + force_adr;
  const JointVector q = Eigen::Map<const JointVector>(sim->data()->qpos);
  const Mat3 R = model.pointKinematics(q, point_in_tool, ws).tool.rotation;
  // The sensor reads the force of the tool on the flange; the obstacles' force on the tool
  // is its opposite when the (nearly massless) tool is in equilibrium.
  const Vec3 world = -(R * Vec3(f[0], f[1], f[2]));
  if (force_turn == 0.0) return world;
  return Eigen::AngleAxisd(-force_turn, plane.normal()).toRotationMatrix() * world;
}

void PumaPlaneWorld::calibrateForceFrame(double angle) {
  impl_->force_turn += angle;
}

physics::PlanarTouch PumaPlaneWorld::touch() const {
  const Impl& m = *impl_;
  physics::PlanarTouch t;
  for (const physics::ContactForce& c : m.sim->contacts()) {
    if (c.geom1 != m.tip && c.geom2 != m.tip) continue;
    const int other = c.geom1 == m.tip ? c.geom2 : c.geom1;
    if (m.is_bound[static_cast<std::size_t>(other)]) t.bounds = true;
    else t.obstacle = true;
  }
  const Vec3 f = m.sensedForce();
  t.force = Vec2(f.dot(m.plane.x_axis), f.dot(m.plane.y_axis));
  return t;
}

namespace {

// The middle of the frame (rows h/2 − 1 and h/2, straddling the plane's image) as a 1-D
// image: depth in scene units and grey level of those rows; the marker's coverage (pure
// emissive red) summed over the kMarkerRows rows on either side, so that P̂ drifting a few
// pixels off the plane's image (before the plane correction brings it back) is still seen
// at its column.
constexpr int kMarkerRows = 8;
void middleRows(const Frame& f, double scale, LineImage& line) {
  line.resize(f.width);
  const int r0 = f.height / 2 - 1, r1 = f.height / 2;
  for (int u = 0; u < f.width; ++u) {
    double marker = 0, grey = 0, depth = std::numeric_limits<double>::infinity();
    for (int v = std::max(0, r0 - kMarkerRows); v <= std::min(f.height - 1, r1 + kMarkerRows); ++v) {
      const std::uint8_t* p = f.pixel(u, v);
      marker += std::clamp((p[0] - std::max(p[1], p[2])) / 255.0, 0.0, 1.0);
    }
    for (const int v : {r0, r1}) {
      const std::uint8_t* p = f.pixel(u, v);
      const double red = p[0] / 255.0, green = p[1] / 255.0, blue = p[2] / 255.0;
      grey += 0.5 * (red + green + blue) / 3.0;
      depth = std::min(depth, double(f.depthAt(u, v)));
    }
    const auto i = static_cast<std::size_t>(u);
    line.marker[i] = static_cast<float>(std::min(marker, 1.0));
    line.intensity[i] = static_cast<float>(grey);
    line.depth[i] = static_cast<float>(depth / scale);
  }
}

}  // namespace

namespace {

// P̂'s marker in a frame: near `predicted` first (within 40 px), else anywhere.
vision::MarkerResult findMarker(const Frame& frame, const std::optional<Vec2>& predicted) {
  const vision::ImageView view{frame.width, frame.height, frame.rgb.data()};
  vision::MarkerOptions mo;
  mo.min_pixels = 1;
  mo.min_contrast = 15;
  vision::MarkerResult r;
  if (predicted) {
    mo.predicted = predicted;
    mo.search_radius_px = 40;
    r = vision::extractMarker(view, mo);
  }
  if (!r.ok()) {
    mo.predicted.reset();
    mo.search_radius_px = 0;
    r = vision::extractMarker(view, mo);
  }
  return r;
}

}  // namespace

PumaSnapshot PumaPlaneWorld::snapshot() {
  Impl& m = *impl_;
  if (!m.camera) throw InputError("the PUMA world's scene has no camera to render");
  if (!m.renderer)
    m.renderer = std::make_unique<physics::OffscreenRenderer>(*m.sim, m.options.world.width,
                                                              m.options.world.height);
  PumaSnapshot out;
  m.renderer->render(*m.sim, m.camera_id, out.frame, false);
  if (const vision::MarkerResult r = findMarker(out.frame, m.last_marker); r.ok())
    out.marker = r.centroid;
  const double* p = m.sim->data()->site_xpos + 3 * m.site;
  out.truth = m.camera->projectToPixel(Vec3(p[0], p[1], p[2]));
  for (const SceneFeature& f : m.scene.features)
    if (const auto px = m.camera->projectToPixel(m.plane.toWorld(f.point)))
      out.features.push_back(*px);
  return out;
}

// A camera exposure: render, extract P̂'s marker (near the last detection first) and the
// middle rows; the frame reaches the controller latency_frames frames later.
void PumaPlaneWorld::Impl::expose() {
  if (!renderer)
    renderer = std::make_unique<physics::OffscreenRenderer>(*sim, options.world.width,
                                                            options.world.height);
  renderer->render(*sim, camera_id, frame, true);
  Pending p;
  p.exposure = sim->time();
  middleRows(frame, plane.scale, p.line);
  const vision::MarkerResult r = findMarker(frame, last_marker);
  ++figures.frames;
  if (r.ok()) {
    p.marker = r.centroid;
  } else {
    ++figures.marker_lost;
  }
  last_marker = p.marker;
  in_flight.push_back(std::move(p));
  next_frame += 1.0 / plane.camera_rate;
}

// One servo tick: deliver due frames (the out-of-plane correction from the latest), then
// v = v* + B⁻¹ F (in the plane) + the plane correction, ω holding the tool's orientation,
// q̇ by damped least squares on the model's Jacobian, the servo target integrated.
void PumaPlaneWorld::Impl::control() {
  const double t = sim->time(), h = options.world.timestep;
  const double latency = plane.latency_frames / plane.camera_rate;
  const JointVector q = Eigen::Map<const JointVector>(sim->data()->qpos);
  const PointKinematics k = model.pointKinematics(q, point_in_tool, ws);
  while (!in_flight.empty() && in_flight.front().exposure + latency <= t + 1e-9) {
    delivered = std::move(in_flight.front());
    in_flight.pop_front();
    plane_correction.setZero();
    const Projection pr = model_camera->project(k.point);
    if (delivered.marker && pr.ok())
      plane_correction = model_camera->correctionFromPixels(
          pr.image, Vec2(0, model_camera->sensor().cy - delivered.marker->y()),
          options.plane_gain);
  }
  const Vec3 n = plane.normal();
  // The admittance reads the wrist force through a first-order filter (kForceFilter): an
  // impact's spike (tens of newtons for a millisecond) would otherwise throw the arm back
  // off the surface; and it never answers faster than twice the commanded speed.
  Vec3 f = sensedForce();
  f -= f.dot(n) * n;
  force_filtered += (h / (h + kForceFilter)) * (f - force_filtered);
  Vec3 answer = force_filtered / damping_b;
  const double cap = 2.0 * plane.scale * v_cmd.norm();
  if (answer.norm() > cap) answer *= cap / answer.norm();
  // The command reaches the arm through a first-order filter (command_filter): the arm's
  // coupled inertia turns a step of the Cartesian command into a transient off its direction.
  v_shaped += (h / (h + options.command_filter)) * (v_cmd - v_shaped);
  const Vec3 v = plane.scale * (v_shaped.x() * plane.x_axis + v_shaped.y() * plane.y_axis) +
                 answer + plane_correction;
  Vec6 xdot;
  xdot << v, options.orientation_gain * rotationError(hold, k.tool.rotation);
  const DlsResult r = dls.solve(k.jacobian, xdot);
  figures.max_damping = std::max(figures.max_damping, r.damping);
  figures.min_singular = std::min(figures.min_singular, r.min_singular_value);
  qdot = r.qdot;
  q_ref = arm.limits().clamp(q_ref + h * qdot);
  mjData* d = sim->data();
  for (int i = 0; i < kArmJoints; ++i) {
    d->ctrl[servo + i] = q_ref[i];
    d->ctrl[servo + kArmJoints + i] = qdot[i];
  }
}

void PumaPlaneWorld::step(int n) {
  Impl& m = *impl_;
  for (int i = 0; i < n; ++i) {
    if (m.camera && m.sim->time() >= m.next_frame - 1e-9) m.expose();
    m.control();
    m.sim->step(1);
    m.figures.max_drift = std::max(m.figures.max_drift, std::abs(drift()));
  }
}

double PumaPlaneWorld::senseLine(LineImage& image, bool with_robot) {
  Impl& m = *impl_;
  if (!m.camera) throw InputError("the PUMA world's scene has no camera to render");
  if (with_robot) {
    image = m.delivered.line;
    return m.delivered.exposure;
  }
  mjModel* model = m.sim->model();
  std::vector<int> groups;
  for (const int g : m.arm_geoms) {
    groups.push_back(model->geom_group[g]);
    model->geom_group[g] = 3;  // not rendered
  }
  if (!m.renderer)
    m.renderer = std::make_unique<physics::OffscreenRenderer>(*m.sim, m.options.world.width,
                                                              m.options.world.height);
  m.renderer->render(*m.sim, m.camera_id, m.frame, true);
  for (std::size_t i = 0; i < m.arm_geoms.size(); ++i) model->geom_group[m.arm_geoms[i]] = groups[i];
  middleRows(m.frame, m.plane.scale, image);
  return time();
}

}  // namespace viscon
