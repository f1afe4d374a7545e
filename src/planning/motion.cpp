#include "viscon/planning/motion.h"

#include <cmath>
#include <numbers>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

void MotionModel::validate() const {
  if (!velocity.allFinite() || velocity.norm() == 0.0)
    throw InputError("motion: velocity must be finite and non-zero, got " + format(velocity));
  if (!std::isfinite(cone_half_angle) || cone_half_angle < 0.0 ||
      cone_half_angle >= std::numbers::pi / 2)
    throw InputError("motion: control cone half-angle must be in [0, 90) degrees, got " +
                     format(cone_half_angle * 180.0 / std::numbers::pi) + " degrees");
  if (!std::isfinite(friction) || friction < 0.0)
    throw InputError("motion: friction must be finite and >= 0, got " + format(friction));
}

Vec2 MotionModel::unitVelocity() const { return velocity.normalized(); }

ConeDirections coneDirections(const MotionModel& motion) {
  motion.validate();
  ConeDirections out;
  out.centre = motion.unitVelocity();
  // 1e-12 rad of margin dominates the rounding of cos/sin and of the rotation (≈ 1e-16).
  const double grow = motion.cone_half_angle == 0.0 ? 0.0 : 1e-12;
  out.left = rotated(out.centre, motion.cone_half_angle + grow);
  out.right = rotated(out.centre, -(motion.cone_half_angle + grow));
  return out;
}

}  // namespace viscon
