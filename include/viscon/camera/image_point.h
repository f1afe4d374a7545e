// The result of the perspective projection of paper eq. (1).
#pragma once

#include <string_view>

namespace viscon {

/// Why a projection has or has no image.
enum class ProjectionStatus {
  kOk,            ///< in front of the centre of projection: the image exists
  kAtCentre,      ///< at the centre's depth (z = d_f): no image
  kBehindCentre,  ///< behind the centre (z > d_f): no image
};

std::string_view toString(ProjectionStatus status);

/// Classifies a point by its depth in front of the centre of projection (metres, along -K)
/// for focal length d_f > 0: kOk when depth > 1e-12 d_f, kAtCentre within that tolerance of
/// zero, kBehindCentre below it or when depth is NaN.
ProjectionStatus depthStatus(double depth, double focal_length);

/// Image coordinates of eq. (1): (X'_I, X'_J) in metres on the image plane, measured from
/// r0 along I and J, and X'_K = d_f / depth (dimensionless, > 0), where the depth is the
/// distance from the point to the centre of projection measured along -K.
struct ImageCoords {
  double xi = 0;  ///< X'_I, metres
  double xj = 0;  ///< X'_J, metres (0 for a 2-D camera)
  double xk = 0;  ///< X'_K = d_f / depth
};

/// A projection with its status. When `status != kOk`, `image` is all zeros, never NaN.
struct Projection {
  ProjectionStatus status = ProjectionStatus::kAtCentre;
  ImageCoords image;
  bool ok() const { return status == ProjectionStatus::kOk; }
};

}  // namespace viscon
