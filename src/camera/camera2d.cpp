#include "viscon/camera/camera2d.h"

#include <cmath>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kAxisTolerance = 1e-9;
}  // namespace

Camera2D::Camera2D(const Vec2& r0, const Vec2& I, double focal_length,
                   const LineSensor& sensor)
    : r0_(r0), i_(I), df_(focal_length), sensor_(sensor) {
  requireFinite(r0, "camera origin r0");
  requireFinite(I, "camera axis I");
  if (std::abs(I.norm() - 1.0) > kAxisTolerance)
    throw InputError("camera axis I: expected a unit vector, got length " +
                     std::to_string(I.norm()));
  requirePositive(focal_length, "camera focal_length");
  sensor.validate();
  k_ = rotateCcw90(i_);  // so that I x J = K with J = -e_z (see embed())
  c_ = r0_ + df_ * k_;
}

Camera2D Camera2D::fromCentre(const Vec2& centre, const Vec2& look, double focal_length,
                              const LineSensor& sensor) {
  requireFinite(centre, "camera center");
  requireFinite(look, "camera look");
  if (!(look.norm() > 0)) throw InputError("camera look: expected a non-zero direction");
  requirePositive(focal_length, "camera focal_length");
  const Vec2 k = -look.normalized();
  const Vec2 i = rotateCcw90(look.normalized());
  return Camera2D(centre - focal_length * k, i, focal_length, sensor);
}

Vec2 Camera2D::toLocal(const Vec2& X) const {
  const Vec2 d = X - r0_;
  return Vec2(d.dot(i_), d.dot(k_));
}

Vec2 Camera2D::fromLocal(const Vec2& local) const {
  return r0_ + local.x() * i_ + local.y() * k_;
}

double Camera2D::depth(const Vec2& X) const { return df_ - (X - r0_).dot(k_); }

Projection Camera2D::project(const Vec2& X) const {
  Projection out;
  const Vec2 local = toLocal(X);
  const double depth = df_ - local.y();
  out.status = depthStatus(depth, df_);
  if (!out.ok()) return out;
  const double xk = df_ / depth;
  out.image = ImageCoords{local.x() * xk, 0.0, xk};
  return out;
}

ImageCoords Camera2D::projectOrThrow(const Vec2& X, const char* what) const {
  const Projection p = project(X);
  if (!p.ok())
    throw InputError(std::string(what) + " " + format(X) + " has no image: it is " +
                     std::string(toString(p.status)) + " (depth " +
                     std::to_string(depth(X)) + "; the scene must be in front, depth > 0)");
  return p.image;
}

Vec2 Camera2D::imagePoint(double xi) const { return r0_ + xi * i_; }

Vec2 Camera2D::unproject(const ImageCoords& image) const {
  if (!(image.xk > 0) || !std::isfinite(image.xk) || !std::isfinite(image.xi))
    throw InputError("image coordinates: X'_K must be finite and > 0 to invert eq. (1), got " +
                     std::to_string(image.xk));
  return fromLocal(Vec2(image.xi / image.xk, df_ * (1.0 - 1.0 / image.xk)));
}

Vec2 Camera2D::unprojectAtDepth(double xi, double depth) const {
  requirePositive(depth, "depth");
  return unproject(ImageCoords{xi, 0.0, df_ / depth});
}

Vec2 Camera2D::rayDirection(double xi) const { return (imagePoint(xi) - c_).normalized(); }

double Camera2D::toPixel(double xi) const { return sensor_.cx + xi / sensor_.pixel_width; }

double Camera2D::fromPixel(double u) const { return (u - sensor_.cx) * sensor_.pixel_width; }

std::optional<double> Camera2D::projectToPixel(const Vec2& X) const {
  const Projection p = project(X);
  if (!p.ok()) return std::nullopt;
  return toPixel(p.image.xi);
}

bool Camera2D::onSensor(double xi) const {
  const double u = toPixel(xi);
  return u >= -0.5 && u <= sensor_.pixels - 0.5;
}

bool Camera2D::inFieldOfView(const Vec2& X) const {
  const Projection p = project(X);
  return p.ok() && onSensor(p.image.xi);
}

std::pair<double, double> Camera2D::sensorLimits() const {
  return {fromPixel(-0.5), fromPixel(sensor_.pixels - 0.5)};
}

Mat12 Camera2D::imageJacobianLocal(const ImageCoords& image) const {
  Mat12 jac;
  jac << image.xk, image.xi * image.xk / df_;
  return jac;
}

Mat12 Camera2D::imageJacobian(const Vec2& X) const {
  const ImageCoords image = projectOrThrow(X);
  Mat2 axes_t;
  axes_t.row(0) = i_.transpose();
  axes_t.row(1) = k_.transpose();
  return imageJacobianLocal(image) * axes_t;
}

Vec2 Camera2D::correction(const ImageCoords& image, double error, double gain) const {
  return (gain * error / image.xk) * i_;
}

Camera Camera2D::embed() const {
  Sensor s = Sensor::fromPixelSize(sensor_.pixel_width, sensor_.pixel_width, sensor_.pixels, 1);
  s.cx = sensor_.cx;
  s.cy = 0.0;
  return Camera(Vec3(r0_.x(), r0_.y(), 0.0), Vec3(i_.x(), i_.y(), 0.0), Vec3(0, 0, -1), df_, s);
}

}  // namespace viscon
