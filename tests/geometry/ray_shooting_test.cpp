#include "viscon/geometry/ray_shooting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "viscon/common/error.h"

namespace viscon {
namespace {

// Independent brute force in plain doubles: solve p + t d = a + s (b − a) for every segment.
struct Brute {
  double t = std::numeric_limits<double>::infinity();
  std::size_t index = 0;
};
Brute bruteForce(const std::vector<Segment>& segs, const Vec2& p, const Vec2& d) {
  Brute best;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Vec2 e = segs[i].b - segs[i].a, w = segs[i].a - p;
    const double den = d.x() * (-e.y()) - d.y() * (-e.x());
    if (den == 0.0) continue;
    const double t = (w.x() * (-e.y()) - w.y() * (-e.x())) / den;
    const double s = (d.x() * w.y() - d.y() * w.x()) / den;
    if (t > 0 && s >= 0 && s <= 1 && t < best.t) best = {t, i};
  }
  return best;
}

std::vector<Segment> randomSegments(std::mt19937& rng, int n, double size, double len) {
  std::uniform_real_distribution<double> u(0, size), l(-len, len);
  std::vector<Segment> segs;
  for (int i = 0; i < n; ++i) {
    const Vec2 a(u(rng), u(rng));
    segs.push_back({a, a + Vec2(l(rng), l(rng))});
  }
  return segs;
}

TEST(RayShooting, GridAndLinearScanMatchBruteForce) {
  std::mt19937 rng(17);
  for (int n : {1, 10, 200, 3000}) {
    const auto segs = randomSegments(rng, n, 10.0, n > 500 ? 0.3 : 1.5);
    const RayShooter shooter(segs);
    std::uniform_real_distribution<double> u(-2, 12), ang(0, 2 * M_PI);
    int hits = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p(u(rng), u(rng));
      const double a = ang(rng);
      const Vec2 d = (k % 3 + 0.5) * Vec2(std::cos(a), std::sin(a));
      const Brute expect = bruteForce(segs, p, d);
      const auto lin = firstHit(segs, p, d);
      const auto grid = shooter.shoot(p, d);
      ASSERT_EQ(lin.has_value(), std::isfinite(expect.t)) << n << " " << k;
      ASSERT_EQ(grid.has_value(), lin.has_value());
      if (!lin) continue;
      ++hits;
      EXPECT_NEAR(lin->t, expect.t, 1e-9 * std::max(1.0, expect.t));
      EXPECT_EQ(lin->segment, expect.index);
      EXPECT_EQ(grid->segment, lin->segment);
      EXPECT_EQ(grid->t, lin->t);
      EXPECT_NEAR((lin->point - (p + expect.t * d)).norm(), 0.0, 1e-9);
    }
    EXPECT_GT(hits, n > 1 ? 300 : 0) << n;
  }
}

TEST(RayShooting, AxisAlignedRaysAndGridBorders) {
  // A lattice of unit squares' edges: rays along grid lines and through vertices.
  std::vector<Segment> segs;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j < 10; ++j) {
      segs.push_back({Vec2(i, j), Vec2(i, j + 1)});
      segs.push_back({Vec2(j, i), Vec2(j + 1, i)});
    }
  const RayShooter shooter(segs);
  for (double y : {0.5, 3.25, 9.75}) {
    const auto hit = shooter.shoot({0.5, y}, {1, 0});
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 0.5);
    EXPECT_EQ(hit->point, Vec2(1, y));
    EXPECT_EQ(firstHit(segs, {0.5, y}, {1, 0})->segment, hit->segment);
  }
  // A ray through a lattice vertex hits it (several edges tie; lowest index wins).
  const auto diag = shooter.shoot({0.5, 0.5}, {1, 1});
  ASSERT_TRUE(diag);
  EXPECT_DOUBLE_EQ(diag->t, 0.5);
  EXPECT_EQ(diag->segment, firstHit(segs, {0.5, 0.5}, {1, 1})->segment);
  // From outside the grid.
  const auto outside = shooter.shoot({-5, 2.5}, {1, 0});
  ASSERT_TRUE(outside);
  EXPECT_DOUBLE_EQ(outside->t, 5.0);
  EXPECT_FALSE(shooter.shoot({-5, 2.5}, {-1, 0}));
  EXPECT_FALSE(shooter.shoot({-5, 20}, {1, 0}));
}

