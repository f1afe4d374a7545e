#include "viscon/control/correction_step.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool CorrectionOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(gain) || gain < 0.0)
    return fail("CorrectionOptions.gain: expected a finite number >= 0 (1/s)");
  if (!std::isfinite(max_speed) || !(max_speed > 0.0))
    return fail("CorrectionOptions.max_speed: expected a finite number > 0 (m/s)");
  return dls.isValid(why);
}

namespace {
const CorrectionOptions& validated(const CorrectionOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  return options;
}
}  // namespace

CorrectionStep::CorrectionStep(DhChain model, Camera camera, const Vec3& point_in_tool,
                               const CorrectionOptions& options)
    : model_(std::move(model)),
      camera_(std::move(camera)),
      point_(point_in_tool),
      options_(validated(options)),
      dls_(options.dls) {
  requireFinite(point_in_tool, "CorrectionStep point_in_tool");
}

PointEstimate CorrectionStep::estimate(const JointVector& q, KinematicsWorkspace& ws) const {
  PointEstimate e;
  const PointKinematics k = model_.pointKinematics(q, point_, ws);
  e.point = k.point;
  e.jacobian = k.jacobian.topRows<3>();
  e.projection = camera_.project(e.point);
  return e;
}

void CorrectionStep::toJoints(const PointEstimate& estimate, const Vec3& velocity,
                              CorrectionResult& out) const {
  Vec3 v = velocity;
  const double speed = v.norm();
  if (speed > options_.max_speed) v *= options_.max_speed / speed;
  // The DLS of DampedLeastSquares::solve (same schedule, same result), through the 3×3
  // J Jᵀ = U Σ² Uᵀ instead of the 3×6 SVD: q̇ = Σ_i Jᵀ u_i (u_iᵀ ṗ) / (σ_i² + λ²), which is
  // Σ_i σ_i/(σ_i² + λ²) v_i u_iᵀ ṗ with v_i = Jᵀ u_i / σ_i. The closed-form 3×3 eigen
  // solver is several times cheaper than the SVD, which dominated the step after KDL.
  const Mat36& J = estimate.jacobian;
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(J * J.transpose());
  const Vec3 sigma2 = eig.eigenvalues().cwiseMax(0.0);  // ascending
  out.min_singular_value = std::sqrt(sigma2(0));
  out.damping = dls_.dampingFor(out.min_singular_value);
  const double lambda2 = out.damping * out.damping;
  const Vec3 utv = eig.eigenvectors().transpose() * v;
  Vec3 w = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const double denom = sigma2(i) + lambda2;
    if (denom > 0.0) w(i) = utv(i) / denom;
  }
  out.velocity = v;
  out.qdot = J.transpose() * (eig.eigenvectors() * w);
}

CorrectionResult CorrectionStep::correct(const PointEstimate& estimate, const Vec2& error,
                                         const Vec3& nominal) const {
  CorrectionResult out;
  out.image_error = error;
  if (!estimate.ok()) return out;  // no depth: no J_v⁻¹, and no command
  out.ok = true;
  out.depth = camera_.depth(estimate.point);
  // Paper Fig. 2: ṗ = k J_v⁻¹ e with J_v⁻¹ = (1/X'_K) I₂, applied along I and J.
  out.correction = camera_.correction(estimate.projection.image, error, options_.gain);
  toJoints(estimate, nominal + out.correction, out);
  return out;
}

CorrectionResult CorrectionStep::compute(const JointVector& q, const Vec2& measured_xy,
                                         const Vec2& desired_xy, const Vec3& nominal,
                                         KinematicsWorkspace& ws) const {
  return correct(estimate(q, ws), desired_xy - measured_xy, nominal);
}

CorrectionResult CorrectionStep::computeFromPixels(const JointVector& q, const Vec2& measured_uv,
                                                   const Vec2& desired_uv, const Vec3& nominal,
                                                   KinematicsWorkspace& ws) const {
  return compute(q, camera_.fromPixel(measured_uv), camera_.fromPixel(desired_uv), nominal, ws);
}

}  // namespace viscon
