#include "viscon/control/type_one_law.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool TypeOneOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(speed)) return fail("TypeOneOptions.speed: expected a finite number (m/s)");
  if (!std::isfinite(tau_end)) return fail("TypeOneOptions.tau_end: expected a finite number");
  return true;
}

TypeOneLaw::TypeOneLaw(CorrectionStep step, VisualSurface surface, double tau_start,
                       const TypeOneOptions& options)
    : step_(std::move(step)),
      ws_(step_.model()),
      surface_(std::move(surface)),
      options_(options),
      tau_(tau_start) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
  requireFinite(tau_start, "TypeOneLaw tau_start");
}

LawCommand TypeOneLaw::command(const ServoInput& input) {
  LawCommand cmd;
  const PointEstimate est = step_.estimate(input.q, ws_);
  if (input.image.valid && input.image.frame != frame_) {
    // A new frame: the nearest image-curve point and the normal error (computed once per
    // frame; between frames the latest one is reused, the asynchronous correction).
    frame_ = input.image.frame;
    const Vec2 p = step_.camera().fromPixel(input.image.pixel);
    tau_ = surface_.imageDistance(p).tau;
    const ImageCoords a = surface_.image(tau_);
    // The image-curve tangent by a central difference inside the feature's range.
    const double h = 1e-6 * (surface_.tauMax() - surface_.tauMin());
    const double t0 = std::max(surface_.tauMin(), tau_ - h);
    const double t1 = std::min(surface_.tauMax(), tau_ + h);
    const ImageCoords i0 = surface_.image(t0), i1 = surface_.image(t1);
    const Vec2 tangent = Vec2(i1.xi - i0.xi, i1.xj - i0.xj).normalized();
    const Vec2 normal = rotateCcw90(tangent);
    // Only the error normal to the image curve is corrected (Type I).
    error_ = (Vec2(a.xi, a.xj) - p).dot(normal) * normal;
  }
  const Vec2 error = input.image.valid ? error_ : Vec2::Zero();
  cmd.image_error_px = error.norm() / step_.camera().sensor().pixel_width;
  const Vec3 tangent = surface_.feature().derivative(tau_).normalized();
  cmd.step = step_.correct(est, error, options_.speed * tangent);
  cmd.qdot = cmd.step.qdot;
  if (!cmd.step.ok || (!input.image.valid && input.image.frame >= 0)) {
    cmd.status = LawStatus::kNoImage;
    cmd.qdot.setZero();
  } else if (input.image.valid &&
             (options_.speed >= 0 ? tau_ >= options_.tau_end : tau_ <= options_.tau_end)) {
    cmd.status = LawStatus::kDone;
  }
  return cmd;
}

}  // namespace viscon
