// Random cameras and scene points for property tests.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "viscon/camera/camera.h"

namespace viscon::testing {

inline Mat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// A camera with a random pose, focal length in [5, 50] mm, a 640x480 sensor of random
/// pixel pitch and a slightly off-centre principal point.
inline Camera randomCamera(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> focal(0.005, 0.05);
  std::uniform_real_distribution<double> pitch(2e-6, 1e-5);
  Sensor s = Sensor::fromPixelSize(pitch(rng), pitch(rng), 640, 480);
  s.cx += 10 * u(rng);
  s.cy += 10 * u(rng);
  return Camera::fromCentre(Vec3(u(rng), u(rng), u(rng)), randomRotation(rng), focal(rng), s);
}

/// A point in front of `camera`, at depth in [0.2, 3] m, whose image lies within
/// `spread` times the sensor's half-size of the principal point.
inline Vec3 randomPointInFront(const Camera& camera, std::mt19937_64& rng,
                               double spread = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> d(0.2, 3.0);
  const Vec2 xy(spread * u(rng) * camera.sensor().width() / 2,
                spread * u(rng) * camera.sensor().height() / 2);
  return camera.unprojectAtDepth(xy, d(rng));
}

}  // namespace viscon::testing
