// A 6-joint revolute serial arm described by a standard DH table: forward kinematics and
// the Jacobian of a distinguished point P̂ on the tool.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "viscon/common/types.h"
#include "viscon/robot/dh_link.h"
#include "viscon/robot/joint_limits.h"
#include "viscon/robot/kinematics_workspace.h"
#include "viscon/robot/pose.h"
#include "viscon/robot/robot_types.h"

namespace viscon {

namespace detail {
struct KdlChainModel;  // the KDL chain; private to src/robot
}  // namespace detail

/// Pose of the tool frame, position of P̂ and the geometric Jacobian of P̂, all in the base
/// frame, from one evaluation at q.
struct PointKinematics {
  Pose tool;        ///< tool frame in the base frame
  Vec3 point;       ///< P̂ in the base frame, metres
  Mat6 jacobian;    ///< [v_P̂; ω] = jacobian · q̇ (rows: m/s then rad/s, per rad/s)
};

/// An immutable 6R serial arm (DESIGN §4): six revolute links in the standard DH
/// convention (see DhLink), the base frame 0 at the first joint, the flange frame 6 at the
/// last link, and a fixed tool transform T_6←tool. The tool frame in the base frame is
///   T_0←tool(q) = A_1(q_1) ··· A_6(q_6) · tool.
/// The distinguished point P̂ (DESIGN §2–4) is given per call by its coordinates in the tool
/// frame. Built once (through KDL, privately); copies share the same model and may be
/// used from many threads, each with its own KinematicsWorkspace.
///
/// Kinematics calls do not check joint limits (use limits().check(q)); they throw
/// InputError on a non-finite q or point and are allocation-free otherwise.
class DhChain {
 public:
  /// Throws InputError on a non-finite DH parameter (naming the link, 1-based) or a tool
  /// pose that is not finite and proper orthonormal. `name` labels messages and reports.
  DhChain(const std::array<DhLink, kArmJoints>& links, const JointLimits& limits,
          const Pose& tool = Pose::identity(), std::string name = "arm");

  /// The DH table, joint 1 first.
  const std::array<DhLink, kArmJoints>& links() const { return links_; }
  /// Joint limits (radians); not applied by the kinematics calls.
  const JointLimits& limits() const { return limits_; }
  /// T_6←tool: the tool frame in the flange frame 6.
  const Pose& tool() const { return tool_; }
  /// The label used in messages.
  const std::string& name() const { return name_; }

  /// The same arm with another tool transform T_6←tool.
  DhChain withTool(const Pose& tool) const;

  /// T_0←tool(q): the tool frame in the base frame.
  Pose toolPose(const JointVector& q, KinematicsWorkspace& ws) const;
  /// P̂ in the base frame (metres), for `point` = P̂ in the tool frame (metres).
  Vec3 pointPosition(const JointVector& q, const Vec3& point, KinematicsWorkspace& ws) const;
  /// The 6×6 geometric Jacobian of P̂ in the base frame: rows 0–2 give P̂'s linear velocity
  /// (m/s per rad/s), rows 3–5 the tool's angular velocity (rad/s per rad/s).
  Mat6 pointJacobian(const JointVector& q, const Vec3& point, KinematicsWorkspace& ws) const;
  /// The 3×6 position Jacobian ∂P̂/∂q (base frame, m/rad): rows 0–2 of pointJacobian.
  Mat36 positionJacobian(const JointVector& q, const Vec3& point,
                         KinematicsWorkspace& ws) const;
  /// Tool pose, P̂ and the Jacobian of P̂ from one evaluation (what a servo loop needs).
  PointKinematics pointKinematics(const JointVector& q, const Vec3& point,
                                  KinematicsWorkspace& ws) const;

 private:
  friend class KinematicsWorkspace;
  KinematicsWorkspace::Impl& scratch(KinematicsWorkspace& ws) const;

  std::array<DhLink, kArmJoints> links_;
  JointLimits limits_;
  Pose tool_;
  std::string name_;
  std::shared_ptr<const detail::KdlChainModel> model_;
};

}  // namespace viscon
