#include "viscon/control/type_two_law.h"

#include <cmath>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool TypeTwoOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(speed)) return fail("TypeTwoOptions.speed: expected a finite number (m/s)");
  if (!std::isfinite(travel) || !(travel > 0.0))
    return fail("TypeTwoOptions.travel: expected a finite number > 0 (m)");
  return true;
}

TypeTwoLaw::TypeTwoLaw(CorrectionStep step, const VisualSurface& surface, double tau1,
                       const TypeTwoOptions& options)
    : step_(std::move(step)), ws_(step_.model()), options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
  requireFinite(tau1, "TypeTwoLaw tau1");
  const ImageCoords im = surface.image(tau1);
  target_ = Vec2(im.xi, im.xj);
  // The generating line as the controller knows it: its camera's ray through X'(τ₁).
  const Camera& cam = step_.camera();
  direction_ = (cam.centre() - cam.unprojectAtDepth(target_, 1.0)).normalized();
}

LawCommand TypeTwoLaw::command(const ServoInput& input) {
  LawCommand cmd;
  const PointEstimate est = step_.estimate(input.q, ws_);
  Vec2 error = Vec2::Zero();
  if (input.image.valid) {
    error = target_ - step_.camera().fromPixel(input.image.pixel);
    cmd.image_error_px = error.norm() / step_.camera().sensor().pixel_width;
  }
  cmd.step = step_.correct(est, error, options_.speed * direction_);
  cmd.qdot = cmd.step.qdot;
  if (!cmd.step.ok || (!input.image.valid && input.image.frame >= 0)) {
    cmd.status = LawStatus::kNoImage;
    cmd.qdot.setZero();
    return cmd;
  }
  if (start_depth_ < 0) start_depth_ = cmd.step.depth;
  if (std::abs(cmd.step.depth - start_depth_) >= options_.travel) cmd.status = LawStatus::kDone;
  return cmd;
}

}  // namespace viscon
