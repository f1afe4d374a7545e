#include "viscon/surfaces/occluding_contour.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "surface_test_util.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using namespace surfaces_test;

TEST(SphereOccludingContour, RaysAreTangentToTheSphere) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 c = randomVec(rng, 3.0);
    const Vec3 o = randomVec(rng, 0.5);
    const double R = uniform(rng, 0.01, 0.9) * (c - o).norm();
    const EllipseArcFeature contour = sphereOccludingContour(c, o, R);
    EXPECT_TRUE(contour.closed());
    for (int i = 0; i < 20; ++i) {
      const Vec3 p = contour.point(uniform(rng, 0, 7));
      const double scale = (c - o).norm();
      EXPECT_NEAR((p - o).norm(), R, 1e-12 * scale);
      EXPECT_NEAR((p - o).dot(p - c), 0.0, 1e-12 * scale * scale);
    }
  }
}

TEST(SphereOccludingContour, CameraInsideIsInputError) {
  try {
    sphereOccludingContour(Vec3(0, 0, 0.5), Vec3::Zero(), 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("inside or on the sphere"));
  }
  EXPECT_THROW(sphereOccludingContour(Vec3(0, 0, 1), Vec3::Zero(), 1.0), InputError);
  EXPECT_THROW(sphereOccludingContour(Vec3(0, 0, 3), Vec3::Zero(), 0.0), InputError);
}

TEST(SphereOccludingContour, VisualSurfaceGeneratingLinesGrazeTheSphere) {
  std::mt19937_64 rng(12);
  const Camera camera = randomCamera(rng);
  const Vec3 o = randomVec(rng, 0.2);
  const double R = 0.15;
  const VisualSurface s(camera, sphereOccludingContour(camera, o, R));
  for (int i = 0; i < 20; ++i) {
    const double tau = uniform(rng, s.tauMin(), s.tauMax());
    const GeneratingLine g = s.generatingLine(tau);
    // Distance from o to the projection ray equals R.
    const Vec3 rel = o - g.origin;
    EXPECT_NEAR((rel - rel.dot(g.direction) * g.direction).norm(), R, 1e-12);
  }
}

TEST(CylinderOccludingContour, LimbsAreTangentRulings) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 c = randomVec(rng, 3.0);
    const Vec3 p0 = randomVec(rng, 0.5);
    const Vec3 axis = uniform(rng, 0.1, 3.0) * randomUnit(rng);
    const Vec3 w = axis.normalized();
    const Vec3 rel = c - p0;
    const double rho = (rel - rel.dot(w) * w).norm();
    const double R = uniform(rng, 0.01, 0.95) * rho;
    const double L = uniform(rng, 0.1, 2.0);
    const auto limbs = cylinderOccludingContour(c, p0, axis, R, L);
    EXPECT_NEAR(limbs[0].length(), L, 1e-12);
    for (const SegmentFeature& limb : limbs) {
      EXPECT_NEAR(limb.derivative(0).normalized().cross(w).norm(), 0.0, 1e-12);
      for (double t : {0.0, 0.3, 1.0}) {
        const Vec3 p = limb.point(t);
        const Vec3 foot = p0 + (p - p0).dot(w) * w;
        EXPECT_NEAR((p - foot).norm(), R, 1e-12 * (1 + rho));
        EXPECT_NEAR((p - foot).dot(p - c), 0.0, 1e-11 * (1 + rho * rho));
        EXPECT_NEAR((p - p0).dot(w), t * L, 1e-12 * (1 + L));
      }
    }
    // The two limbs are on opposite sides of the plane through c and the axis.
    const Vec3 plane_n = w.cross(rel).normalized();
    EXPECT_LT((limbs[0].start() - p0).dot(plane_n) * (limbs[1].start() - p0).dot(plane_n), 0);
  }
}

TEST(CylinderOccludingContour, CameraInsideIsInputError) {
  try {
    cylinderOccludingContour(Vec3(0.1, 0, 5), Vec3::Zero(), Vec3::UnitZ(), 0.5, 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("inside or on the infinite cylinder"));
  }
  EXPECT_THROW(cylinderOccludingContour(Vec3(3, 0, 0), Vec3::Zero(), Vec3::Zero(), 0.5, 1.0),
               InputError);
  EXPECT_THROW(cylinderOccludingContour(Vec3(3, 0, 0), Vec3::Zero(), Vec3::UnitZ(), 0.5, 0.0),
               InputError);
}

}  // namespace
}  // namespace viscon
