#include "viscon/robot/damped_least_squares.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "viscon/common/error.h"

namespace viscon {

namespace {

// q̇ = Σ_i σ_i / (σ_i² + λ²) v_i (u_iᵀ ẋ) over the Rows singular triplets of the Rows×6 J.
// Fixed sizes throughout, so the SVD and the sum live on the stack.
template <int Rows>
DlsResult solveSvd(const DampedLeastSquares& dls, const Eigen::Matrix<double, Rows, 6>& J,
                   const Eigen::Matrix<double, Rows, 1>& xdot) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, Rows, 6>> svd(
      J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();  // descending
  DlsResult result;
  result.min_singular_value = sigma(Rows - 1);
  result.damping = dls.dampingFor(result.min_singular_value);
  const double lambda2 = result.damping * result.damping;
  const Eigen::Matrix<double, Rows, 1> utx = svd.matrixU().transpose() * xdot;
  for (int i = 0; i < Rows; ++i) {
    const double s = sigma(i);
    const double denom = s * s + lambda2;
    // denom == 0 only for s == 0 with no damping, which the schedule excludes unless the
    // threshold is 0 (rejected by DlsOptions::isValid); skip such a direction regardless.
    if (denom > 0.0) result.qdot += (s / denom * utx(i)) * svd.matrixV().col(i);
  }
  return result;
}

}  // namespace

bool DlsOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(singular_threshold) || !(singular_threshold > 0.0))
    return fail("DlsOptions.singular_threshold: expected a finite number > 0");
  if (!std::isfinite(max_damping) || !(max_damping > 0.0))
    return fail("DlsOptions.max_damping: expected a finite number > 0");
  return true;
}

DampedLeastSquares::DampedLeastSquares(const DlsOptions& options) : options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

double DampedLeastSquares::dampingFor(double min_singular_value) const {
  const double ratio = min_singular_value / options_.singular_threshold;
  if (!(ratio < 1.0)) return 0.0;
  const double r = std::max(0.0, ratio);
  return options_.max_damping * std::sqrt(1.0 - r * r);
}

DlsResult DampedLeastSquares::solve(const Mat6& jacobian, const Vec6& xdot) const {
  if (!jacobian.allFinite())
    throw InputError("damped least squares: expected a finite 6x6 Jacobian");
  if (!xdot.allFinite())
    throw InputError("damped least squares: expected a finite spatial velocity [v; w]");
  return solveSvd<6>(*this, jacobian, xdot);
}

DlsResult DampedLeastSquares::solve(const Mat36& jacobian, const Vec3& pdot) const {
  if (!jacobian.allFinite())
    throw InputError("damped least squares: expected a finite 3x6 position Jacobian");
  if (!pdot.allFinite())
    throw InputError("damped least squares: expected a finite point velocity");
  return solveSvd<3>(*this, jacobian, pdot);
}

}  // namespace viscon
