// VisualSurface::witness: the sign changes exactly where the moving point's image crosses
// the image curve, found independently from Camera::project alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "surface_test_util.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {
namespace {

using namespace surfaces_test;

// Oracle: the parameters u in [0, 1] where the image of p + u e meets the image curve
// X'(tau), tau in range. The image of the line is the straight line through the images of
// p and p + e; the image curve's signed distance h(tau) from it is sampled and bisected
// for the crossing image point C', then u is bisected along the (monotone) image path.
std::vector<double> oracleCrossings(const Camera& camera, const FeatureCurve& curve, const Vec3& p,
                                    const Vec3& e) {
  const Vec2 p0 = imageXY(camera, p), p1 = imageXY(camera, p + e);
  const Vec2 dir = (p1 - p0).normalized();
  auto h = [&](double tau) { return cross2(dir, imageXY(camera, curve.point(tau)) - p0); };
  auto along = [&](double u) { return (imageXY(camera, p + u * e) - p0).dot(dir); };
  std::vector<double> out;
  const int n = 4000;
  const double t0 = curve.tauMin(), t1 = curve.tauMax();
  for (int i = 0; i < n; ++i) {
    double a = t0 + (t1 - t0) * i / n, b = i + 1 == n ? t1 : t0 + (t1 - t0) * (i + 1) / n;
    if ((h(a) > 0) == (h(b) > 0)) continue;
    for (int k = 0; k < 200 && b - a > 1e-16; ++k) {
      const double m = 0.5 * (a + b);
      ((h(m) > 0) == (h(a) > 0) ? a : b) = m;
    }
    const double target = (imageXY(camera, curve.point(0.5 * (a + b))) - p0).dot(dir);
    double lo = 0, hi = 1;
    if (target < along(lo) || target > along(hi)) continue;  // outside the segment's image
    for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
      const double m = 0.5 * (lo + hi);
      (along(m) < target ? lo : hi) = m;
    }
    out.push_back(0.5 * (lo + hi));
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Crossing {
  double u;
  SideWitness w;
};

// Sign changes of the witness along p + u e, localised by bisection.
std::vector<Crossing> witnessCrossings(const VisualSurface& s, const Vec3& p, const Vec3& e) {
  std::vector<Crossing> out;
  const int n = 4000;
  auto value = [&](double u) { return s.witness(p + u * e).value; };
  for (int i = 0; i < n; ++i) {
    double a = double(i) / n, b = double(i + 1) / n;
    if ((value(a) > 0) == (value(b) > 0)) continue;
    for (int k = 0; k < 200 && b - a > 1e-16; ++k) {
      const double m = 0.5 * (a + b);
      ((value(m) > 0) == (value(a) > 0) ? a : b) = m;
    }
    out.push_back({0.5 * (a + b), s.witness(p + 0.5 * (a + b) * e)});
  }
  return out;
}

void checkCrossings(const VisualSurface& s, const Vec3& p, const Vec3& e, int* found) {
  const std::vector<double> oracle = oracleCrossings(s.camera(), s.feature(), p, e);
  std::vector<double> on_curve;
  for (const Crossing& c : witnessCrossings(s, p, e)) {
    ASSERT_TRUE(c.w.ok());
    // A genuine zero, not a jump: the witness is continuous.
    EXPECT_NEAR(c.w.value, 0.0, 1e-12);
    if (c.w.in_tau_range) {
      on_curve.push_back(c.u);
      continue;
    }
    // Off the curve: the zero is on the extension of the supporting curve.
    const Vec3 q = p + c.u * e;
    if (const SegmentFeature* seg = s.feature().segment()) {
      const Vec3 n = (seg->start() - s.camera().centre()).cross(seg->end() - s.camera().centre());
      EXPECT_NEAR(n.normalized().dot(q - s.camera().centre()), 0.0, 1e-12);
    }
    if (const EllipseArcFeature* arc = s.feature().ellipseArc()) {
      const Vec3 c0 = s.camera().centre(), d = q - c0, nn = arc->normal();
      const Vec3 y = c0 + (nn.dot(arc->centre() - c0) / nn.dot(d)) * d - arc->centre();
      const double a = arc->axisU().norm(), b = arc->axisV().norm();
      EXPECT_NEAR(
          std::pow(y.dot(arc->axisU()) / (a * a), 2) + std::pow(y.dot(arc->axisV()) / (b * b), 2),
          1.0, 1e-9);
    }
  }
  ASSERT_EQ(on_curve.size(), oracle.size());
  for (std::size_t i = 0; i < oracle.size(); ++i) EXPECT_NEAR(on_curve[i], oracle[i], 1e-9);
  *found += static_cast<int>(oracle.size());
}

// A random line through a random point of the surface region, so crossings are common.
void randomLine(std::mt19937_64& rng, const VisualSurface& s, Vec3* p, Vec3* e) {
  const Vec3 mid = s.point(uniform(rng, s.tauMin(), s.tauMax()), uniform(rng, -0.2, 0.3));
  *e = uniform(rng, 0.2, 1.5) * randomUnit(rng);
  *p = mid - uniform(rng, 0.2, 0.8) * *e;
}

TEST(VisualSurfaceWitness, SegmentSignChangesExactlyAtImageCrossings) {
  std::mt19937_64 rng(21);
  int found = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Camera camera = randomCamera(rng);
    const VisualSurface s(camera, randomSegment(rng));
    Vec3 p, e;
    randomLine(rng, s, &p, &e);
    checkCrossings(s, p, e, &found);
  }
  EXPECT_GT(found, 5);
}

TEST(VisualSurfaceWitness, PolylineSignChangesExactlyAtImageCrossings) {
  std::mt19937_64 rng(22);
  int found = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Camera camera = randomCamera(rng);
    const VisualSurface s(camera, randomFacingPolyline(rng, camera, 6));
    Vec3 p, e;
    randomLine(rng, s, &p, &e);
    checkCrossings(s, p, e, &found);
  }
  EXPECT_GT(found, 5);
}

