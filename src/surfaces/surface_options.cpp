#include "viscon/surfaces/surface_options.h"

#include <cmath>
#include <cstdio>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool SurfaceOptions::isValid(std::string* why) const {
  std::string reason;
  if (!std::isfinite(lambda_min) || !std::isfinite(lambda_max))
    reason =
        "lambda range [" + format(lambda_min) + ", " + format(lambda_max) + "]: expected finite numbers";
  else if (!(lambda_min < lambda_max))
    reason = "lambda range [" + format(lambda_min) + ", " + format(lambda_max) +
             "]: expected lambda_min < lambda_max";
  if (why) *why = reason;
  return reason.empty();
}

void requireVisualPx(double visual_px) {
  if (!std::isfinite(visual_px) || visual_px < 0)
    throw InputError("visual_px: expected a finite number of pixels >= 0, got " + format(visual_px));
}

}  // namespace viscon
