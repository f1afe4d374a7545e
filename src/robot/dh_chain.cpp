#include "viscon/robot/dh_chain.h"

#include <cmath>
#include <utility>

#include "kdl_chain_model.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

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
  requireFinite(point, "distinguished point P (tool frame)");
  PointKinematics out;
  out.tool = toolPose(q, ws);  // validates q and ws, fills w.q
  KinematicsWorkspace::Impl& w = *ws.impl_;
  const int rc = w.jac_solver.JntToJac(w.q, w.jac);
  VISCON_CHECK(rc >= 0, "KDL Jacobian failed");
  // KDL's Jacobian is that of the tool frame's origin O, in base coordinates, rows [v; ω].
  // P = O + r with r = R p, so v_P = v_O + ω × r = v_O − [r]× ω.
  const Vec3 r = out.tool.rotation * point;
  out.point = out.tool.position + r;
  out.jacobian = w.jac.data;
  out.jacobian.topRows<3>() -= skew(r) * out.jacobian.bottomRows<3>();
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
