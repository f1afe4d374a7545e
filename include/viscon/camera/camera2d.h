// The camera of a planar world: eq. (1) with J dropped, whose image is a line.
#pragma once

#include <optional>

#include "viscon/camera/camera.h"
#include "viscon/camera/image_point.h"
#include "viscon/camera/sensor.h"
#include "viscon/common/types.h"

namespace viscon {

/// A 2-D perspective camera (DESIGN §2): image line through r0 with unit axis I, normal
/// K = I rotated by +90 degrees, centre c = r0 + d_f K. For a planar point X with
/// x = (X - r0)·I, z = (X - r0)·K:
///   X'_I = -d_f x / (z - d_f),   X'_K = -d_f / (z - d_f).
/// It is the 3-D Camera with J = -e_z restricted to the plane z = 0 (see embed()).
/// The field of view is the wedge bounded by the rays from c through the sensor's ends.
class Camera2D {
 public:
  /// From the image line's origin r0 and unit axis I (to 1e-9), the focal length d_f > 0
  /// and a valid sensor; InputError otherwise.
  Camera2D(const Vec2& r0, const Vec2& I, double focal_length, const LineSensor& sensor);

  /// From the centre of projection and the viewing direction `look` (= -K, any non-zero
  /// length), as in the scene file. I is `look` rotated by +90 degrees.
  static Camera2D fromCentre(const Vec2& centre, const Vec2& look, double focal_length,
                             const LineSensor& sensor);

  const Vec2& origin() const { return r0_; }
  const Vec2& axisI() const { return i_; }
  const Vec2& axisK() const { return k_; }
  const Vec2& centre() const { return c_; }
  double focalLength() const { return df_; }
  const LineSensor& sensor() const { return sensor_; }

  /// (x, z): coordinates of X in the image-line frame.
  Vec2 toLocal(const Vec2& X) const;
  Vec2 fromLocal(const Vec2& local) const;
  /// d_f - z, the depth of X in front of the centre.
  double depth(const Vec2& X) const;

  /// Eq. (1) without J (image.xj is 0). Same status rules as Camera::project.
  Projection project(const Vec2& X) const;
  /// Throws InputError naming `what` when X has no image.
  ImageCoords projectOrThrow(const Vec2& X, const char* what = "point") const;
  /// The image point r0 + X'_I I.
  Vec2 imagePoint(double xi) const;
  /// Inverse map from (X'_I, X'_K), X'_K > 0 (InputError otherwise).
  Vec2 unproject(const ImageCoords& image) const;
  /// The point at `depth` > 0 on the projection ray of image coordinate X'_I.
  Vec2 unprojectAtDepth(double xi, double depth) const;
  /// Unit direction of the projection ray through image coordinate X'_I, pointing away
  /// from the centre into the scene.
  Vec2 rayDirection(double xi) const;

  double toPixel(double xi) const;    ///< X'_I (metres) -> pixel coordinate u
  double fromPixel(double u) const;   ///< pixel coordinate u -> X'_I (metres)
  std::optional<double> projectToPixel(const Vec2& X) const;

  /// True iff |X'_I - principal offset| lies on the sensor (edges included).
  bool onSensor(double xi) const;
  /// True iff X is in front of the centre and its image lies on the sensor.
  bool inFieldOfView(const Vec2& X) const;
  /// The image coordinates of the sensor's two ends, left (smaller X'_I) first.
  std::pair<double, double> sensorLimits() const;

  /// J_v for motion parallel to the image line: dX'_I/dx = X'_K.
  static double imageJacobianParallel(const ImageCoords& image) { return image.xk; }
  /// Full 1x2 Jacobian dX'_I/d(x, z) = [X'_K, X'_I X'_K / d_f] in the line frame.
  Mat12 imageJacobianLocal(const ImageCoords& image) const;
  /// Full 1x2 Jacobian with respect to world coordinates of X (InputError without image).
  Mat12 imageJacobian(const Vec2& X) const;
  /// Cartesian correction gain / X'_K · error · I for an image error in metres.
  Vec2 correction(const ImageCoords& image, double error, double gain = 1.0) const;

  /// The equivalent 3-D camera: the planar point (x, y) is (x, y, 0), I = (I, 0),
  /// J = (0, 0, -1), K = (K, 0); the sensor has one row of the line sensor's pitch.
  Camera embed() const;

 private:
  Vec2 r0_, i_, k_, c_;
  double df_;
  LineSensor sensor_;
};

}  // namespace viscon
