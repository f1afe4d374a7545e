// VisualSurface::nearestPoint against a brute-force grid, and intersectSegment /
// intersectRay against sign changes of the witness sampled along the segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "surface_test_util.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {
namespace {

using namespace surfaces_test;

// Brute force: a 200 x 200 grid over (tau, lambda); every local minimum of the grid is
// refined by grid search: a 41 x 41 grid over +-2 cells around the best point, re-centred
// while the best lies on the window's edge, then shrunk ten-fold, down to 1e-9 of a cell.
double bruteForceDistance(const VisualSurface& s, const Vec3& q) {
  const double t0 = s.tauMin(), t1 = s.tauMax(), l0 = s.lambdaMin(), l1 = s.lambdaMax();
  const int n = 200;
  auto dist = [&](double tau, double lambda) { return (s.point(tau, lambda) - q).norm(); };
  auto refine = [&](double tau, double lambda, double dt, double dl) {
    double best = dist(tau, lambda);
    const int m = 40;
    for (int iter = 0; iter < 400 && dt > 1e-9 * (t1 - t0) / n; ++iter) {
      const double ta = std::max(t0, tau - 2 * dt), tb = std::min(t1, tau + 2 * dt);
      const double la = std::max(l0, lambda - 2 * dl), lb = std::min(l1, lambda + 2 * dl);
      int bi = -1, bj = -1;
      for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= m; ++j) {
          const double ti = ta + (tb - ta) * i / m, lj = la + (lb - la) * j / m;
          const double d = dist(ti, lj);
          if (d < best) {
            best = d;
            tau = ti;
            lambda = lj;
            bi = i;
            bj = j;
          }
        }
      const bool on_edge = (bi == 0 && ta > t0) || (bi == m && tb < t1) || (bj == 0 && la > l0) ||
                           (bj == m && lb < l1);
      if (!on_edge) {
        dt /= 10;
        dl /= 10;
      }
    }
    return best;
  };
  std::vector<double> grid((n + 1) * (n + 1));
  auto at = [&](int i, int j) -> double& { return grid[i * (n + 1) + j]; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) at(i, j) = dist(t0 + (t1 - t0) * i / n, l0 + (l1 - l0) * j / n);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      bool local_min = true;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int a = i + di, b = j + dj;
          if (a >= 0 && a <= n && b >= 0 && b <= n && at(a, b) < at(i, j)) local_min = false;
        }
      if (local_min)
        best = std::min(best, refine(t0 + (t1 - t0) * i / n, l0 + (l1 - l0) * j / n, (t1 - t0) / n,
                                     (l1 - l0) / n));
    }
  return best;
}

void checkNearest(const VisualSurface& s, const Vec3& q) {
  const SurfacePoint n = s.nearestPoint(q);
  EXPECT_GE(n.tau, s.tauMin());
  EXPECT_LE(n.tau, s.tauMax());
  EXPECT_GE(n.lambda, s.lambdaMin());
  EXPECT_LE(n.lambda, s.lambdaMax());
  EXPECT_NEAR((n.point - s.point(n.tau, n.lambda)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(n.distance, (q - n.point).norm(), 1e-15);
  const double brute = bruteForceDistance(s, q);
  EXPECT_LE(n.distance, brute + 1e-12);
  EXPECT_NEAR(n.distance, brute, 1e-9) << "feature kind " << int(s.feature().kind());
}

TEST(VisualSurfaceNearest, MatchesBruteForceForEveryKind) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 4; ++trial) {
    const Camera camera = randomCamera(rng);
    const SurfaceOptions extended{-0.3, 0.8, "f"};
    for (const VisualSurface& s :
         {VisualSurface(camera, randomSegment(rng)),
          VisualSurface(camera, randomSegment(rng), extended),
          VisualSurface(camera, randomFacingPolyline(rng, camera, 3)),
          VisualSurface(camera, randomArc(rng)), VisualSurface(camera, randomArc(rng), extended)})
      for (int i = 0; i < 3; ++i) {
        // Near the surface's feature end, and anywhere along it.
        checkNearest(s, s.point(uniform(rng, s.tauMin(), s.tauMax()), uniform(rng, -0.2, 1.0)) +
                            randomVec(rng, 0.3));
      }
  }
}

TEST(VisualSurfaceNearest, SegmentInteriorIsThePlaneProjection) {
  std::mt19937_64 rng(32);
  const Camera camera = randomCamera(rng);
  const SegmentFeature seg = randomSegment(rng);
  const VisualSurface s(camera, seg);
  const Vec3 n = (seg.start() - camera.centre()).cross(seg.end() - camera.centre()).normalized();
  for (int i = 0; i < 20; ++i) {
    const double tau = uniform(rng, 0.05, 0.95), lambda = uniform(rng, 0.05, 0.95);
    const double offset = uniform(rng, -0.01, 0.01);
    const SurfacePoint p = s.nearestPoint(s.point(tau, lambda) + offset * n);
    EXPECT_NEAR(p.distance, std::abs(offset), 1e-13);
    EXPECT_NEAR(p.tau, tau, 1e-9);
    EXPECT_NEAR(p.lambda, lambda, 1e-9);
  }
}

