#include "viscon/control/correction_step.h"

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
  const DlsResult r = dls_.solve(estimate.jacobian, v);
  out.velocity = v;
  out.qdot = r.qdot;
  out.damping = r.damping;
  out.min_singular_value = r.min_singular_value;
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

CorrectionResult CorrectionStep::computeFromPixels(const JointVector& q,
                                                   const Vec2& measured_uv,
                                                   const Vec2& desired_uv,
                                                   const Vec3& nominal,
                                                   KinematicsWorkspace& ws) const {
  return compute(q, camera_.fromPixel(measured_uv), camera_.fromPixel(desired_uv), nominal,
                 ws);
}

}  // namespace viscon
