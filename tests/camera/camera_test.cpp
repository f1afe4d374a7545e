#include "viscon/camera/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "camera/random_camera.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using viscon::testing::randomCamera;
using viscon::testing::randomPointInFront;

Sensor defaultSensor() { return Sensor::fromSize(0.0064, 0.0048, 640, 480); }

// Image plane z = 0 of the world, I = x, J = y, K = z, centre at (0, 0, d_f).
Camera canonicalCamera(double df = 0.01) {
  return Camera(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), df, defaultSensor());
}

TEST(Camera, ClosedFormEquationOne) {
  const double df = 0.01;
  const Camera cam = canonicalCamera(df);
  EXPECT_TRUE(cam.centre().isApprox(Vec3(0, 0, df)));
  const Vec3 X(0.3, -0.2, -1.0);
  const Projection p = cam.project(X);
  ASSERT_TRUE(p.ok());
  // eq. (1): X'_I = -d_f x / (z - d_f) etc.
  EXPECT_NEAR(p.image.xi, -df * 0.3 / (-1.0 - df), 1e-15);
  EXPECT_NEAR(p.image.xj, -df * -0.2 / (-1.0 - df), 1e-15);
  EXPECT_NEAR(p.image.xk, -df / (-1.0 - df), 1e-15);
  // X'_K is d_f over the distance to the centre along -K.
  EXPECT_NEAR(p.image.xk, df / cam.depth(X), 1e-15);
  // The image point lies on the segment from X to the centre.
  const Vec3 xp = cam.imagePoint(p.image);
  EXPECT_NEAR((xp - X).cross(cam.centre() - X).norm(), 0.0, 1e-15);
  EXPECT_NEAR(xp.z(), 0.0, 1e-15);
}

TEST(Camera, PointsAtOrBehindCentreHaveStatusNotNaN) {
  const Camera cam = canonicalCamera(0.02);
  const Projection at = cam.project(Vec3(1, 2, 0.02));
  EXPECT_EQ(at.status, ProjectionStatus::kAtCentre);
  EXPECT_FALSE(at.ok());
  EXPECT_EQ(at.image.xi, 0.0);
  EXPECT_EQ(at.image.xk, 0.0);
  const Projection behind = cam.project(Vec3(0, 0, 5));
  EXPECT_EQ(behind.status, ProjectionStatus::kBehindCentre);
  EXPECT_FALSE(std::isnan(behind.image.xi));
  const Projection nan = cam.project(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_FALSE(nan.ok());
  // Between the image plane and the centre is still in front.
  EXPECT_TRUE(cam.project(Vec3(0, 0, 0.01)).ok());
  EXPECT_FALSE(cam.projectToPixel(Vec3(0, 0, 1)).has_value());
  EXPECT_FALSE(cam.inFieldOfView(Vec3(0, 0, 1)));
  try {
    cam.projectOrThrow(Vec3(0, 0, 1), "feature vertex A");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("feature vertex A"));
    EXPECT_THAT(e.what(), HasSubstr("behind the centre"));
  }
  EXPECT_THROW(cam.imageJacobian(Vec3(0, 0, 0.02)), InputError);
}

TEST(Camera, InverseMapRoundTrip) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Camera cam = randomCamera(rng);
    const Vec3 X = randomPointInFront(cam, rng, 3.0);
    const Projection p = cam.project(X);
    ASSERT_TRUE(p.ok());
    EXPECT_LT((cam.unproject(p.image) - X).norm(), 1e-12 * std::max(1.0, X.norm()));
    const Vec3 back = cam.unprojectAtDepth(Vec2(p.image.xi, p.image.xj), cam.depth(X));
    EXPECT_LT((back - X).norm(), 1e-12 * std::max(1.0, X.norm()));
    EXPECT_TRUE(cam.fromLocal(cam.toLocal(X)).isApprox(X, 1e-14));
  }
  EXPECT_THROW(canonicalCamera().unproject(ImageCoords{0, 0, 0}), InputError);
  EXPECT_THROW(canonicalCamera().unproject(ImageCoords{0, 0, -1}), InputError);
}

