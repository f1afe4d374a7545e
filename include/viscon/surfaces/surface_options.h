// Options shared by the 3-D and 2-D visual constraint surfaces.
#pragma once

#include <string>

namespace viscon {

/// How much of each generating line belongs to the surface, and what to call it.
///
/// The surface of paper eq. (2) is S(tau, lambda) = X(tau) + lambda (X'(tau) - X(tau)) for
/// lambda in [lambda_min, lambda_max]. The default [0, 1] runs from the feature (lambda = 0)
/// to its image on the image plane (lambda = 1), as in the paper. lambda > 1 extends the
/// surface from the image plane toward the centre of projection, lambda < 0 beyond the
/// feature away from the camera. The range must stay in front of the centre: every
/// S(tau, lambda) needs depth > 0 (the surface constructors check this).
struct SurfaceOptions {
  double lambda_min = 0.0;       ///< lower end of the lambda range (dimensionless)
  double lambda_max = 1.0;       ///< upper end of the lambda range, > lambda_min
  std::string name = "feature";  ///< names the surface's feature in error messages

  /// True when both ends are finite and lambda_min < lambda_max; otherwise false, with
  /// the reason in *why when why is not null.
  bool isValid(std::string* why = nullptr) const;
};

/// Throws InputError unless visual_px is finite and >= 0. `visual_px` is the camera's
/// feature localisation accuracy in pixels (DESIGN §3, scene key uncertainty.visual_px).
void requireVisualPx(double visual_px);

}  // namespace viscon