TEST(RayShooting, Conventions) {
  const Segment s{{1, -1}, {1, 1}};
  EXPECT_DOUBLE_EQ(*rayHitsSegment({0, 0}, {2, 0}, s), 0.5);  // t in units of |d|
  EXPECT_DOUBLE_EQ(*rayHitsSegment({0, 0}, {1, 1}, s), 1.0);  // through an end point
  EXPECT_FALSE(rayHitsSegment({0, 0}, {-1, 0}, s));           // behind
  EXPECT_FALSE(rayHitsSegment({1, 0}, {1, 0}, s));            // starts on the segment
  EXPECT_FALSE(rayHitsSegment({1, 5}, {1, 0}, s));            // starts on its line
  const Segment along{{3, 0}, {5, 0}};
  EXPECT_DOUBLE_EQ(*rayHitsSegment({0, 0}, {1, 0}, along), 3.0);  // collinear, ahead
  EXPECT_FALSE(rayHitsSegment({4, 0}, {1, 0}, along));            // collinear, starts on it
  EXPECT_FALSE(rayHitsSegment({6, 0}, {1, 0}, along));            // collinear, behind
  EXPECT_THROW(firstHit(std::vector<Segment>{s}, {0, 0}, {0, 0}), InputError);
  EXPECT_THROW(RayShooter({{Vec2(1, 1), Vec2(1, 1)}}), InputError);
}

TEST(Box, LocateAndRayExit) {
  const Box box({-1, 0}, {3, 2});
  EXPECT_EQ(box.locate({0, 1}), Containment::kInside);
  EXPECT_EQ(box.locate({3, 1}), Containment::kBoundary);
  EXPECT_EQ(box.locate({3.5, 1}), Containment::kOutside);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-1, 3), uy(0, 2), ang(0, 2 * M_PI);
  for (int k = 0; k < 1000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    const double a = ang(rng);
    const Vec2 d(std::cos(a), std::sin(a));
    const Box::Exit e = box.rayExit(p, d);
    // Oracle: the exit point is on the boundary and the point just before it is inside.
    EXPECT_EQ(box.locate(e.point), Containment::kBoundary);
    EXPECT_NEAR((e.point - (p + e.t * d)).norm(), 0.0, 1e-12);
    EXPECT_NE(box.locate(p + (e.t * (1 - 1e-9)) * d), Containment::kOutside);
    EXPECT_EQ(box.locate(p + (e.t + 1e-9) * d), Containment::kOutside);
  }
  EXPECT_EQ(box.rayExit({0, 1}, {0, 1}).side, 3);
  EXPECT_DOUBLE_EQ(box.rayExit({0, 1}, {0, 1}).t, 1.0);
  EXPECT_THROW(box.rayExit({5, 5}, {1, 0}), InputError);
  EXPECT_THROW(Box({0, 0}, {0, 1}), InputError);
}

// A ray nearly parallel to a segment it crosses, where cross(d, b − a) rounds to zero in
// doubles (3 · 2·fl(1/3) − 2 rounds to 0; exactly −2^-53): both lines pass through the
// origin, so the hit is at t = 1 exactly.
TEST(RayShooting, NearlyParallelCrossingHasTheExactHit) {
  const double third = 1.0 / 3.0;
  const Segment s{Vec2(-1.0, -third), Vec2(1.0, third)};
  const Vec2 d(3.0, 1.0), p(-3.0, -1.0);
  const Vec2 e = s.b - s.a;
  ASSERT_EQ(d.x() * e.y() - d.y() * e.x(), 0.0);  // the double denominator
  const auto t = rayHitsSegment(p, d, s);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1.0, 1e-15);
}

}  // namespace
}  // namespace viscon
