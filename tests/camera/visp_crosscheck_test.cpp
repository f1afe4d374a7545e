// Cross-checks of the camera model against ViSP, an independent implementation of the
// pinhole model and of the point-feature interaction matrix.
#include <gtest/gtest.h>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <cstdio>
#include <random>

#include "camera/random_camera.h"
#include "viscon/camera/camera.h"

namespace viscon {
namespace {

using viscon::testing::randomCamera;
using viscon::testing::randomPointInFront;

vpHomogeneousMatrix toVisp(const PinholeModel& ph) {
  vpRotationMatrix R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R[r][c] = ph.R(r, c);
  return vpHomogeneousMatrix(vpTranslationVector(ph.t.x(), ph.t.y(), ph.t.z()), R);
}

constexpr int kPoints = 2000;

TEST(VispCrossCheck, PixelProjectionAgrees) {
  std::mt19937_64 rng(2024);
  double max_px = 0;
  for (int n = 0; n < kPoints; ++n) {
    const Camera cam = randomCamera(rng);
    const PinholeModel ph = cam.toPinhole();
    const vpCameraParameters vcam(ph.fx, ph.fy, ph.cx, ph.cy);
    const Vec3 X = randomPointInFront(cam, rng, 2.0);
    vpPoint P(X.x(), X.y(), X.z());
    P.track(toVisp(ph));
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(vcam, P.get_x(), P.get_y(), u, v);
    const Vec2 ours = *cam.projectToPixel(X);
    max_px = std::max(max_px, std::max(std::abs(ours.x() - u), std::abs(ours.y() - v)));
  }
  std::printf("ViSP projection: max |difference| over %d points = %.3g px\n", kPoints, max_px);
  RecordProperty("visp_projection_max_px", std::to_string(max_px));
  EXPECT_LT(max_px, 1e-8);
}

// ViSP's vpFeaturePoint::interaction gives d(x_n, y_n)/dt for a *moving camera* and a
// fixed point; for a fixed camera and a moving point its translational block changes sign.
// Our image Jacobian maps a world velocity of the point to (X'_I, X'_J) rates, where
// X'_I = d_f x_n and X'_J = -d_f y_n (image rows run along -J), and the camera frame is
// rotated from the world by R. So J_world = diag(d_f, -d_f) * (-L_v) * R.
TEST(VispCrossCheck, InteractionMatrixAgreesWithImageJacobian) {
  std::mt19937_64 rng(99);
  double max_rel = 0;
  for (int n = 0; n < kPoints; ++n) {
    const Camera cam = randomCamera(rng);
    const PinholeModel ph = cam.toPinhole();
    const Vec3 X = randomPointInFront(cam, rng, 2.0);
    const Vec3 xc = ph.R * X + ph.t;
    vpFeaturePoint s;
    s.buildFrom(xc.x() / xc.z(), xc.y() / xc.z(), xc.z());
    const vpMatrix L = s.interaction();
    Mat23 Lv;
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) Lv(r, c) = L[r][c];
    Mat2 scale;
    scale << cam.focalLength(), 0, 0, -cam.focalLength();
    const Mat23 from_visp = scale * (-Lv) * ph.R;
    const Mat23 ours = cam.imageJacobian(X);
    const double rel =
        (ours - from_visp).cwiseAbs().maxCoeff() / from_visp.cwiseAbs().maxCoeff();
    max_rel = std::max(max_rel, rel);
  }
  std::printf("ViSP interaction matrix: max relative difference over %d points = %.3g\n",
              kPoints, max_rel);
  RecordProperty("visp_jacobian_max_rel", std::to_string(max_rel));
  EXPECT_LT(max_rel, 1e-12);
}

}  // namespace
}  // namespace viscon