TEST(VisualSurfaceWitness, ArcSignChangesExactlyAtImageCrossings) {
  std::mt19937_64 rng(23);
  int found = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Camera camera = randomCamera(rng);
    const VisualSurface s(camera, randomArc(rng));
    Vec3 p, e;
    randomLine(rng, s, &p, &e);
    checkCrossings(s, p, e, &found);
  }
  EXPECT_GT(found, 5);
}

TEST(VisualSurfaceWitness, PositiveOnTheNormalSideAndZeroOnTheSurface) {
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 10; ++trial) {
    const Camera camera = randomCamera(rng);
    for (const VisualSurface& s : {VisualSurface(camera, randomSegment(rng)),
                                   VisualSurface(camera, randomFacingPolyline(rng, camera, 4)),
                                   VisualSurface(camera, randomArc(rng))}) {
      for (int i = 0; i < 10; ++i) {
        const double tau = uniform(rng, s.tauMin(), s.tauMax());
        const double lambda = uniform(rng, 0, 1);
        const Vec3 on = s.point(tau, lambda);
        const SideWitness w = s.witness(on);
        EXPECT_NEAR(w.value, 0.0, 1e-12);
        EXPECT_TRUE(w.onSurfaceSide());
        EXPECT_NEAR(w.tau, tau, 1e-6);
        EXPECT_NEAR(w.lambda, lambda, 1e-6);
        const Vec3 n = *s.normal(tau, lambda);
        EXPECT_GT(s.witness(on + 1e-4 * n).value, 0.0);
        EXPECT_LT(s.witness(on - 1e-4 * n).value, 0.0);
      }
    }
  }
}

TEST(VisualSurfaceWitness, SegmentWitnessIsSignedImageDistance) {
  std::mt19937_64 rng(25);
  const Camera camera = randomCamera(rng);
  const SegmentFeature seg = randomSegment(rng);
  const VisualSurface s(camera, seg);
  const Vec2 a = imageXY(camera, seg.start()), b = imageXY(camera, seg.end());
  for (int i = 0; i < 20; ++i) {
    const Vec3 q = randomVec(rng, 0.5);
    const Vec2 qi = imageXY(camera, q);
    const double line_dist = std::abs(cross2(b - a, qi - a)) / (b - a).norm();
    EXPECT_NEAR(std::abs(s.witness(q).value), line_dist, 1e-15);
  }
}

TEST(VisualSurfaceWitness, PointsWithoutImageGetAStatusNotNaN) {
  std::mt19937_64 rng(26);
  const Camera camera = randomCamera(rng);
  const VisualSurface s(camera, randomArc(rng));
  const SideWitness at = s.witness(camera.centre());
  EXPECT_FALSE(at.ok());
  EXPECT_EQ(at.status, ProjectionStatus::kAtCentre);
  EXPECT_FALSE(at.onSurfaceSide());
  const SideWitness behind = s.witness(camera.centre() + camera.axisK());
  EXPECT_EQ(behind.status, ProjectionStatus::kBehindCentre);
  EXPECT_EQ(behind.value, 0.0);
  EXPECT_FALSE(std::isnan(behind.lambda));
}

}  // namespace
}  // namespace viscon
