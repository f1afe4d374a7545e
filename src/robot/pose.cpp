#include "viscon/robot/pose.h"

#include <cmath>
#include <string>

#include "viscon/common/error.h"

namespace viscon {

void requireValidPose(const Pose& pose, std::string_view what) {
  if (!pose.rotation.allFinite() || !pose.position.allFinite())
    throw InputError(std::string(what) + ": expected a finite pose");
  const double orth = (pose.rotation.transpose() * pose.rotation - Mat3::Identity()).norm();
  const double det = pose.rotation.determinant();
  if (orth > 1e-9 || std::abs(det - 1.0) > 1e-9) {
    throw InputError(std::string(what) +
                     ": expected a proper rotation (R^T R = I and det R = +1 to 1e-9)");
  }
}

}  // namespace viscon
