#include "viscon/camera/camera2d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

Camera2D randomCamera2D(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> focal(0.01, 0.5);
  const double a = angle(rng);
  LineSensor s = LineSensor::fromSize(0.02 + 0.1 * std::abs(u(rng)), 1024);
  s.cx += 5 * u(rng);
  return Camera2D::fromCentre(Vec2(u(rng), u(rng)), Vec2(std::cos(a), std::sin(a)), focal(rng),
                              s);
}

Vec2 randomPointInFront(const Camera2D& cam, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> d(0.1, 5.0);
  return cam.unprojectAtDepth(u(rng) * cam.sensor().width(), d(rng));
}

TEST(Camera2D, ClosedFormAndConventions) {
  // Camera at (0, 2) looking down: K = (0, 1), I = look rotated +90 degrees = (1, 0).
  const Camera2D cam = Camera2D::fromCentre(Vec2(0, 2), Vec2(0, -1), 0.5,
                                            LineSensor::fromSize(1.0, 100));
  EXPECT_TRUE(cam.axisK().isApprox(Vec2(0, 1)));
  EXPECT_TRUE(cam.axisI().isApprox(Vec2(1, 0)));
  EXPECT_TRUE(cam.origin().isApprox(Vec2(0, 1.5)));
  const Vec2 X(0.4, 0.0);  // x = 0.4, z = -1.5, depth 2
  const ImageCoords im = cam.projectOrThrow(X);
  EXPECT_NEAR(im.xi, -0.5 * 0.4 / (-1.5 - 0.5), 1e-15);
  EXPECT_NEAR(im.xk, 0.25, 1e-15);
  EXPECT_EQ(im.xj, 0.0);
  // The image point is on the line from X to the centre.
  EXPECT_NEAR(cross2(cam.imagePoint(im.xi) - X, cam.centre() - X), 0.0, 1e-15);
  EXPECT_NEAR(cam.toPixel(0.0), 49.5, 1e-12);
  EXPECT_NEAR(cam.toPixel(0.01), 50.5, 1e-12);
  const auto [lo, hi] = cam.sensorLimits();
  EXPECT_NEAR(lo, -0.5, 1e-12);
  EXPECT_NEAR(hi, 0.5, 1e-12);
  // Field of view: half-width 0.5 at focal 0.5 -> 45 degree half-angle.
  EXPECT_TRUE(cam.inFieldOfView(Vec2(1.99, 0.0)));
  EXPECT_FALSE(cam.inFieldOfView(Vec2(2.01, 0.0)));
  EXPECT_FALSE(cam.inFieldOfView(Vec2(0.0, 3.0)));
  EXPECT_EQ(cam.project(Vec2(1, 2)).status, ProjectionStatus::kAtCentre);
  EXPECT_EQ(cam.project(Vec2(0, 2.5)).status, ProjectionStatus::kBehindCentre);
  EXPECT_THROW(cam.projectOrThrow(Vec2(0, 2.5)), InputError);
}

TEST(Camera2D, RoundTripsAndRays) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 500; ++trial) {
    const Camera2D cam = randomCamera2D(rng);
    const Vec2 X = randomPointInFront(cam, rng);
    const ImageCoords im = cam.projectOrThrow(X);
    EXPECT_LT((cam.unproject(im) - X).norm(), 1e-12 * std::max(1.0, X.norm()));
    EXPECT_NEAR(cam.fromPixel(cam.toPixel(im.xi)), im.xi, 1e-15);
    // X lies on the ray through its image, on the far side of the centre.
    const Vec2 dir = cam.rayDirection(im.xi);
    const Vec2 to_x = X - cam.centre();
    EXPECT_NEAR(cross2(dir, to_x.normalized()), 0.0, 1e-12);
    EXPECT_GT(dir.dot(to_x), 0.0);
  }
}

TEST(Camera2D, AgreesWithEmbeddedThreeDimensionalCamera) {
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 500; ++trial) {
    const Camera2D cam = randomCamera2D(rng);
    const Camera cam3 = cam.embed();
    EXPECT_TRUE(cam3.axisK().head<2>().isApprox(cam.axisK(), 1e-14));
    const Vec2 X = randomPointInFront(cam, rng);
    const ImageCoords a = cam.projectOrThrow(X);
    const ImageCoords b = cam3.projectOrThrow(Vec3(X.x(), X.y(), 0.0));
    EXPECT_NEAR(a.xi, b.xi, 1e-14);
    EXPECT_NEAR(b.xj, 0.0, 1e-14);
    EXPECT_NEAR(a.xk, b.xk, 1e-14);
    EXPECT_NEAR(cam.toPixel(a.xi), cam3.toPixel(Vec2(b.xi, b.xj)).x(), 1e-9);
  }
}

TEST(Camera2D, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 500; ++trial) {
    const Camera2D cam = randomCamera2D(rng);
    const Vec2 X = randomPointInFront(cam, rng);
    const Mat12 jac = cam.imageJacobian(X);
    const double h = 1e-5 * cam.depth(X);
    Mat12 fd;
    for (int k = 0; k < 2; ++k) {
      Vec2 e = Vec2::Zero();
      e[k] = h;
      fd(0, k) = (cam.projectOrThrow(X + e).xi - cam.projectOrThrow(X - e).xi) / (2 * h);
    }
    EXPECT_LT((jac - fd).cwiseAbs().maxCoeff() / jac.cwiseAbs().maxCoeff(), 1e-7);
    const ImageCoords im = cam.projectOrThrow(X);
    EXPECT_NEAR(cam.imageJacobianLocal(im)(0, 0), Camera2D::imageJacobianParallel(im), 1e-15);
    // The correction moves the image by the requested error, to first order.
    const double err = 1e-7;
    const Vec2 dp = cam.correction(im, err);
    EXPECT_NEAR(dp.dot(cam.axisK()), 0.0, 1e-18);
    EXPECT_NEAR(cam.projectOrThrow(X + dp).xi - im.xi, err, 1e-12);
  }
}

TEST(Camera2DBadInput, NamesTheProblem) {
  const LineSensor s = LineSensor::fromSize(0.1, 512);
  try {
    Camera2D::fromCentre(Vec2(0, 0), Vec2(0, -1), 0.0, s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("focal_length"));
  }
  EXPECT_THROW(Camera2D::fromCentre(Vec2(0, 0), Vec2(0, 0), 0.1, s), InputError);
  EXPECT_THROW(Camera2D(Vec2(0, 0), Vec2(2, 0), 0.1, s), InputError);
  try {
    LineSensor::fromSize(-0.1, 512);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("width"));
  }
  LineSensor bad = s;
  bad.pixel_width = 0;
  EXPECT_THROW(Camera2D(Vec2(0, 0), Vec2(1, 0), 0.1, bad), InputError);
  try {
    LineSensor::fromSize(0.1, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("pixel count"));
  }
}

}  // namespace
}  // namespace viscon
