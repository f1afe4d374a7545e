#include "viscon/robot/dh_chain.h"

#include <array>
#include <cmath>
#include <utility>

#include "kdl_chain_model.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {


void requireFiniteLinks(const std::array<DhLink, kArmJoints>& links) {
  for (int i = 0; i < kArmJoints; ++i) {
    const DhLink& l = links[static_cast<size_t>(i)];
    if (!std::isfinite(l.a) || !std::isfinite(l.alpha) || !std::isfinite(l.d) ||
        !std::isfinite(l.offset)) {
      throw InputError("DH table: link " + std::to_string(i + 1) +
                       " has a non-finite parameter; expected finite a, d (m), alpha, "
                       "offset (rad)");
    }
  }
}

}  // namespace

DhChain::DhChain(const std::array<DhLink, kArmJoints>& links, const JointLimits& limits,
                 const Pose& tool, std::string name)
    : links_(links), limits_(limits), tool_(tool), name_(std::move(name)) {
  requireFiniteLinks(links_);
  requireValidPose(tool_, "tool transform of " + name_);
  model_ = detail::buildKdlChain(links_, tool_);
}

DhChain DhChain::withTool(const Pose& tool) const { return DhChain(links_, limits_, tool, name_); }

KinematicsWorkspace::Impl& DhChain::scratch(KinematicsWorkspace& ws) const {
  // Copies of a chain share model_, so their workspaces are interchangeable.
  if (!ws.impl_ || ws.impl_->model != model_)
    throw InputError("kinematics workspace: it was built for a different chain than '" +
                     name_ + "'; build one with KinematicsWorkspace(chain)");
  return *ws.impl_;
}

Pose DhChain::toolPose(const JointVector& q, KinematicsWorkspace& ws) const {
  requireFiniteJoints(q, "joint vector q");
  KinematicsWorkspace::Impl& w = scratch(ws);
  w.q.data = q;
  const int rc = w.fk.JntToCart(w.q, w.tip);
  VISCON_CHECK(rc >= 0, "KDL forward kinematics failed");
  Pose pose;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.rotation(r, c) = w.tip.M(r, c);
    pose.position[r] = w.tip.p(r);
  }
  return pose;
}

Vec3 DhChain::pointPosition(const JointVector& q, const Vec3& point,
                            KinematicsWorkspace& ws) const {
  requireFinite(point, "distinguished point P (tool frame)");
  return toolPose(q, ws) * point;
}

PointKinematics DhChain::pointKinematics(const JointVector& q, const Vec3& point,
                                         KinematicsWorkspace& ws) const {
  requireFiniteJoints(q, "joint vector q");
  requireFinite(point, "distinguished point P (tool frame)");
  (void)scratch(ws);  // the same workspace contract as the KDL calls
  // The DH recursion in closed form with fixed-size Eigen types (the servo loop's hot path;
  // toolPose() goes through KDL, and the tests check that both agree to 1e-12):
  //   A_i = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i),  θ_i = q_i + offset_i,
  // with joint i turning about z_{i−1} through o_{i−1}.
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  std::array<Vec3, kArmJoints> z, o;
  for (int i = 0; i < kArmJoints; ++i) {
    const DhLink& l = links_[static_cast<std::size_t>(i)];
    z[static_cast<std::size_t>(i)] = R.col(2);
    o[static_cast<std::size_t>(i)] = p;
    const double th = q[i] + l.offset;
    const double ct = std::cos(th), st = std::sin(th);
    const double ca = std::cos(l.alpha), sa = std::sin(l.alpha);
    Mat3 A;
    A << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
    p += R * Vec3(l.a * ct, l.a * st, l.d);
    R = R * A;
  }
  PointKinematics out;
  out.tool.rotation = R * tool_.rotation;
  out.tool.position = p + R * tool_.position;
  out.point = out.tool.position + out.tool.rotation * point;
  for (int i = 0; i < kArmJoints; ++i) {
    const Vec3& zi = z[static_cast<std::size_t>(i)];
    out.jacobian.block<3, 1>(0, i) = zi.cross(out.point - o[static_cast<std::size_t>(i)]);
    out.jacobian.block<3, 1>(3, i) = zi;
  }
  return out;
}

Mat6 DhChain::pointJacobian(const JointVector& q, const Vec3& point,
                            KinematicsWorkspace& ws) const {
  return pointKinematics(q, point, ws).jacobian;
}

Mat36 DhChain::positionJacobian(const JointVector& q, const Vec3& point,
                                KinematicsWorkspace& ws) const {
  return pointKinematics(q, point, ws).jacobian.topRows<3>();
}

}  // namespace viscon
