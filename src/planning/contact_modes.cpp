#include "viscon/planning/contact_modes.h"

#include <cmath>
#include <numbers>

namespace viscon {

namespace {

constexpr double kPi = std::numbers::pi;
// Angular slack that makes every closed-interval test conservative against rounding.
constexpr double kSlack = 1e-12;

// Does the circular interval [lo, hi] (hi − lo < 2π) meet the closed interval [a, b]
// (a ≤ b, both within [−π, π])?
bool meets(double lo, double hi, double a, double b) {
  for (int k = -1; k <= 1; ++k) {
    const double shift = 2.0 * kPi * k;
    if (lo + shift <= b && hi + shift >= a) return true;
  }
  return false;
}

}  // namespace

EdgeModes edgeModes(const Vec2& tangent, const MotionModel& motion) {
  motion.validate();
  const Vec2 t = tangent.normalized();
  const Vec2 n = rotateCcw90(t);
  const Vec2 v = motion.unitVelocity();
  // β: the angle of a velocity measured from −n toward +t, so d·n = −cos β, d·t = sin β.
  const double beta0 = std::atan2(v.dot(t), -v.dot(n));
  const double theta = motion.cone_half_angle + kSlack;
  const double lo = beta0 - theta, hi = beta0 + theta;
  const double phi = std::atan(motion.friction);
  const double half = kPi / 2;

  EdgeModes m;
  m.can_stick = meets(lo, hi, -phi - kSlack, phi + kSlack);
  m.slides_forward = meets(lo, hi, phi - kSlack, half + kSlack);
  m.slides_backward = meets(lo, hi, -half - kSlack, -phi + kSlack);
  m.can_leave = meets(lo, hi, half - kSlack, kPi) || meets(lo, hi, -kPi, -half + kSlack);
  // A cone that only grazes the edge (|β| = 90° at most) cannot push into it; a grazing
  // velocity still moves along the edge, so the slide flags stay.
  m.contact = meets(lo, hi, -half + kSlack, half - kSlack);
  return m;
}

ContactMode summarize(const EdgeModes& m) {
  if (!m.contact) return ContactMode::kNoContact;
  if (m.can_stick) return ContactMode::kStick;
  if (m.can_leave) return ContactMode::kLeave;
  if (m.slides_forward && m.slides_backward) return ContactMode::kSlideEither;
  return m.slides_forward ? ContactMode::kSlideForward : ContactMode::kSlideBackward;
}

const char* toString(ContactMode mode) {
  switch (mode) {
    case ContactMode::kNoContact: return "no contact";
    case ContactMode::kStick: return "stick";
    case ContactMode::kSlideForward: return "slide forward";
    case ContactMode::kSlideBackward: return "slide backward";
    case ContactMode::kSlideEither: return "slide either way";
    case ContactMode::kLeave: return "leave";
  }
  return "?";
}

}  // namespace viscon