TEST(Camera, PixelRoundTripAndConvention) {
  const Camera cam = canonicalCamera();
  // The principal point is the sensor centre; u grows along I, v along -J.
  EXPECT_TRUE(cam.toPixel(Vec2::Zero()).isApprox(Vec2(319.5, 239.5)));
  const Vec2 px = cam.toPixel(Vec2(1e-5, 1e-5));
  EXPECT_NEAR(px.x(), 320.5, 1e-9);
  EXPECT_NEAR(px.y(), 238.5, 1e-9);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (int i = 0; i < 100; ++i) {
    const Vec2 xy(u(rng), u(rng));
    EXPECT_LT((cam.fromPixel(cam.toPixel(xy)) - xy).norm(), 1e-17);
  }
}

TEST(Camera, FieldOfView) {
  const Camera cam = canonicalCamera(0.01);
  // Half-width 3.2 mm at focal 10 mm: the field of view's half-angle tangent is 0.32.
  const double depth = 1.0;
  const double z = 0.01 - depth;
  EXPECT_TRUE(cam.inFieldOfView(Vec3(0.3199, 0.2399, z)));
  EXPECT_FALSE(cam.inFieldOfView(Vec3(0.3201, 0.0, z)));
  EXPECT_FALSE(cam.inFieldOfView(Vec3(0.0, -0.2401, z)));
  EXPECT_TRUE(cam.onSensor(Vec2(0.0032, 0.0024)));
  EXPECT_FALSE(cam.onSensor(Vec2(0.00321, 0.0)));
}

TEST(Camera, ParallelJacobianClosedForm) {
  const Camera cam = canonicalCamera(0.01);
  const ImageCoords im = cam.projectOrThrow(Vec3(0.1, 0.2, -0.99));
  EXPECT_NEAR(im.xk, 0.01, 1e-15);
  EXPECT_TRUE(Camera::imageJacobianParallel(im).isApprox(0.01 * Mat2::Identity()));
  // J_v^{-1} = ((d_f - z) / d_f) I.
  EXPECT_TRUE(Camera::imageJacobianParallelInverse(im).isApprox(100.0 * Mat2::Identity()));
  EXPECT_TRUE((Camera::imageJacobianParallel(im) * Camera::imageJacobianParallelInverse(im))
                  .isApprox(Mat2::Identity()));
}

TEST(Camera, JacobiansMatchFiniteDifferences) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Camera cam = randomCamera(rng);
    const Vec3 X = randomPointInFront(cam, rng, 2.0);
    const ImageCoords im = cam.projectOrThrow(X);
    const auto image_of = [&](const Vec3& P) {
      const ImageCoords q = cam.projectOrThrow(P);
      return Vec2(q.xi, q.xj);
    };
    // Central differences in world coordinates; step relative to the depth.
    const Mat23 jac = cam.imageJacobian(X);
    const double h = 1e-5 * cam.depth(X);
    Mat23 fd;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      fd.col(k) = (image_of(X + e) - image_of(X - e)) / (2 * h);
    }
    const double scale = jac.cwiseAbs().maxCoeff();
    EXPECT_LT((jac - fd).cwiseAbs().maxCoeff() / scale, 1e-7) << "trial " << trial;
    // Local-frame Jacobian and its parallel 2x2 block.
    const Mat23 local = cam.imageJacobianLocal(im);
    Mat23 fd_local;
    const Vec3 xl = cam.toLocal(X);
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      fd_local.col(k) =
          (image_of(cam.fromLocal(xl + e)) - image_of(cam.fromLocal(xl - e))) / (2 * h);
    }
    EXPECT_LT((local - fd_local).cwiseAbs().maxCoeff() / scale, 1e-7);
    EXPECT_TRUE(local.leftCols<2>().isApprox(Camera::imageJacobianParallel(im), 1e-14));
  }
}

TEST(Camera, CorrectionCancelsImageErrorToFirstOrder) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const Camera cam = randomCamera(rng);
    const Vec3 X = randomPointInFront(cam, rng);
    const ImageCoords im = cam.projectOrThrow(X);
    const Vec2 error(1e-7, -2e-7);  // desired - actual, metres on the image plane
    const Vec3 dp = cam.correction(im, error);
    EXPECT_NEAR(dp.dot(cam.axisK()), 0.0, 1e-18);  // perpendicular to K
    const ImageCoords moved = cam.projectOrThrow(X + dp);
    EXPECT_NEAR(moved.xi - im.xi, error.x(), 1e-13);
    EXPECT_NEAR(moved.xj - im.xj, error.y(), 1e-13);
    // Pixel form: one pixel right and one down.
    const Vec3 dq = cam.correctionFromPixels(im, Vec2(1.0, 1.0), 1e-3);
    const Vec2 before = *cam.projectToPixel(X);
    const Vec2 after = *cam.projectToPixel(X + dq);
    EXPECT_NEAR(after.x() - before.x(), 1e-3, 1e-9);
    EXPECT_NEAR(after.y() - before.y(), 1e-3, 1e-9);
  }
}

