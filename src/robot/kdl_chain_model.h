// The KDL side of DhChain and KinematicsWorkspace. Private to src/robot: KDL never appears
// in a public header.
#pragma once

#include <array>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <memory>

#include "viscon/robot/dh_link.h"
#include "viscon/robot/kinematics_workspace.h"
#include "viscon/robot/pose.h"
#include "viscon/robot/robot_types.h"

namespace viscon {

namespace detail {

/// Six RotZ segments with tips KDL::Frame::DH(a, α, d, offset), then one fixed segment
/// whose tip is the tool transform. The chain's tip is the tool frame.
struct KdlChainModel {
  KDL::Chain chain;
};

std::shared_ptr<const KdlChainModel> buildKdlChain(const std::array<DhLink, kArmJoints>& links,
                                                   const Pose& tool);

}  // namespace detail

/// Every KDL object a kinematics call needs, built once so that the calls do not allocate.
struct KinematicsWorkspace::Impl {
  explicit Impl(std::shared_ptr<const detail::KdlChainModel> m);

  std::shared_ptr<const detail::KdlChainModel> model;  // the solvers refer to model->chain
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac_solver;
  KDL::JntArray q;
  KDL::Jacobian jac;
  KDL::Frame tip;
};

}  // namespace viscon
