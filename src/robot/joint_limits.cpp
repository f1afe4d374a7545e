#include "viscon/robot/joint_limits.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::string deg(double radians) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", radians / kDeg);
  return buf;
}
}  // namespace

JointLimits::JointLimits(const JointVector& lower, const JointVector& upper)
    : lower_(lower), upper_(upper) {
  for (int i = 0; i < kArmJoints; ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || !(lower[i] <= upper[i])) {
      throw InputError("joint limits: joint " + std::to_string(i + 1) + " has range [" +
                       deg(lower[i]) + ", " + deg(upper[i]) +
                       "] deg; expected non-NaN bounds with lower <= upper");
    }
  }
}

JointLimits JointLimits::unlimited() {
  const double inf = std::numeric_limits<double>::infinity();
  return JointLimits(JointVector::Constant(-inf), JointVector::Constant(inf));
}

JointLimits JointLimits::fromDegrees(const JointVector& lower_deg, const JointVector& upper_deg) {
  return JointLimits(lower_deg * kDeg, upper_deg * kDeg);
}

int JointLimits::firstViolation(const JointVector& q) const {
  for (int i = 0; i < kArmJoints; ++i) {
    // Written so that NaN fails the test.
    if (!(q[i] >= lower_[i] && q[i] <= upper_[i])) return i;
  }
  return -1;
}

void JointLimits::check(const JointVector& q, std::string_view what) const {
  const int i = firstViolation(q);
  if (i < 0) return;
  std::string message(what);
  message.append(": joint ").append(std::to_string(i + 1)).append(" = ");
  message.append(std::isnan(q[i]) ? std::string("NaN") : deg(q[i]) + " deg");
  message.append(" is outside its limits [").append(deg(lower_[i])).append(", ");
  message.append(deg(upper_[i])).append("] deg");
  throw InputError(message);
}

JointVector JointLimits::clamp(const JointVector& q) const {
  JointVector out = q;
  for (int i = 0; i < kArmJoints; ++i) {
    if (q[i] < lower_[i]) out[i] = lower_[i];
    if (q[i] > upper_[i]) out[i] = upper_[i];
  }
  return out;
}

}  // namespace viscon
