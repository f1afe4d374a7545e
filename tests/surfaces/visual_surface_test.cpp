// VisualSurface: eq. (2) evaluation, generating lines, bounding curves, normals, lambda
// ranges, field of view, C-space translation and bad input.
#include "viscon/surfaces/visual_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "surface_test_util.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using namespace surfaces_test;

// One surface of each kind for a random camera.
std::vector<VisualSurface> randomSurfaces(std::mt19937_64& rng, const Camera& camera,
                                          SurfaceOptions options = {}) {
  return {VisualSurface(camera, randomSegment(rng), options),
          VisualSurface(camera, randomFacingPolyline(rng, camera, 5), options),
          VisualSurface(camera, randomArc(rng), options)};
}

TEST(VisualSurface, EveryPointProjectsOntoTheImageCurve) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 30; ++trial) {
    const Camera camera = randomCamera(rng);
    for (const VisualSurface& s : randomSurfaces(rng, camera, {-0.5, 1.001, "f"})) {
      for (int i = 0; i < 50; ++i) {
        const double tau = uniform(rng, s.tauMin(), s.tauMax());
        const double lambda = uniform(rng, -0.5, 1.001);
        const Vec2 expected = camera.toPixel(imageXY(camera, s.feature().point(tau)));
        const std::optional<Vec2> got = camera.projectToPixel(s.point(tau, lambda));
        ASSERT_TRUE(got.has_value());
        EXPECT_NEAR((*got - expected).norm(), 0.0, 1e-9) << "pixels";
      }
      // lambda = 0 is the feature, lambda = 1 its 3-D image point (on the image plane).
      const double tau = 0.5 * (s.tauMin() + s.tauMax());
      EXPECT_NEAR((s.point(tau, 0) - s.feature().point(tau)).norm(), 0.0, 1e-15);
      const Vec3 image_point = camera.imagePoint(camera.project(s.feature().point(tau)).image);
      EXPECT_NEAR((s.point(tau, 1) - image_point).norm(), 0.0, 1e-14);
      EXPECT_NEAR(camera.toLocal(s.imagePoint(tau)).z(), 0.0, 1e-14);
    }
  }
}

TEST(VisualSurface, GeneratingLineSharesOneImagePointAndPointsAtTheCentre) {
  std::mt19937_64 rng(2);
  const Camera camera = randomCamera(rng);
  for (const VisualSurface& s : randomSurfaces(rng, camera, {-1.0, 1.001, "f"})) {
    for (int i = 0; i < 10; ++i) {
      const double tau = uniform(rng, s.tauMin(), s.tauMax());
      const GeneratingLine g = s.generatingLine(tau);
      EXPECT_NEAR(g.direction.norm(), 1.0, 1e-15);
      EXPECT_NEAR(g.direction.cross(camera.centre() - g.origin).norm(), 0.0, 1e-12);
      EXPECT_GT(g.direction.dot(camera.centre() - g.origin), 0.0);
      EXPECT_TRUE(g.start.isApprox(s.point(tau, -1.0)));
      EXPECT_TRUE(g.end.isApprox(s.point(tau, 1.001)));
      const Vec2 image = imageXY(camera, g.image_point);
      for (double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
        const Vec3 p = g.start + t * (g.end - g.start);
        EXPECT_NEAR((imageXY(camera, p) - image).norm(), 0.0, 1e-15);
      }
    }
  }
}

