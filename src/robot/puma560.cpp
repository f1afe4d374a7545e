#include "viscon/robot/puma560.h"

#include <numbers>

namespace viscon::puma560 {

namespace {
constexpr double kPi = std::numbers::pi;

JointVector joints(double q1, double q2, double q3, double q4, double q5, double q6) {
  JointVector q;
  q << q1, q2, q3, q4, q5, q6;
  return q;
}
}  // namespace

std::array<DhLink, kArmJoints> dhTable() {
  //       a        alpha      d        offset
  return {{{0.0, kPi / 2, 0.0, 0.0},
           {0.4318, 0.0, 0.0, 0.0},
           {0.0203, -kPi / 2, 0.15005, 0.0},
           {0.0, kPi / 2, 0.4318, 0.0},
           {0.0, -kPi / 2, 0.0, 0.0},
           {0.0, 0.0, 0.0, 0.0}}};
}

JointLimits jointLimits() {
  return JointLimits::fromDegrees(joints(-160, -45, -225, -110, -100, -266),
                                  joints(160, 225, 45, 170, 100, 266));
}

DhChain model(const Pose& tool) { return DhChain(dhTable(), jointLimits(), tool, "PUMA 560"); }

JointVector qz() { return JointVector::Zero(); }
JointVector qr() { return joints(0, kPi / 2, -kPi / 2, 0, 0, 0); }
JointVector qs() { return joints(0, 0, -kPi / 2, 0, 0, 0); }
JointVector qn() { return joints(0, kPi / 4, kPi, 0, kPi / 4, 0); }

}  // namespace viscon::puma560
