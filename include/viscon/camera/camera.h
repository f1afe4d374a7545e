// The 3-D camera of paper eq. (1).
#pragma once

#include <optional>

#include "viscon/camera/image_point.h"
#include "viscon/camera/pinhole.h"
#include "viscon/camera/sensor.h"
#include "viscon/common/types.h"

namespace viscon {

/// A fixed perspective camera (paper §2, eq. 1; DESIGN §2).
///
/// The image plane has origin r0 and orthonormal axes I, J; its normal is K = I x J; the
/// centre of projection is c = r0 + d_f K. For a world point X with local coordinates
/// x = (X - r0)·I, y = (X - r0)·J, z = (X - r0)·K, eq. (1) gives
///   X'_I = -d_f x / (z - d_f),  X'_J = -d_f y / (z - d_f),  X'_K = -d_f / (z - d_f).
/// The scene lies at z < 0; the image point X' = r0 + X'_I I + X'_J J lies on the segment
/// from X to c (a non-inverted image). Points with z >= d_f have no image.
///
/// Camera is an immutable value: construct it once, query it from many threads. Every
/// member is allocation-free.
class Camera {
 public:
  /// From the paper's parameters. `I` and `J` must be unit length and orthogonal (to
  /// 1e-9), `focal_length` > 0 (metres), and `sensor` valid; otherwise InputError.
  Camera(const Vec3& r0, const Vec3& I, const Vec3& J, double focal_length,
         const Sensor& sensor);

  /// From the centre of projection and an orientation whose columns are I, J, K in world
  /// coordinates (a rotation matrix: orthonormal, det +1, to 1e-9).
  static Camera fromCentre(const Vec3& centre, const Mat3& orientation, double focal_length,
                           const Sensor& sensor);

  /// A camera at `centre` looking at `target`, with `up` (not parallel to the viewing
  /// direction) giving the image's J axis: K = (centre - target)/|.|, I = up x K / |.|,
  /// J = K x I.
  static Camera lookAt(const Vec3& centre, const Vec3& target, const Vec3& up,
                       double focal_length, const Sensor& sensor);

  /// From a pinhole model (OpenCV/ViSP convention, see PinholeModel) and the metric focal
  /// length d_f, which fixes the pixel pitch: pixel_width = d_f / fx. Throws InputError on
  /// a rotation that is not proper orthonormal, fx, fy <= 0 or an empty image.
  static Camera fromPinhole(const PinholeModel& pinhole, double focal_length);

  /// The pinhole model of this camera: R rows are I, -J, -K; t = -R c; fx = d_f /
  /// pixel_width, fy = d_f / pixel_height; cx, cy from the sensor.
  PinholeModel toPinhole() const;

  const Vec3& origin() const { return r0_; }  ///< r0, the image plane's origin
  const Vec3& axisI() const { return i_; }
  const Vec3& axisJ() const { return j_; }
  const Vec3& axisK() const { return k_; }    ///< image plane normal, toward the centre
  const Vec3& centre() const { return c_; }   ///< centre of projection c = r0 + d_f K
  double focalLength() const { return df_; }  ///< d_f, metres
  const Sensor& sensor() const { return sensor_; }

  /// (x, y, z) of eq. (1): coordinates of X in the image-plane frame (r0; I, J, K).
  Vec3 toLocal(const Vec3& X) const;
  /// Inverse of toLocal.
  Vec3 fromLocal(const Vec3& local) const;
  /// Depth of X in front of the centre, d_f - z (metres; <= 0 at or behind the centre).
  double depth(const Vec3& X) const;

  /// Eq. (1). A point within 1e-12 d_f of the centre's depth is kAtCentre; beyond it,
  /// kBehindCentre. Never returns NaN.
  Projection project(const Vec3& X) const;

  /// Eq. (1) for a point that must have an image; throws InputError naming `what` when it
  /// is at or behind the centre.
  ImageCoords projectOrThrow(const Vec3& X, const char* what = "point") const;

  /// The image point X' = r0 + X'_I I + X'_J J in world coordinates.
  Vec3 imagePoint(const ImageCoords& image) const;

  /// Inverse map of eq. (1): the world point whose image coordinates are (X'_I, X'_J,
  /// X'_K). Requires X'_K > 0 (InputError otherwise):
  ///   z = d_f (1 - 1/X'_K),  x = X'_I / X'_K,  y = X'_J / X'_K.
  Vec3 unproject(const ImageCoords& image) const;

  /// The world point on the projection ray of image point (X'_I, X'_J) at `depth` > 0
  /// from the centre along -K.
  Vec3 unprojectAtDepth(const Vec2& image_xy, double depth) const;

  /// Image-plane coordinates (X'_I, X'_J) in metres -> pixel coordinates (u, v).
  Vec2 toPixel(const Vec2& image_xy) const;
  /// Pixel coordinates (u, v) -> image-plane coordinates (X'_I, X'_J) in metres.
  Vec2 fromPixel(const Vec2& uv) const;
  /// Pixel coordinates of X, or nothing when X has no image.
  std::optional<Vec2> projectToPixel(const Vec3& X) const;

  /// True iff image-plane point (X'_I, X'_J) lies on the sensor (edges included).
  bool onSensor(const Vec2& image_xy) const;
  /// True iff X is in front of the centre and its image lies on the sensor.
  bool inFieldOfView(const Vec3& X) const;

  /// J_v of eq. (3) for motion parallel to the image plane:
  /// d(X'_I, X'_J)/d(x, y) = X'_K I_2.
  static Mat2 imageJacobianParallel(const ImageCoords& image);
  /// Its inverse, (1 / X'_K) I_2 = ((d_f - z) / d_f) I_2.
  static Mat2 imageJacobianParallelInverse(const ImageCoords& image);
  /// The full 2x3 Jacobian d(X'_I, X'_J)/d(x, y, z) in the image-plane frame:
  /// [[X'_K, 0, X'_I X'_K / d_f], [0, X'_K, X'_J X'_K / d_f]].
  Mat23 imageJacobianLocal(const ImageCoords& image) const;
  /// The full Jacobian with respect to the world coordinates of X (InputError when X has
  /// no image): imageJacobianLocal · [I J K]^T.
  Mat23 imageJacobian(const Vec3& X) const;

  /// The Cartesian correction of paper Fig. 2: for a point whose image is `image` and an
  /// image error `error` = desired - actual (metres on the image plane), the world
  /// velocity gain · J_v^{-1} error, applied perpendicular to K:
  ///   gain / X'_K · (error_I I + error_J J).
  Vec3 correction(const ImageCoords& image, const Vec2& error, double gain = 1.0) const;
  /// As correction(), with the image error given in pixels (u, v).
  Vec3 correctionFromPixels(const ImageCoords& image, const Vec2& error_px,
                            double gain = 1.0) const;

 private:
  Vec3 r0_, i_, j_, k_, c_;
  double df_;
  Sensor sensor_;
};

}  // namespace viscon
