// Cross-check of the camera model against OpenCV's cv::projectPoints.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cstdio>
#include <random>
#include <vector>

#include "camera/random_camera.h"
#include "viscon/camera/camera.h"

namespace viscon {
namespace {

using viscon::testing::randomCamera;
using viscon::testing::randomPointInFront;

TEST(OpenCvCrossCheck, ProjectPointsAgrees) {
  std::mt19937_64 rng(4242);
  double max_px = 0;
  int total = 0;
  for (int c = 0; c < 50; ++c) {
    const Camera cam = randomCamera(rng);
    const PinholeModel ph = cam.toPinhole();
    cv::Matx33d R, K;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
        R(r, k) = ph.R(r, k);
        K(r, k) = ph.intrinsics()(r, k);
      }
    cv::Vec3d rvec;
    cv::Rodrigues(R, rvec);
    const cv::Vec3d tvec(ph.t.x(), ph.t.y(), ph.t.z());
    std::vector<cv::Point3d> world;
    std::vector<Vec3> points;
    for (int n = 0; n < 40; ++n) {
      points.push_back(randomPointInFront(cam, rng, 2.0));
      world.emplace_back(points.back().x(), points.back().y(), points.back().z());
    }
    std::vector<cv::Point2d> image;
    cv::projectPoints(world, rvec, tvec, K, cv::noArray(), image);
    for (size_t n = 0; n < points.size(); ++n) {
      const Vec2 ours = *cam.projectToPixel(points[n]);
      max_px = std::max(max_px, std::max(std::abs(ours.x() - image[n].x),
                                         std::abs(ours.y() - image[n].y)));
      ++total;
    }
  }
  std::printf("OpenCV projectPoints: max |difference| over %d points = %.3g px\n", total,
              max_px);
  RecordProperty("opencv_projection_max_px", std::to_string(max_px));
  // Rodrigues round trip limits agreement to about 1e-15 rad times the pixel focal length.
  EXPECT_LT(max_px, 1e-6);
}

}  // namespace
}  // namespace viscon