TEST(VisualSurface, BoundaryCurvesAreTheFourEdges) {
  std::mt19937_64 rng(3);
  const Camera camera = randomCamera(rng);
  const VisualSurface s(camera, randomFacingPolyline(rng, camera, 4));
  using B = VisualSurface::Boundary;
  const std::vector<Vec3> edge = s.boundaryPolyline(B::kLambdaMin, 5);
  ASSERT_EQ(edge.size(), 16u);  // 5 intervals per piece, 3 pieces
  const PolylineFeature& poly = *s.feature().polyline();
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(edge[5 * i].isApprox(poly.points()[i]));
  const std::vector<Vec3> image = s.boundaryPolyline(B::kLambdaMax, 2);
  for (const Vec3& p : image) EXPECT_NEAR(camera.toLocal(p).z(), 0.0, 1e-14);
  const std::vector<Vec3> start = s.boundaryPolyline(B::kTauMin, 4);
  ASSERT_EQ(start.size(), 5u);
  EXPECT_TRUE(start.front().isApprox(poly.points().front()));
  EXPECT_TRUE(start.back().isApprox(s.imagePoint(0)));
  EXPECT_TRUE(s.boundaryPoint(B::kTauMax, 0.5).isApprox(s.point(3.0, 0.5)));
  EXPECT_THROW(s.boundaryPolyline(B::kTauMax, 0), InputError);
}

TEST(VisualSurface, NormalMatchesCrossProductOfFiniteDifferences) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Camera camera = randomCamera(rng);
    for (const VisualSurface& s : randomSurfaces(rng, camera)) {
      for (int i = 0; i < 10; ++i) {
        double tau = uniform(rng, s.tauMin() + 1e-3, s.tauMax() - 1e-3);
        if (s.feature().polyline()) tau = std::floor(tau) + uniform(rng, 0.01, 0.99);
        const double lambda = uniform(rng, 0.0, 1.0);
        const double h = 1e-6;
        const Vec3 st = (s.point(tau + h, lambda) - s.point(tau - h, lambda)) / (2 * h);
        const Vec3 sl = (s.point(tau, lambda + h) - s.point(tau, lambda - h)) / (2 * h);
        const Vec3 fd = st.cross(sl).normalized();
        const std::optional<Vec3> n = s.normal(tau, lambda);
        ASSERT_TRUE(n.has_value());
        EXPECT_NEAR((*n - fd).norm(), 0.0, 1e-6);
        // Constant along the generating line.
        EXPECT_NEAR((*n - *s.normal(tau, 0.9)).norm(), 0.0, 1e-15);
      }
    }
  }
}

TEST(VisualSurface, SegmentSurfaceLiesInThePlaneOfCentreAndEdge) {
  std::mt19937_64 rng(5);
  const Camera camera = randomCamera(rng);
  const SegmentFeature seg = randomSegment(rng);
  const VisualSurface s(camera, seg);
  const Vec3 n = (seg.start() - camera.centre()).cross(seg.end() - camera.centre()).normalized();
  for (int i = 0; i < 20; ++i)
    EXPECT_NEAR(n.dot(s.point(uniform(rng, 0, 1), uniform(rng, 0, 1)) - camera.centre()), 0.0,
                1e-14);
}

TEST(VisualSurface, FieldOfViewFollowsTheImage) {
  const Camera camera =
      Camera::lookAt(Vec3(0, 0, 3), Vec3::Zero(), Vec3::UnitY(), 0.02, testSensor());
  // Half-width of the view at depth 3 m: 0.018 * 3 / 0.02 = 2.7 m.
  const VisualSurface s(camera, SegmentFeature(Vec3(2.0, 0, 0), Vec3(3.5, 0, 0)));
  EXPECT_TRUE(s.inFieldOfView(0.0));
  EXPECT_TRUE(s.inFieldOfView(0.4));
  EXPECT_FALSE(s.inFieldOfView(0.6));
}

