#include "viscon/camera/camera.h"

#include <cmath>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kAxisTolerance = 1e-9;
// Points closer than this fraction of d_f to the centre's depth count as "at the centre".
constexpr double kCentreTolerance = 1e-12;

void requireUnit(const Vec3& v, const char* what) {
  requireFinite(v, what);
  if (std::abs(v.norm() - 1.0) > kAxisTolerance)
    throw InputError(std::string("camera axis ") + what +
                     ": expected a unit vector, got length " + std::to_string(v.norm()));
}

}  // namespace

std::string_view toString(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kOk: return "ok";
    case ProjectionStatus::kAtCentre: return "at the centre of projection";
    case ProjectionStatus::kBehindCentre: return "behind the centre of projection";
  }
  return "unknown";
}

ProjectionStatus depthStatus(double depth, double focal_length) {
  if (depth > kCentreTolerance * focal_length) return ProjectionStatus::kOk;
  // NaN depth fails both comparisons and counts as having no image.
  if (depth >= -kCentreTolerance * focal_length) return ProjectionStatus::kAtCentre;
  return ProjectionStatus::kBehindCentre;
}

Mat3 PinholeModel::intrinsics() const {
  Mat3 k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

Camera::Camera(const Vec3& r0, const Vec3& I, const Vec3& J, double focal_length,
               const Sensor& sensor)
    : r0_(r0), i_(I), j_(J), df_(focal_length), sensor_(sensor) {
  requireFinite(r0, "camera origin r0");
  requireUnit(I, "I");
  requireUnit(J, "J");
  if (std::abs(I.dot(J)) > kAxisTolerance)
    throw InputError("camera axes I and J: expected orthogonal unit vectors, got I·J = " +
                     std::to_string(I.dot(J)));
  requirePositive(focal_length, "camera focal length d_f");
  sensor.validate();
  k_ = i_.cross(j_);
  c_ = r0_ + df_ * k_;
}

Camera Camera::fromCentre(const Vec3& centre, const Mat3& orientation, double focal_length,
                          const Sensor& sensor) {
  requireFinite(centre, "camera centre");
  if (!orientation.allFinite() ||
      (orientation.transpose() * orientation - Mat3::Identity()).cwiseAbs().maxCoeff() >
          kAxisTolerance ||
      orientation.determinant() < 0)
    throw InputError(
        "camera orientation: expected a rotation matrix (orthonormal columns I, J, K with "
        "determinant +1)");
  requirePositive(focal_length, "camera focal length d_f");
  const Vec3 k = orientation.col(2);
  return Camera(centre - focal_length * k, orientation.col(0), orientation.col(1),
                focal_length, sensor);
}

Camera Camera::lookAt(const Vec3& centre, const Vec3& target, const Vec3& up,
                      double focal_length, const Sensor& sensor) {
  requireFinite(centre, "camera centre");
  requireFinite(target, "camera target");
  requireFinite(up, "camera up");
  const Vec3 back = centre - target;
  if (back.norm() <= 0)
    throw InputError("camera target: must differ from the camera centre");
  const Vec3 k = back.normalized();
  const Vec3 i_raw = up.cross(k);
  if (i_raw.norm() <= 1e-12 * std::max(1.0, up.norm()))
    throw InputError("camera up: must not be parallel to the viewing direction");
  const Vec3 i = i_raw.normalized();
  const Vec3 j = k.cross(i);
  Mat3 orientation;
  orientation << i, j, k;
  return fromCentre(centre, orientation, focal_length, sensor);
}

Camera Camera::fromPinhole(const PinholeModel& p, double focal_length) {
  requirePositive(p.fx, "pinhole fx");
  requirePositive(p.fy, "pinhole fy");
  requirePositive(focal_length, "camera focal length d_f");
  if (p.width <= 0 || p.height <= 0)
    throw InputError("pinhole image size: expected width and height > 0, got " +
                     std::to_string(p.width) + " x " + std::to_string(p.height));
  if (!p.R.allFinite() ||
      (p.R * p.R.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > kAxisTolerance ||
      p.R.determinant() < 0)
    throw InputError("pinhole rotation R: expected a rotation matrix (orthonormal, det +1)");
  requireFinite(p.t, "pinhole translation t");
  Sensor s = Sensor::fromPixelSize(focal_length / p.fx, focal_length / p.fy, p.width,
                                   p.height);
  s.cx = p.cx;
  s.cy = p.cy;
  s.validate();
  // Rows of R are the camera axes (x: I, y: -J, z: -K) in world coordinates.
  Mat3 orientation;
  orientation.col(0) = p.R.row(0).transpose();
  orientation.col(1) = -p.R.row(1).transpose();
  orientation.col(2) = -p.R.row(2).transpose();
  const Vec3 centre = -p.R.transpose() * p.t;
  return fromCentre(centre, orientation, focal_length, s);
}

PinholeModel Camera::toPinhole() const {
  PinholeModel p;
  p.fx = df_ / sensor_.pixel_width;
  p.fy = df_ / sensor_.pixel_height;
  p.cx = sensor_.cx;
  p.cy = sensor_.cy;
  p.width = sensor_.pixels_u;
  p.height = sensor_.pixels_v;
  p.R.row(0) = i_.transpose();
  p.R.row(1) = -j_.transpose();
  p.R.row(2) = -k_.transpose();
  p.t = -p.R * c_;
  return p;
}

Vec3 Camera::toLocal(const Vec3& X) const {
  const Vec3 d = X - r0_;
  return Vec3(d.dot(i_), d.dot(j_), d.dot(k_));
}

Vec3 Camera::fromLocal(const Vec3& local) const {
  return r0_ + local.x() * i_ + local.y() * j_ + local.z() * k_;
}

double Camera::depth(const Vec3& X) const { return df_ - (X - r0_).dot(k_); }

Projection Camera::project(const Vec3& X) const {
  Projection out;
  const Vec3 local = toLocal(X);
  const double depth = df_ - local.z();
  out.status = depthStatus(depth, df_);
  if (!out.ok()) return out;
  // Eq. (1), written with the positive depth d_f - z = -(z - d_f).
  const double xk = df_ / depth;
  out.image = ImageCoords{local.x() * xk, local.y() * xk, xk};
  return out;
}

ImageCoords Camera::projectOrThrow(const Vec3& X, const char* what) const {
  const Projection p = project(X);
  if (!p.ok())
    throw InputError(std::string(what) + " " + format(X) + " has no image: it is " +
                     std::string(toString(p.status)) + " (depth " +
                     std::to_string(depth(X)) + " m; the scene must be in front, depth > 0)");
  return p.image;
}

Vec3 Camera::imagePoint(const ImageCoords& image) const {
  return r0_ + image.xi * i_ + image.xj * j_;
}

Vec3 Camera::unproject(const ImageCoords& image) const {
  if (!(image.xk > 0) || !std::isfinite(image.xk) || !std::isfinite(image.xi) ||
      !std::isfinite(image.xj))
    throw InputError("image coordinates: X'_K must be finite and > 0 to invert eq. (1), got " +
                     std::to_string(image.xk));
  const double z = df_ * (1.0 - 1.0 / image.xk);
  return fromLocal(Vec3(image.xi / image.xk, image.xj / image.xk, z));
}

Vec3 Camera::unprojectAtDepth(const Vec2& image_xy, double depth) const {
  requirePositive(depth, "depth");
  return unproject(ImageCoords{image_xy.x(), image_xy.y(), df_ / depth});
}

Vec2 Camera::toPixel(const Vec2& image_xy) const {
  return Vec2(sensor_.cx + image_xy.x() / sensor_.pixel_width,
              sensor_.cy - image_xy.y() / sensor_.pixel_height);
}

Vec2 Camera::fromPixel(const Vec2& uv) const {
  return Vec2((uv.x() - sensor_.cx) * sensor_.pixel_width,
              (sensor_.cy - uv.y()) * sensor_.pixel_height);
}

std::optional<Vec2> Camera::projectToPixel(const Vec3& X) const {
  const Projection p = project(X);
  if (!p.ok()) return std::nullopt;
  return toPixel(Vec2(p.image.xi, p.image.xj));
}

bool Camera::onSensor(const Vec2& image_xy) const {
  const Vec2 uv = toPixel(image_xy);
  return uv.x() >= -0.5 && uv.x() <= sensor_.pixels_u - 0.5 && uv.y() >= -0.5 &&
         uv.y() <= sensor_.pixels_v - 0.5;
}

bool Camera::inFieldOfView(const Vec3& X) const {
  const Projection p = project(X);
  return p.ok() && onSensor(Vec2(p.image.xi, p.image.xj));
}

Mat2 Camera::imageJacobianParallel(const ImageCoords& image) {
  return image.xk * Mat2::Identity();
}

Mat2 Camera::imageJacobianParallelInverse(const ImageCoords& image) {
  return (1.0 / image.xk) * Mat2::Identity();
}

Mat23 Camera::imageJacobianLocal(const ImageCoords& image) const {
  Mat23 jac;
  jac << image.xk, 0, image.xi * image.xk / df_, 0, image.xk, image.xj * image.xk / df_;
  return jac;
}

Mat23 Camera::imageJacobian(const Vec3& X) const {
  const ImageCoords image = projectOrThrow(X);
  Mat3 axes_t;
  axes_t.row(0) = i_.transpose();
  axes_t.row(1) = j_.transpose();
  axes_t.row(2) = k_.transpose();
  return imageJacobianLocal(image) * axes_t;
}

Vec3 Camera::correction(const ImageCoords& image, const Vec2& error, double gain) const {
  const double s = gain / image.xk;
  return s * (error.x() * i_ + error.y() * j_);
}

Vec3 Camera::correctionFromPixels(const ImageCoords& image, const Vec2& error_px,
                                  double gain) const {
  // u grows along I, v along -J.
  const Vec2 error(error_px.x() * sensor_.pixel_width, -error_px.y() * sensor_.pixel_height);
  return correction(image, error, gain);
}

}  // namespace viscon