struct WitnessCrossing {
  double u;
  SideWitness w;
};

// Sign changes of the witness along p + u e for u in [0, u_max], localised by bisection;
// only those that are points of S (tau and lambda in range).
std::vector<double> witnessHits(const VisualSurface& s, const Vec3& p, const Vec3& e,
                                double u_max) {
  std::vector<double> out;
  const int n = 8000;
  auto value = [&](double u) { return s.witness(p + u * e).value; };
  for (int i = 0; i < n; ++i) {
    double a = u_max * i / n, b = u_max * (i + 1) / n;
    if ((value(a) > 0) == (value(b) > 0)) continue;
    for (int k = 0; k < 200 && b - a > 1e-16; ++k) {
      const double m = 0.5 * (a + b);
      ((value(m) > 0) == (value(a) > 0) ? a : b) = m;
    }
    const double u = 0.5 * (a + b);
    if (s.witness(p + u * e).onSurfaceSide()) out.push_back(u);
  }
  return out;
}

void checkHits(const VisualSurface& s, const std::vector<SurfaceHit>& hits,
               const std::vector<double>& expected, const Vec3& p, const Vec3& e, int* count) {
  ASSERT_EQ(hits.size(), expected.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    EXPECT_NEAR(hits[i].u, expected[i], 1e-9);
    EXPECT_NEAR((hits[i].point - (p + hits[i].u * e)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((hits[i].point - s.point(hits[i].tau, hits[i].lambda)).norm(), 0.0, 1e-9);
  }
  *count += static_cast<int>(hits.size());
}

void checkSegmentAndRay(std::mt19937_64& rng, const VisualSurface& s, int* count) {
  const Vec3 mid = s.point(uniform(rng, s.tauMin(), s.tauMax()), uniform(rng, 0.0, 1.0));
  const Vec3 e = uniform(rng, 0.1, 1.5) * randomUnit(rng);
  const Vec3 p = mid - uniform(rng, 0.0, 1.0) * e;
  checkHits(s, s.intersectSegment(p, p + e), witnessHits(s, p, e, 1.0), p, e, count);
  // A ray: compare over a long stretch (the surface lies within a few metres).
  const double u_max = 8.0 / e.norm();
  std::vector<SurfaceHit> ray = s.intersectRay(p, e);
  for (const SurfaceHit& h : ray) EXPECT_LE(h.u, u_max);
  checkHits(s, ray, witnessHits(s, p, e, u_max), p, e, count);
}

TEST(VisualSurfaceIntersect, SegmentAndRayMatchWitnessSampling) {
  std::mt19937_64 rng(33);
  int count = 0;
  for (int trial = 0; trial < 15; ++trial) {
    const Camera camera = randomCamera(rng);
    for (const VisualSurface& s : {VisualSurface(camera, randomSegment(rng)),
                                   VisualSurface(camera, randomFacingPolyline(rng, camera, 5)),
                                   VisualSurface(camera, randomArc(rng)),
                                   VisualSurface(camera, randomArc(rng), {-0.5, 0.7, "f"})})
      checkSegmentAndRay(rng, s, &count);
  }
  EXPECT_GT(count, 60);
}

TEST(VisualSurfaceIntersect, CrossingThroughThePolylineVertexLineIsReportedOnce) {
  std::mt19937_64 rng(34);
  const Camera camera = randomCamera(rng);
  const VisualSurface s(camera, randomFacingPolyline(rng, camera, 3));
  const Vec3 on = s.point(1.0, 0.4);
  const Vec3 n = *s.normal(0.5, 0) + *s.normal(1.5, 0);
  const std::vector<SurfaceHit> hits = s.intersectSegment(on - 0.01 * n, on + 0.01 * n);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].tau, 1.0, 1e-9);
  EXPECT_NEAR(hits[0].lambda, 0.4, 1e-9);
  EXPECT_NEAR(hits[0].u, 0.5, 1e-9);
}

TEST(VisualSurfaceIntersect, BadRayDirectionIsInputError) {
  std::mt19937_64 rng(35);
  const Camera camera = randomCamera(rng);
  const VisualSurface s(camera, randomSegment(rng));
  EXPECT_THROW(s.intersectRay(Vec3::Zero(), Vec3::Zero()), InputError);
}

}  // namespace
}  // namespace viscon
