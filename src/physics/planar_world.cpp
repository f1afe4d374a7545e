// The planar scene extruded into MuJoCo: MJCF generation, the damper's command, the force
// sensor and the 1-D camera.
#include "viscon/physics/planar_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "viscon/common/error.h"
#include "viscon/physics/offscreen_renderer.h"

namespace viscon::physics {

namespace {

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool isConvex(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (cross(p[(i + 1) % n] - p[i], p[(i + 2) % n] - p[(i + 1) % n]) < 0) return false;
  return true;
}

void prism(std::ostringstream& out, const std::string& name, const std::vector<Vec2>& points,
           double h) {
  out << "    <mesh name=\"" << name << "\" vertex=\"";
  for (const Vec2& p : points) out << p.x() << ' ' << p.y() << ' ' << -h << ' ';
  for (const Vec2& p : points) out << p.x() << ' ' << p.y() << ' ' << h << ' ';
  out << "\"/>\n";
}

}  // namespace

double defaultRobotRadius(const Scene& scene) {
  const double diagonal = std::hypot(scene.bounds.width(), scene.bounds.height());
  if (!scene.camera) return 2e-3 * diagonal;
  // The marker's image at least about 0.9 pixels wide wherever the task takes P̂ (the
  // farthest of the features in view, the start and the goal from the camera): a point in
  // the image, as P̂ is in the paper, whose centroid 8× multisampling still finds to a
  // tenth of a pixel.
  const Camera2D cam = sceneCamera(scene);
  double depth = std::abs(cam.depth(scene.uncertainty.start_center + scene.robot.point));
  for (const SceneFeature& f : scene.features)
    if (cam.inFieldOfView(f.point)) depth = std::max(depth, std::abs(cam.depth(f.point)));
  if (scene.goal.kind == SceneGoal::Kind::kEdge)
    depth = std::max(depth, std::abs(cam.depth(0.5 * (scene.goal.from + scene.goal.to) +
                                               scene.robot.point)));
  for (const Vec2& v : scene.goal.region)
    depth = std::max(depth, std::abs(cam.depth(v + scene.robot.point)));
  const double r = 0.45 * cam.sensor().pixel_width * depth / cam.focalLength();
  return std::clamp(r, 1e-4 * diagonal, 2e-3 * diagonal);
}

std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& polygon) {
  std::vector<int> v(polygon.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> out;
  const auto at = [&](int i) { return polygon[static_cast<std::size_t>(i)]; };
  std::size_t guard = 0;
  while (v.size() > 3 && guard++ < 4 * polygon.size() * polygon.size()) {
    bool clipped = false;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
      if (cross(at(b) - at(a), at(c) - at(b)) <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (int w : v) {
        if (w == a || w == b || w == c) continue;
        const Vec2 p = at(w);
        if (cross(at(b) - at(a), p - at(a)) >= 0 && cross(at(c) - at(b), p - at(b)) >= 0 &&
            cross(at(a) - at(c), p - at(c)) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (v.size() == 3) out.push_back({v[0], v[1], v[2]});
  else throw InputError("a polygon could not be triangulated (is it simple and counter-clockwise?)");
  return out;
}

bool PlanarWorldOptions::isValid(std::string* why) const {
  const auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (!(std::isfinite(speed) && speed >= 0)) return bad("speed must be finite and >= 0");
  if (!(std::isfinite(robot_radius) && robot_radius >= 0))
    return bad("robot_radius must be finite and >= 0");
  if (!(timestep > 0 && timestep < 0.1)) return bad("timestep must be in (0, 0.1) s");
  if (!(actuator_time >= 4 * timestep)) return bad("actuator_time must be >= 4 timesteps");
  if (!(contact_time >= 2 * timestep)) return bad("contact_time must be >= 2 timesteps");
  if (image_rows < 1 || image_rows % 2 == 0) return bad("image_rows must be odd and >= 1");
  if (samples < 0 || samples > 16) return bad("samples must be in [0, 16]");
  if (supersample < 1 || supersample > 15 || supersample % 2 == 0)
    return bad("supersample must be odd and in [1, 15]");
  return true;
}

struct PlanarWorld::Impl {
  PlanarWorldOptions options;
  std::string mjcf;
  std::optional<Simulation> sim;
  std::unique_ptr<OffscreenRenderer> renderer;
  Frame frame;
  int qx = 0, qy = 0;  // qpos addresses
  int robot_body = -1, camera = -1;
  std::vector<char> is_bound;  // per geom
  int pixels = 0;
  int supersample = 1;  // sub-pixels per pixel along the row (options' value, capped)
  bool has_camera = false;
  std::optional<Camera2D> camera2d;  // the scene's camera, as the MuJoCo camera renders it
  // The robot's outline relative to its reference point (its shape's vertices, or P̂), and
  // the radius about them that its geoms reach (P̂'s marker).
  std::vector<Vec2> robot_outline;
  double robot_reach = 0.0;
  // The frame without the robot (nothing else moves): rendered once, then only the columns
  // that the robot's image may cover are rendered and laid over it.
  std::optional<LineImage> background;
  std::vector<int> hidden_groups;  // the robot's geoms' groups while it is hidden
  std::optional<Simulation::State> saved;
};

PlanarWorld::PlanarWorld(const Scene& scene, const PlanarWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("physics world options: " + why);
  Impl& m = *impl_;
  m.options = options;
  const Vec2 lo(scene.bounds.xmin, scene.bounds.ymin), hi(scene.bounds.xmax, scene.bounds.ymax);
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0 && std::isfinite(diagonal)))
    throw InputError("scene '" + scene.name + "': the world bounds are empty");
  if (m.options.speed == 0) m.options.speed = 0.1 * diagonal;
  if (m.options.robot_radius == 0) m.options.robot_radius = defaultRobotRadius(scene);
  const double h = 0.1 * diagonal;  // half-height of the extrusion
  const double mu = scene.uncertainty.friction;
  const double kv = 1.0 / m.options.actuator_time;  // mass 1 kg
  // The rendered frame: `supersample` sub-pixels per pixel, within OpenGL's smallest
  // guaranteed renderbuffer width (16384).
  if (scene.camera) {
    constexpr int kMaxWidth = 16384;
    m.supersample = std::max(1, std::min(m.options.supersample, kMaxWidth / std::max(scene.camera->pixels, 1)));
    if (m.supersample % 2 == 0) --m.supersample;
  }
  const int rendered_width = scene.camera ? scene.camera->pixels * m.supersample : 16;

  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"viscon-" << scene.name << "\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <statistic extent=\"" << diagonal << "\" center=\"" << 0.5 * (lo.x() + hi.x()) << ' '
    << 0.5 * (lo.y() + hi.y()) << " 0\"/>\n"
    << "  <option timestep=\"" << m.options.timestep
    << "\" gravity=\"0 0 0\" cone=\"elliptic\" integrator=\"Euler\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << std::max(rendered_width, 16)
    << "\" offheight=\"" << m.options.image_rows << "\"/>\n"
    // The marker sphere is about a pixel wide: 12 × 6 facets instead of MuJoCo's 28 × 16
    // draw its image as well (the agreement tests) with a sixth of the triangles.
    << "    <quality offsamples=\"" << m.options.samples
    << "\" shadowsize=\"0\" numslices=\"12\" numstacks=\"6\"/>\n"
    << "    <headlight ambient=\"0.2 0.2 0.2\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
    << "    <map znear=\"0.02\" zfar=\"20\"/>\n"
    << "  </visual>\n"
    << "  <default>\n"
    << "    <geom condim=\"" << (mu > 0 ? 3 : 1) << "\" friction=\"" << mu
    << " 0 0\" solref=\"" << m.options.contact_time
    << " 1\" solimp=\"0.99 0.999 0.0001 0.5 2\" margin=\"0\"/>\n"
    << "  </default>\n"
    << "  <asset>\n"
    << "    <material name=\"obstacle\" rgba=\"0.8 0.8 0.8 1\" specular=\"0\" shininess=\"0\"/>\n"
    << "    <material name=\"marker\" rgba=\"1 0 0 1\" emission=\"1\" specular=\"0\"/>\n"
    << "    <material name=\"robot\" rgba=\"0.45 0.45 0.45 1\" specular=\"0\"/>\n";
  std::vector<std::string> obstacle_geoms;
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const std::vector<Vec2>& poly = scene.obstacles[o].polygon;
    if (isConvex(poly)) {
      const std::string name = "obstacle" + std::to_string(o);
      prism(x, name, poly, h);
      obstacle_geoms.push_back(name);
      continue;
    }
    const auto triangles = triangulate(poly);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const std::string name = "obstacle" + std::to_string(o) + "_" + std::to_string(t);
      prism(x, name, {poly[static_cast<std::size_t>(triangles[t][0])],
                      poly[static_cast<std::size_t>(triangles[t][1])],
                      poly[static_cast<std::size_t>(triangles[t][2])]}, h);
      obstacle_geoms.push_back(name);
    }
  }
  std::vector<std::string> robot_geoms;
  if (!scene.robot.isPoint()) {
    const std::vector<Vec2>& shape = scene.robot.shape;
    if (isConvex(shape)) {
      prism(x, "robot0", shape, 0.5 * h);
      robot_geoms.push_back("robot0");
    } else {
      const auto triangles = triangulate(shape);
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const std::string name = "robot" + std::to_string(t);
        prism(x, name, {shape[static_cast<std::size_t>(triangles[t][0])],
                        shape[static_cast<std::size_t>(triangles[t][1])],
                        shape[static_cast<std::size_t>(triangles[t][2])]}, 0.5 * h);
        robot_geoms.push_back(name);
      }
    }
  }
  x << "  </asset>\n  <worldbody>\n";
  if (scene.camera) {
    const Camera2D cam = sceneCamera(scene);
    const Vec2 I = cam.axisI();
    const Vec2 look = -cam.axisK();
    // MuJoCo's camera looks along −z_cam = −(x_cam × y_cam); with y_cam = (0, 0, s) that is
    // (−s I_y, s I_x): choose s so that it is `look`.
    const double s = (-I.y() * look.x() + I.x() * look.y()) > 0 ? 1.0 : -1.0;
    const double half = 0.5 * cam.sensor().width() / cam.focalLength();  // tan of half FOV
    const double fovy =
        2.0 * std::atan(half * m.options.image_rows / rendered_width) * 180.0 / std::numbers::pi;
    x << "    <camera name=\"camera\" pos=\"" << cam.centre().x() << ' ' << cam.centre().y()
      << " 0\" xyaxes=\"" << I.x() << ' ' << I.y() << " 0 0 0 " << s << "\" fovy=\"" << fovy
      << "\"/>\n";
    // A light fixed to the camera, from its left shoulder (as the model renderer's).
    const Vec2 l = (cam.axisK() + 0.6 * cam.axisI()).normalized();
    x << "    <light directional=\"true\" pos=\"" << cam.centre().x() << ' ' << cam.centre().y()
      << " 0\" dir=\"" << -l.x() << ' ' << -l.y() << " 0\" diffuse=\"0.6 0.6 0.6\" "
      << "specular=\"0 0 0\" castshadow=\"false\"/>\n";
    m.pixels = cam.sensor().pixels;
    m.has_camera = true;
    m.camera2d = cam;
  }
  for (const std::string& g : obstacle_geoms)
    x << "    <geom name=\"" << g << "\" type=\"mesh\" mesh=\"" << g
      << "\" material=\"obstacle\"/>\n";
  // The bounds: four walls just outside, invisible (group 3 is not rendered by default).
  const double t = 0.1 * diagonal;
  const Vec2 c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const auto wall = [&](const std::string& name, const Vec2& centre, const Vec2& size) {
    x << "    <geom name=\"" << name << "\" type=\"box\" group=\"3\" rgba=\"0 0 0 0\" pos=\""
      << centre.x() << ' ' << centre.y() << " 0\" size=\"" << size.x() << ' ' << size.y() << ' '
      << h << "\"/>\n";
  };
  wall("bounds_left", Vec2(lo.x() - t, c.y()), Vec2(t, half.y() + 2 * t));
  wall("bounds_right", Vec2(hi.x() + t, c.y()), Vec2(t, half.y() + 2 * t));
  wall("bounds_bottom", Vec2(c.x(), lo.y() - t), Vec2(half.x() + 2 * t, t));
  wall("bounds_top", Vec2(c.x(), hi.y() + t), Vec2(half.x() + 2 * t, t));
  const double r = m.options.robot_radius;
  const Vec2 p_hat = scene.robot.point;
  m.robot_outline = scene.robot.isPoint() ? std::vector<Vec2>{p_hat} : scene.robot.shape;
  if (!scene.robot.isPoint()) m.robot_outline.push_back(p_hat);
  m.robot_reach = r;
  x << "    <body name=\"robot\" pos=\"0 0 0\">\n"
    << "      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1e-3 1e-3 1e-3\"/>\n"
    << "      <joint name=\"x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\"/>\n"
    << "      <joint name=\"y\" type=\"slide\" axis=\"0 1 0\" damping=\"0\"/>\n";
  if (scene.robot.isPoint()) {
    x << "      <geom name=\"robot\" type=\"sphere\" size=\"" << r << "\" pos=\"" << p_hat.x()
      << ' ' << p_hat.y() << " 0\" material=\"marker\"/>\n";
  } else {
    for (const std::string& g : robot_geoms)
      x << "      <geom name=\"" << g << "\" type=\"mesh\" mesh=\"" << g
        << "\" material=\"robot\"/>\n";
    x << "      <geom name=\"marker\" type=\"sphere\" size=\"" << r << "\" pos=\"" << p_hat.x()
      << ' ' << p_hat.y() << ' ' << 0.0
      << "\" material=\"marker\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  x << "    </body>\n  </worldbody>\n"
    << "  <actuator>\n"
    << "    <velocity name=\"vx\" joint=\"x\" kv=\"" << kv << "\"/>\n"
    << "    <velocity name=\"vy\" joint=\"y\" kv=\"" << kv << "\"/>\n"
    << "  </actuator>\n</mujoco>\n";
  m.mjcf = x.str();
  m.sim.emplace(m.mjcf, "physics world of scene '" + scene.name + "'");
  const mjModel* model = m.sim->model();
  m.qx = model->jnt_qposadr[m.sim->id(ObjectKind::kJoint, "x")];
  m.qy = model->jnt_qposadr[m.sim->id(ObjectKind::kJoint, "y")];
  m.robot_body = m.sim->id(ObjectKind::kBody, "robot");
  if (m.has_camera) m.camera = m.sim->id(ObjectKind::kCamera, "camera");
  m.is_bound.assign(static_cast<std::size_t>(model->ngeom), 0);
  for (const char* name : {"bounds_left", "bounds_right", "bounds_bottom", "bounds_top"})
    m.is_bound[static_cast<std::size_t>(m.sim->id(ObjectKind::kGeom, name))] = 1;
}

PlanarWorld::~PlanarWorld() = default;
PlanarWorld::PlanarWorld(PlanarWorld&&) noexcept = default;
PlanarWorld& PlanarWorld::operator=(PlanarWorld&&) noexcept = default;

const std::string& PlanarWorld::mjcf() const {
  return impl_->mjcf;
}
Simulation& PlanarWorld::simulation() {
  return *impl_->sim;
}
const PlanarWorldOptions& PlanarWorld::options() const {
  return impl_->options;
}
double PlanarWorld::gain() const {
  return 1.0 / impl_->options.actuator_time;
}

void PlanarWorld::place(const Vec2& q) {
  Simulation& s = *impl_->sim;
  mj_resetData(s.model(), s.data());
  s.data()->qpos[impl_->qx] = q.x();
  s.data()->qpos[impl_->qy] = q.y();
  s.forward();
}

Vec2 PlanarWorld::position() const {
  const mjData* d = impl_->sim->data();
  return Vec2(d->qpos[impl_->qx], d->qpos[impl_->qy]);
}

Vec2 PlanarWorld::velocity() const {
  const mjModel* model = impl_->sim->model();
  const mjData* d = impl_->sim->data();
  return Vec2(d->qvel[model->jnt_dofadr[0]], d->qvel[model->jnt_dofadr[1]]);
}

void PlanarWorld::command(const Vec2& v) {
  mjData* d = impl_->sim->data();
  d->ctrl[0] = v.x();
  d->ctrl[1] = v.y();
}

void PlanarWorld::step(int n) {
  impl_->sim->step(n);
}

double PlanarWorld::time() const {
  return impl_->sim->time();
}

PlanarTouch PlanarWorld::touch() const {
  PlanarTouch t;
  const Impl& m = *impl_;
  const mjModel* model = m.sim->model();
  for (const ContactForce& c : m.sim->contacts()) {
    const bool robot1 = model->geom_bodyid[c.geom1] == m.robot_body;
    const bool robot2 = model->geom_bodyid[c.geom2] == m.robot_body;
    if (robot1 == robot2) continue;
    const int other = robot1 ? c.geom2 : c.geom1;
    // c.force acts on geom2; the force on the robot is +force if it is geom2.
    const Vec3 on_robot = robot2 ? c.force : Vec3(-c.force);
    if (on_robot.norm() <= 0) continue;
    if (m.is_bound[static_cast<std::size_t>(other)]) {
      t.bounds = true;
      continue;
    }
    t.obstacle = true;
    t.force += on_robot.head<2>();
  }
  return t;
}

namespace {

// Pixels of `frame` (its columns `first`…, `n` sub-pixels per pixel) into image pixels from
// `pixel`: the mean of each pixel's sub-pixels' marker coverage and grey level (the marker
// is pure emissive red), and its middle sub-pixel's depth.
void toLine(const Frame& frame, int n, int pixel, int count, LineImage& image) {
  for (int k = 0; k < count; ++k) {
    double marker = 0.0, grey = 0.0;
    for (int j = 0; j < n; ++j) {
      const std::uint8_t* p = frame.pixel(k * n + j, 0);
      const double red = p[0] / 255.0, green = p[1] / 255.0, blue = p[2] / 255.0;
      marker += std::clamp(red - std::max(green, blue), 0.0, 1.0);
      grey += (red + green + blue) / 3.0;
    }
    const auto i = static_cast<std::size_t>(pixel + k);
    image.marker[i] = static_cast<float>(marker / n);
    image.intensity[i] = static_cast<float>(grey / n);
    image.depth[i] = frame.depthAt(k * n + n / 2, 0);
  }
}

}  // namespace

void PlanarWorld::hideRobot(bool hidden) {
  Impl& m = *impl_;
  mjModel* model = m.sim->model();
  if (hidden) {
    m.hidden_groups.clear();
    for (int g = 0; g < model->ngeom; ++g)
      if (model->geom_bodyid[g] == m.robot_body) {
        m.hidden_groups.push_back(model->geom_group[g]);
        model->geom_group[g] = 3;  // not rendered (mjvOption's default geomgroup)
      }
    return;
  }
  std::size_t k = 0;
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_bodyid[g] == m.robot_body) model->geom_group[g] = m.hidden_groups[k++];
}

