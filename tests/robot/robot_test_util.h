// Shared helpers for the robot tests: random configurations and an independent,
// plain-Eigen forward kinematics (no KDL, no viscon kinematics).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "viscon/robot/dh_link.h"
#include "viscon/robot/robot_types.h"

namespace viscon::test {

/// A configuration drawn uniformly from [-pi, pi]^6.
inline JointVector randomJoints(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = u(rng);
  return q;
}

/// The standard DH matrix Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha), written out.
inline Eigen::Matrix4d dhMatrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return m;
}

/// T_0←6(q) as the product of the six DH matrices.
inline Eigen::Matrix4d handForward(const std::array<DhLink, kArmJoints>& links,
                                   const JointVector& q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < kArmJoints; ++i) {
    const DhLink& l = links[static_cast<size_t>(i)];
    t = t * dhMatrix(l.a, l.alpha, l.d, q[i] + l.offset);
  }
  return t;
}

}  // namespace viscon::test
