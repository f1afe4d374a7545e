#include "viscon/physics/puma_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/physics/mujoco_simulation.h"

namespace viscon::physics {

namespace {

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0;
}

void requirePositiveField(double v, const char* field) {
  if (!positiveFinite(v))
    throw InputError(std::string(field) + ": expected a finite number > 0, got " + format(v));
}

// Numbers in MJCF with round-trip precision.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Vec3& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}
std::string quat(const Mat3& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

Mat3 rotZ(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}
Mat3 rotX(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}

// A box geom of the work cell (static, touchable by the tool tip).
void cellBox(std::ostringstream& out, const char* name, const Vec3& centre, const Vec3& half,
             const char* rgba, double friction) {
  out << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << vec(centre) << "\" size=\""
      << vec(half) << "\" rgba=\"" << rgba << "\" contype=\"1\" conaffinity=\"1\" friction=\""
      << num(friction) << " 0.005 0.0001\"/>\n";
}

void capsule(std::ostringstream& out, const Vec3& a, const Vec3& b, double radius) {
  if ((b - a).norm() < 1e-6) return;
  out << "<geom type=\"capsule\" fromto=\"" << vec(a) << " " << vec(b) << "\" size=\""
      << num(radius) << "\"/>";
}

}  // namespace

void WorkCell::validate() const {
  requireFinite(table_top, "work cell table_top");
  requireFinite(table_centre, "work cell table_centre");
  requireFinite(block_centre, "work cell block_centre");
  requireFinite(goal_mark, "work cell goal_mark");
  requirePositiveField(table_half_size.x(), "work cell table half size x");
  requirePositiveField(table_half_size.y(), "work cell table half size y");
  for (int i = 0; i < 3; ++i) requirePositiveField(block_size[i], "work cell block_size");
  requirePositiveField(hole_size, "work cell hole_size");
  requirePositiveField(goal_mark_radius, "work cell goal_mark_radius");
  if (!std::isfinite(friction) || friction < 0)
    throw InputError("work cell friction: expected a finite number >= 0, got " + format(friction));
  if (!(hole_size < block_size.x() && hole_size < block_size.y()))
    throw InputError("work cell hole_size: the hole (" + format(hole_size) +
                     " m) must be smaller than the block's x and y size");
  const auto onTable = [&](const Vec2& c, const Vec2& half) {
    return (c - table_centre).cwiseAbs().x() + half.x() <= table_half_size.x() + 1e-12 &&
           (c - table_centre).cwiseAbs().y() + half.y() <= table_half_size.y() + 1e-12;
  };
  if (!onTable(block_centre, 0.5 * block_size.head<2>()))
    throw InputError("work cell block: the block must lie on the table");
  if (!onTable(goal_mark, Vec2::Constant(goal_mark_radius)))
    throw InputError("work cell goal_mark: the goal mark must lie on the table");
}

std::optional<CellEdge> WorkCell::edge(const std::string& name) const {
  const double z = blockTop();
  const Vec2 c = block_centre;
  const double hx = name.rfind("hole_", 0) == 0 ? 0.5 * hole_size : 0.5 * block_size.x();
  const double hy = name.rfind("hole_", 0) == 0 ? 0.5 * hole_size : 0.5 * block_size.y();
  // The hole's edge "hole_px" bounds the hole on its −x side: its normal into the hole's free
  // space is +x.
  const double sx = name.rfind("hole_", 0) == 0 ? -1.0 : 1.0;
  const std::string side = name.size() > 2 ? name.substr(name.size() - 2) : "";
  if (name != "block_" + side && name != "hole_" + side) return std::nullopt;
  if (side == "px" || side == "nx") {
    const double x = c.x() + (side == "px" ? sx : -sx) * hx;
    return CellEdge{Vec3(x, c.y() - hy, z), Vec3(x, c.y() + hy, z)};
  }
  if (side == "py" || side == "ny") {
    const double y = c.y() + (side == "py" ? sx : -sx) * hy;
    return CellEdge{Vec3(c.x() - hx, y, z), Vec3(c.x() + hx, y, z)};
  }
  return std::nullopt;
}

void PumaWorldOptions::validate() const {
  cell.validate();
  requireFinite(point_in_tool, "physics world point_in_tool");
  requirePositiveField(marker_radius, "physics world marker_radius");
  requirePositiveField(kp, "physics world kp");
  requirePositiveField(kv, "physics world kv");
  requirePositiveField(armature, "physics world armature");
  requirePositiveField(timestep, "physics world timestep");
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("physics world image size: expected 16..8192 pixels per side");
  if (samples < 0 || samples > 16) throw InputError("physics world samples: expected 0..16");
}

std::string pumaArmMjcf(const DhChain& arm, const Vec3& point_in_tool, double marker_radius,
                        const std::string& tip_contact) {
  std::ostringstream out;
  // The arm: body i carries joint i about its z axis (z_{i−1}); inside it, body i+1 sits at
  // A_i(0) = Rot_z(offset_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i), so qpos is the DH q.
  const auto& links = arm.links();
  const JointVector lo = arm.limits().lower(), hi = arm.limits().upper();
  out << "    <body name=\"link1\">\n";
  for (int i = 0; i < kArmJoints; ++i) {
    const DhLink& l = links[static_cast<std::size_t>(i)];
    out << "      <joint name=\"q" << i + 1 << "\" range=\""
        << num(std::isfinite(lo[i]) ? lo[i] : -1e3) << " "
        << num(std::isfinite(hi[i]) ? hi[i] : 1e3) << "\"/>";
    const Vec3 d_end(0, 0, l.d);
    const Vec3 a_end = Vec3(l.a * std::cos(l.offset), l.a * std::sin(l.offset), l.d);
    const double mass = i < 3 ? 4.0 - i : 0.5;
    out << "<inertial pos=\"" << vec(0.5 * a_end) << "\" mass=\"" << num(mass)
        << "\" diaginertia=\"" << vec(Vec3::Constant(0.01 * mass)) << "\"/>";
    const double r = i < 3 ? 0.045 : 0.03;
    out << "<geom type=\"cylinder\" fromto=\"0 0 " << num(-r) << " 0 0 " << num(r) << "\" size=\""
        << num(r + 0.01) << "\" rgba=\"0.6 0.6 0.63 1\"/>";
    capsule(out, Vec3::Zero(), d_end, r);
    capsule(out, d_end, a_end, r);
    out << "\n";
    const Mat3 rot = rotZ(l.offset) * rotX(l.alpha);
    if (i + 1 < kArmJoints) {
      out << "    <body name=\"link" << i + 2 << "\" pos=\"" << vec(a_end) << "\" quat=\""
          << quat(rot) << "\">\n";
      continue;
    }
    // Frame 6 (the flange), then the tool frame with the marker sphere at P̂ and the wrist
    // site (the tool frame's origin) where a force/torque sensor may read the tool's load.
    const Pose& tool = arm.tool();
    out << "    <body name=\"tool\" pos=\"" << vec(a_end + rot * tool.position) << "\" quat=\""
        << quat(rot * tool.rotation) << "\">";
    const Vec3 p = point_in_tool;
    const double shaft = std::min(0.004, 0.5 * marker_radius);
    // A millimetre tip has too little inertia for MuJoCo's compiler: give the tool 1 g.
    if (marker_radius < 0.004)
      out << "<inertial pos=\"" << vec(0.5 * p) << "\" mass=\"0.001\" diaginertia=\"1e-7 1e-7 1e-7\"/>";
    if (p.norm() > marker_radius + 2 * shaft)
      out << "<geom name=\"tool_shaft\" type=\"capsule\" fromto=\"0 0 0 "
          << vec(p * (1.0 - (marker_radius + 0.5 * shaft) / p.norm())) << "\" size=\""
          << num(shaft) << "\" rgba=\"0.3 0.3 0.32 1\"/>";
    out << "<geom name=\"tip\" type=\"sphere\" material=\"marker\" rgba=\"1 0 0 1\" pos=\""
        << vec(p) << "\" size=\"" << num(marker_radius) << "\" contype=\"1\" conaffinity=\"1\" "
        << tip_contact << "/>";
    out << "<site name=\"phat\" group=\"4\" pos=\"" << vec(p) << "\" size=\"0.001\"/>"
        << "<site name=\"wrist\" group=\"4\" pos=\"0 0 0\" size=\"0.001\"/></body>\n";
  }
  for (int i = 0; i < kArmJoints; ++i) out << "    </body>\n";
  return out.str();
}

std::string pumaActuatorMjcf(double kp, double kv) {
  std::ostringstream out;
  out << "  <actuator>\n";
  for (int i = 0; i < kArmJoints; ++i)
    out << "    <position name=\"servo_q" << i + 1 << "\" joint=\"q" << i + 1 << "\" kp=\""
        << num(kp) << "\"/>\n";
  for (int i = 0; i < kArmJoints; ++i)
    out << "    <velocity name=\"rate_q" << i + 1 << "\" joint=\"q" << i + 1 << "\" kv=\""
        << num(kv) << "\"/>\n";
  out << "  </actuator>\n";
  return out.str();
}

std::string pumaMjcf(const DhChain& arm, const Camera& camera, const PumaWorldOptions& options) {
  options.validate();
  const Sensor& s = camera.sensor();
  if (s.pixels_u != options.width || s.pixels_v != options.height)
    throw InputError("physics world camera: the sensor has " + std::to_string(s.pixels_u) + "x" +
                     std::to_string(s.pixels_v) + " pixels but the rendered image is " +
                     std::to_string(options.width) + "x" + std::to_string(options.height));
  if (std::abs(s.pixel_width - s.pixel_height) > 1e-9 * s.pixel_width)
    throw InputError("physics world camera: MuJoCo renders square pixels only");
  if (std::abs(s.cx - 0.5 * (s.pixels_u - 1)) > 1e-9 ||
      std::abs(s.cy - 0.5 * (s.pixels_v - 1)) > 1e-9)
    throw InputError(
        "physics world camera: MuJoCo renders with the principal point at the "
        "image centre");
  const double fovy_deg =
      2.0 * std::atan(0.5 * s.height() / camera.focalLength()) * 180.0 / std::numbers::pi;

  const WorkCell& cell = options.cell;
  std::ostringstream out;
  out << "<mujoco model=\"" << arm.name() << " work cell\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <option timestep=\"" << num(options.timestep)
      << "\" gravity=\"0 0 0\" integrator=\"implicit\"/>\n"
      << "  <visual>\n"
      << "    <global offwidth=\"" << options.width << "\" offheight=\"" << options.height
      << "\"/>\n"
      << "    <quality offsamples=\"" << options.samples << "\" shadowsize=\"0\"/>\n"
      << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.2 0.2 0.2\" specular=\"0 0 0\"/>\n"
      << "  </visual>\n"
      << "  <default>\n"
      << "    <geom contype=\"0\" conaffinity=\"0\" rgba=\"0.72 0.72 0.75 1\"/>\n"
      << "    <joint type=\"hinge\" axis=\"0 0 1\" limited=\"true\" armature=\""
      << num(options.armature) << "\" damping=\"0\"/>\n"
      << "  </default>\n"
      << "  <asset>\n"
      // Flat, self-lit colours for the marks the vision pipeline looks for (a geom's own rgba
      // overrides its material's, so the geoms repeat these colours).
      << "    <material name=\"marker\" rgba=\"1 0 0 1\" emission=\"1\" specular=\"0\" "
         "shininess=\"0\" reflectance=\"0\"/>\n"
      << "    <material name=\"goal\" rgba=\"0 0.85 0 1\" emission=\"1\" specular=\"0\" "
         "shininess=\"0\" reflectance=\"0\"/>\n"
      << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <light directional=\"true\" castshadow=\"false\" pos=\"0 0 3\" dir=\"0.15 0.25 -1\" "
         "diffuse=\"0.6 0.6 0.6\" specular=\"0 0 0\"/>\n";
  out << "    <camera name=\"camera\" mode=\"fixed\" pos=\"" << vec(camera.centre())
      << "\" xyaxes=\"" << vec(camera.axisI()) << " " << vec(camera.axisJ()) << "\" fovy=\""
      << num(fovy_deg) << "\"/>\n";

  // The work cell: table, the block (a square ring around its hole), the goal mark.
  const double t = 0.025;
  cellBox(out, "table", Vec3(cell.table_centre.x(), cell.table_centre.y(), cell.table_top - t),
          Vec3(cell.table_half_size.x(), cell.table_half_size.y(), t), "0.55 0.47 0.38 1",
          cell.friction);
  const Vec3 bs = cell.block_size;
  const double h = 0.5 * bs.z(), zc = cell.table_top + h;
  const double wall_x = 0.5 * (bs.x() - cell.hole_size), wall_y = 0.5 * (bs.y() - cell.hole_size);
  const Vec2 bc = cell.block_centre;
  const char* block_rgba = "0.35 0.45 0.75 1";
  cellBox(out, "block_wall_px", Vec3(bc.x() + 0.5 * (bs.x() - wall_x), bc.y(), zc),
          Vec3(0.5 * wall_x, 0.5 * bs.y(), h), block_rgba, cell.friction);
  cellBox(out, "block_wall_nx", Vec3(bc.x() - 0.5 * (bs.x() - wall_x), bc.y(), zc),
          Vec3(0.5 * wall_x, 0.5 * bs.y(), h), block_rgba, cell.friction);
  cellBox(out, "block_wall_py", Vec3(bc.x(), bc.y() + 0.5 * (bs.y() - wall_y), zc),
          Vec3(0.5 * cell.hole_size, 0.5 * wall_y, h), block_rgba, cell.friction);
  cellBox(out, "block_wall_ny", Vec3(bc.x(), bc.y() - 0.5 * (bs.y() - wall_y), zc),
          Vec3(0.5 * cell.hole_size, 0.5 * wall_y, h), block_rgba, cell.friction);
  out << "    <geom name=\"goal_mark\" type=\"cylinder\" material=\"goal\" rgba=\"0 0.85 0 1\" "
         "pos=\""
      << vec(Vec3(cell.goal_mark.x(), cell.goal_mark.y(), cell.table_top + 0.0002)) << "\" size=\""
      << num(cell.goal_mark_radius) << " 0.0002\"/>\n";
  // The arm's pedestal, down from the shoulder to the floor (visual only).
  out << "    <geom name=\"pedestal\" type=\"cylinder\" fromto=\"0 0 -0.1 0 0 -0.9\" size=\"0.09\" "
         "rgba=\"0.5 0.5 0.52 1\"/>\n";

  out << pumaArmMjcf(arm, options.point_in_tool, options.marker_radius,
                     "condim=\"3\" friction=\"" + num(cell.friction) + " 0.005 0.0001\"")
      << "  </worldbody>\n"
      << pumaActuatorMjcf(options.kp, options.kv);
  out << "</mujoco>\n";
  return out.str();
}

PumaWorld::PumaWorld(const DhChain& arm, const Camera& camera, const PumaWorldOptions& options)
    : options_(options), camera_(camera), mjcf_(pumaMjcf(arm, camera, options)) {
  sim_ = std::make_unique<Simulation>(mjcf_, arm.name() + " work cell");
  camera_id_ = sim_->id(ObjectKind::kCamera, "camera");
  site_id_ = sim_->id(ObjectKind::kSite, "phat");
  tip_geom_ = sim_->id(ObjectKind::kGeom, "tip");
  first_actuator_ = sim_->id(ObjectKind::kActuator, "servo_q1");
  reset(JointVector::Zero());
}

PumaWorld::~PumaWorld() = default;
PumaWorld::PumaWorld(PumaWorld&&) noexcept = default;
PumaWorld& PumaWorld::operator=(PumaWorld&&) noexcept = default;

void PumaWorld::reset(const JointVector& q) {
  requireFiniteJoints(q, "PumaWorld::reset q");
  sim_->reset();
  mjData* d = sim_->data();
  for (int i = 0; i < kArmJoints; ++i) d->qpos[i] = q[i];
  command(q, JointVector::Zero());
  sim_->forward();
}

JointVector PumaWorld::joints() const {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = sim_->data()->qpos[i];
  return q;
}

JointVector PumaWorld::jointRates() const {
  JointVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = sim_->data()->qvel[i];
  return v;
}

void PumaWorld::command(const JointVector& q_ref, const JointVector& qdot) {
  mjData* d = sim_->data();
  for (int i = 0; i < kArmJoints; ++i) {
    d->ctrl[first_actuator_ + i] = q_ref[i];
    d->ctrl[first_actuator_ + kArmJoints + i] = qdot[i];
  }
}

void PumaWorld::step(int steps) {
  sim_->step(steps);
}

double PumaWorld::time() const {
  return sim_->time();
}

Vec3 PumaWorld::truePoint() const {
  const double* p = sim_->data()->site_xpos + 3 * site_id_;
  return Vec3(p[0], p[1], p[2]);
}

TipContact PumaWorld::contact() const {
  TipContact c;
  for (const ContactForce& f : sim_->contacts()) {
    if (f.geom1 != tip_geom_ && f.geom2 != tip_geom_) continue;
    c.normal_force += std::abs(f.force.dot(f.normal));
  }
  c.in_contact = c.normal_force > 0;
  return c;
}

void PumaWorld::render(Frame& frame) {
  if (!renderer_)
    renderer_ = std::make_unique<OffscreenRenderer>(*sim_, options_.width, options_.height);
  renderer_->render(*sim_, camera_id_, frame);
}

}  // namespace viscon::physics