std::optional<std::pair<int, int>> PlanarWorld::robotColumns() const {
  const Impl& m = *impl_;
  const Camera2D& cam = *m.camera2d;
  const Vec2 q = position();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& v : m.robot_outline) {
    const Vec2 X = q + v;
    const double depth = cam.depth(X);
    // Near or behind the camera: its image is not bounded by its points' (render it all).
    if (!(depth > 4.0 * m.robot_reach)) return std::nullopt;
    const double u = cam.toPixel(cam.focalLength() * cam.toLocal(X).x() / depth);
    const double reach = m.robot_reach * cam.focalLength() / (depth - m.robot_reach) /
                         cam.sensor().pixel_width;
    lo = std::min(lo, u - reach);
    hi = std::max(hi, u + reach);
  }
  // Two pixels of margin: a pixel is rendered whole wherever the robot covers a sub-pixel.
  const int first = std::max(0, static_cast<int>(std::floor(lo)) - 2);
  const int last = std::min(m.pixels - 1, static_cast<int>(std::ceil(hi)) + 2);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return std::nullopt;
  return std::make_pair(std::min(first, m.pixels - 1), std::max(last, std::min(first, m.pixels - 1)));
}

void PlanarWorld::renderLine(LineImage& image, bool with_robot) {
  Impl& m = *impl_;
  if (!m.has_camera) throw InputError("the physics world's scene has no camera to render");
  const int n = m.supersample;
  if (!m.renderer)
    m.renderer = std::make_unique<OffscreenRenderer>(*m.sim, m.pixels * n, m.options.image_rows);
  if (!m.background) {
    hideRobot(true);
    m.renderer->render(*m.sim, m.camera, m.frame, true, 1);
    hideRobot(false);
    m.background.emplace();
    m.background->resize(m.pixels);
    toLine(m.frame, n, 0, m.pixels, *m.background);
  }
  image = *m.background;
  if (!with_robot) return;
  const auto columns = m.options.render_window ? robotColumns() : std::nullopt;
  const int first = columns ? columns->first : 0;
  const int count = columns ? columns->second - columns->first + 1 : m.pixels;
  m.renderer->renderColumns(*m.sim, m.camera, first * n, count * n, m.frame, true, 1);
  toLine(m.frame, n, first, count, image);
}

}  // namespace viscon::physics

namespace viscon::physics {

double PlanarWorld::senseLine(LineImage& image, bool with_robot) {
  renderLine(image, with_robot);
  return time();
}

int PlanarWorld::linePixels() const {
  return impl_->pixels;
}

void PlanarWorld::saveState() {
  impl_->saved = impl_->sim->saveState();
}

void PlanarWorld::restoreState() {
  if (impl_->saved) impl_->sim->restoreState(*impl_->saved);
}

}  // namespace viscon::physics