TEST(Camera, PinholeRoundTrip) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const Camera cam = randomCamera(rng);
    const PinholeModel ph = cam.toPinhole();
    EXPECT_NEAR(ph.R.determinant(), 1.0, 1e-12);
    const Camera back = Camera::fromPinhole(ph, cam.focalLength());
    EXPECT_TRUE(back.centre().isApprox(cam.centre(), 1e-12));
    EXPECT_TRUE(back.axisI().isApprox(cam.axisI(), 1e-12));
    EXPECT_TRUE(back.axisJ().isApprox(cam.axisJ(), 1e-12));
    EXPECT_NEAR(back.sensor().cx, cam.sensor().cx, 1e-12);
    const Vec3 X = randomPointInFront(cam, rng);
    // Pinhole projection by hand equals eq. (1) + pixel conversion.
    const Vec3 xc = ph.R * X + ph.t;
    const Vec2 uv(ph.fx * xc.x() / xc.z() + ph.cx, ph.fy * xc.y() / xc.z() + ph.cy);
    EXPECT_LT((uv - *cam.projectToPixel(X)).norm(), 1e-8);
    EXPECT_LT((uv - *back.projectToPixel(X)).norm(), 1e-8);
  }
}

TEST(Camera, LookAtPointsTheAxisAtTheTarget) {
  const Camera cam = Camera::lookAt(Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3::UnitZ(), 0.01,
                                    defaultSensor());
  const Vec2 uv = *cam.projectToPixel(Vec3::Zero());
  EXPECT_NEAR(uv.x(), cam.sensor().cx, 1e-9);
  EXPECT_NEAR(uv.y(), cam.sensor().cy, 1e-9);
  // A point above the target appears higher in the image (smaller v).
  EXPECT_LT(cam.projectToPixel(Vec3(0, 0, 0.1))->y(), uv.y());
  EXPECT_THROW(Camera::lookAt(Vec3(0, 0, 1), Vec3(0, 0, 0), Vec3::UnitZ(), 0.01,
                              defaultSensor()),
               InputError);
  EXPECT_THROW(Camera::lookAt(Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3::UnitX(), 0.01,
                              defaultSensor()),
               InputError);
}

TEST(CameraBadInput, InvalidCameraParametersNameTheProblem) {
  const Sensor s = defaultSensor();
  const auto expectError = [](auto&& make, const char* fragment) {
    try {
      make();
      ADD_FAILURE() << "no InputError for " << fragment;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  };
  expectError([&] { Camera(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.0, s); },
              "focal length");
  expectError([&] { Camera(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), -1.0, s); },
              "focal length");
  expectError([&] { Camera(Vec3::Zero(), Vec3(1, 0.1, 0), Vec3::UnitY(), 0.01, s); },
              "unit vector");
  expectError(
      [&] { Camera(Vec3::Zero(), Vec3::UnitX(), Vec3(1, 1, 0).normalized(), 0.01, s); },
      "orthogonal");
  expectError([&] { Sensor::fromPixelSize(0.0, 1e-5, 640, 480); }, "pixel size");
  expectError([&] { Sensor::fromPixelSize(1e-5, -1e-5, 640, 480); }, "pixel size");
  expectError([&] { Sensor::fromSize(0.01, 0.01, 0, 480); }, "pixel count");
  Sensor bad = s;
  bad.pixel_width = 0;
  expectError([&] { Camera(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.01, bad); },
              "pixel size");
  Mat3 reflect = Mat3::Identity();
  reflect(2, 2) = -1;
  expectError([&] { Camera::fromCentre(Vec3::Zero(), reflect, 0.01, s); }, "rotation");
  expectError([&] { Camera::fromCentre(Vec3::Zero(), 2 * Mat3::Identity(), 0.01, s); },
              "rotation");
  PinholeModel ph = canonicalCamera().toPinhole();
  ph.fx = 0;
  expectError([&] { Camera::fromPinhole(ph, 0.01); }, "fx");
}

}  // namespace
}  // namespace viscon
