// Random cameras and feature curves for the surfaces property tests, and small oracles
// that use only Camera::project.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/camera/camera2d.h"
#include "viscon/surfaces/feature_curve.h"

namespace viscon::surfaces_test {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Vec3 randomVec(std::mt19937_64& rng, double half) {
  return Vec3(uniform(rng, -half, half), uniform(rng, -half, half), uniform(rng, -half, half));
}

inline Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

/// A 36 x 24 mm, 1920 x 1280 sensor (pixel pitch 18.75 um).
inline Sensor testSensor() {
  return Sensor::fromSize(0.036, 0.024, 1920, 1280);
}

/// A camera 2.5 - 4 m from the origin looking at a point near it, random roll, focal
/// length 10 - 50 mm. Features within ~0.6 m of the origin are at depth > 1.5 m.
inline Camera randomCamera(std::mt19937_64& rng) {
  const Vec3 centre = uniform(rng, 2.5, 4.0) * randomUnit(rng);
  const Vec3 target = randomVec(rng, 0.1);
  Vec3 up = randomUnit(rng);
  while (up.cross(centre - target).norm() < 0.3 * (centre - target).norm()) up = randomUnit(rng);
  return Camera::lookAt(centre, target, up, uniform(rng, 0.01, 0.05), testSensor());
}

/// A random edge near the origin, 0.1 - 0.8 m long.
inline SegmentFeature randomSegment(std::mt19937_64& rng) {
  const Vec3 a = randomVec(rng, 0.3);
  return SegmentFeature(a, a + uniform(rng, 0.1, 0.8) * randomUnit(rng));
}

/// A polyline of `n` points roughly facing the camera and monotone along its I axis, so
/// that its image (and the image with the end pieces extended) is a simple curve.
inline PolylineFeature randomFacingPolyline(std::mt19937_64& rng, const Camera& camera, int n) {
  std::vector<Vec3> pts;
  const Vec3 base = randomVec(rng, 0.1);
  for (int i = 0; i < n; ++i)
    pts.push_back(base + (i - 0.5 * (n - 1)) * 0.12 * camera.axisI() +
                  uniform(rng, -0.05, 0.05) * camera.axisJ() +
                  uniform(rng, -0.05, 0.05) * camera.axisK());
  return PolylineFeature(pts);
}

/// A random elliptical arc near the origin: semi-axes 0.05 - 0.3 m, a random plane and a
/// range of 1 - 2 pi radians.
inline EllipseArcFeature randomArc(std::mt19937_64& rng) {
  const Vec3 u = randomUnit(rng);
  const Vec3 v = u.cross(randomUnit(rng)).normalized();
  const double t0 = uniform(rng, -3.0, 3.0);
  return EllipseArcFeature(randomVec(rng, 0.2), uniform(rng, 0.05, 0.3) * u,
                           uniform(rng, 0.05, 0.3) * v, t0,
                           t0 + uniform(rng, 1.0, 2 * std::numbers::pi));
}

/// Image-plane coordinates (X'_I, X'_J) of X; X must have an image.
inline Vec2 imageXY(const Camera& camera, const Vec3& X) {
  const Projection p = camera.project(X);
  return Vec2(p.image.xi, p.image.xj);
}

/// A planar camera at `centre` looking along `look`, 1024 cells over 20 mm, d_f 20 mm.
inline Camera2D testCamera2D(const Vec2& centre, const Vec2& look) {
  return Camera2D::fromCentre(centre, look, 0.02, LineSensor::fromSize(0.02, 1024));
}

}  // namespace viscon::surfaces_test