TEST(VisualSurface, FeatureBehindTheCentreIsInputError) {
  const Camera camera =
      Camera::lookAt(Vec3(0, 0, 3), Vec3::Zero(), Vec3::UnitY(), 0.02, testSensor());
  try {
    VisualSurface(camera, SegmentFeature(Vec3(0, 0, 0), Vec3(0.5, 0, 4)), {0, 1, "edge A"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'edge A'"));
    EXPECT_THAT(e.what(), HasSubstr("at or behind the centre of projection"));
  }
  // The arc's own extreme point (not an end point) is behind the centre.
  const EllipseArcFeature arc(Vec3(0, 0, 2.0), Vec3(1.5, 0, 0), Vec3(0, 0, 1.5), -1.0, 2.5);
  EXPECT_LT(camera.depth(arc.point(-1.0)), 3.0);
  EXPECT_GT(camera.depth(arc.point(2.5)), 0.0);
  try {
    VisualSurface(camera, arc);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at or behind the centre of projection"));
  }
  EXPECT_THROW(
      VisualSurface(camera, PolylineFeature({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 3)})),
      InputError);
}

TEST(VisualSurface, DegenerateViewsAndLambdaRangesAreInputErrors) {
  const Camera camera =
      Camera::lookAt(Vec3(0, 0, 3), Vec3::Zero(), Vec3::UnitY(), 0.02, testSensor());
  try {
    VisualSurface(camera, SegmentFeature(Vec3(0, 0, 0), Vec3(0, 0, -1)));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("seen end-on"));
  }
  try {
    VisualSurface(camera, EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitX(), 0.2, 0, 3));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("seen edge-on"));
  }
  const SegmentFeature seg(Vec3(0, 0, 0), Vec3(1, 0, 0));
  // sigma = 1 - 0.02 / 3: lambda = 1 / sigma reaches the centre.
  try {
    VisualSurface(camera, seg, {0.0, 1.01, "f"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reaches the centre of projection"));
  }
  EXPECT_NO_THROW(VisualSurface(camera, seg, {-2.0, 1.005, "f"}));
  try {
    VisualSurface(camera, seg, {1.0, 0.0, "f"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lambda_min < lambda_max"));
  }
}

TEST(VisualSurface, ConfigurationSpaceImageIsTheSurfaceTranslatedByMinusPHat) {
  std::mt19937_64 rng(6);
  const Camera camera = randomCamera(rng);
  for (const VisualSurface& s : randomSurfaces(rng, camera)) {
    const Vec3 p_hat = randomVec(rng, 0.2);
    const VisualSurface cs = s.configurationSpace(p_hat);
    EXPECT_TRUE(cs.offset().isApprox(-p_hat));
    for (int i = 0; i < 20; ++i) {
      const double tau = uniform(rng, s.tauMin(), s.tauMax());
      const double lambda = uniform(rng, 0, 1);
      EXPECT_NEAR((cs.point(tau, lambda) + p_hat - s.point(tau, lambda)).norm(), 0.0, 1e-15);
      // q on the C-space surface <=> q + p_hat on S.
      const Vec3 q = cs.point(tau, lambda);
      EXPECT_NEAR(s.witness(q + p_hat).value, 0.0, 1e-12);
      EXPECT_NEAR(s.nearestPoint(q + p_hat).distance, 0.0, 1e-9);
      EXPECT_NEAR(cs.nearestPoint(q).distance, 0.0, 1e-9);
      // and off it by the same amount.
      const Vec3 off = q + 0.01 * *cs.normal(tau, lambda);
      EXPECT_NEAR(cs.witness(off).value, s.witness(off + p_hat).value, 1e-15);
      EXPECT_NEAR(cs.nearestPoint(off).distance, s.nearestPoint(off + p_hat).distance, 1e-12);
      EXPECT_EQ(cs.inBand(off, 2.0), s.inBand(off + p_hat, 2.0));
      const Vec3 a = randomVec(rng, 0.5), b = randomVec(rng, 0.5);
      const auto hs = s.intersectSegment(a + p_hat, b + p_hat);
      const auto hc = cs.intersectSegment(a, b);
      ASSERT_EQ(hs.size(), hc.size());
      for (std::size_t k = 0; k < hs.size(); ++k) {
        EXPECT_NEAR(hs[k].u, hc[k].u, 1e-12);
        EXPECT_NEAR((hc[k].point + p_hat - hs[k].point).norm(), 0.0, 1e-12);
      }
    }
    // Translations compose.
    EXPECT_TRUE(cs.translated(p_hat).offset().isZero(1e-15));
  }
}

}  // namespace
}  // namespace viscon
