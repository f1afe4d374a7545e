#include "viscon/robot/robot_types.h"

#include <cmath>
#include <string>

#include "viscon/common/error.h"

namespace viscon {

JointVector toJointVector(std::span<const double> values, std::string_view what) {
  if (values.size() != static_cast<size_t>(kArmJoints)) {
    throw InputError(std::string(what) + ": expected " + std::to_string(kArmJoints) +
                     " joint angles (radians), got " + std::to_string(values.size()));
  }
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = values[static_cast<size_t>(i)];
  requireFiniteJoints(q, what);
  return q;
}

void requireFiniteJoints(const JointVector& q, std::string_view what) {
  if (q.allFinite()) return;
  for (int i = 0; i < kArmJoints; ++i) {
    if (!std::isfinite(q[i])) {
      std::string message(what);
      message.append(": joint ").append(std::to_string(i + 1)).append(" is ");
      message.append(std::isnan(q[i]) ? "NaN" : "infinite");
      message.append("; expected ").append(std::to_string(kArmJoints));
      message.append(" finite joint angles in radians");
      throw InputError(message);
    }
  }
}

}  // namespace viscon
