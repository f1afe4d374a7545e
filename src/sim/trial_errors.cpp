#include "trial_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "viscon/common/check.h"

namespace viscon::sim_detail {

Vec2 TrialNormalSensor::sense(const Vec2& a, const Vec2& b) {
  Vec2 n = a;
  if (a != b) {
    const double u = rng_.uniform();
    if (u < 0.4)
      n = a;
    else if (u < 0.8)
      n = b;
    else {
      const Vec2 m = (1.0 - (u - 0.8) / 0.2) * a + ((u - 0.8) / 0.2) * b;
      n = m.norm() > 1e-12 ? Vec2(m.normalized()) : a;
    }
  }
  return rotated(n, rng_.symmetric(delta_, 0.3));
}

}  // namespace viscon::sim_detail
