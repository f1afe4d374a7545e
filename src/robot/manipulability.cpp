#include "viscon/robot/manipulability.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "viscon/common/error.h"
#include "viscon/common/types.h"

namespace viscon {

namespace {
// sqrt(det(B Bᵀ)) of a 3×6 block; det(B Bᵀ) ≥ 0 in exact arithmetic (Cauchy–Binet), so a
// tiny negative rounding error is clamped to 0.
double blockMeasure(const Mat36& b) {
  const Mat3 g = b * b.transpose();
  return std::sqrt(std::max(0.0, g.determinant()));
}
}  // namespace

Manipulability manipulability(const Mat6& jacobian) {
  if (!jacobian.allFinite())
    throw InputError("manipulability: expected a finite 6x6 Jacobian");
  Manipulability m;
  // For a square J, sqrt(det(J Jᵀ)) = |det J|, without squaring the condition number.
  m.yoshikawa = std::abs(jacobian.determinant());
  m.translational = blockMeasure(jacobian.topRows<3>());
  m.rotational = blockMeasure(jacobian.bottomRows<3>());
  return m;
}

double yoshikawaMeasure(const Mat36& jacobian) {
  if (!jacobian.allFinite())
    throw InputError("manipulability: expected a finite 3x6 Jacobian");
  return blockMeasure(jacobian);
}

}  // namespace viscon
