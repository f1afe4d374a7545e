#include "viscon/geometry/predicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace viscon {
namespace {

__extension__ using Int128 = __int128;

// Exact oracle for points whose coordinates are integer multiples of 2^-53 below 32:
// scaled coordinates are integers < 2^58, so the determinant fits in __int128.
int exactSign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto n = [](double x) { return static_cast<Int128>(std::ldexp(x, 53)); };
  const Int128 det =
      (n(b.x()) - n(a.x())) * (n(c.y()) - n(a.y())) - (n(b.y()) - n(a.y())) * (n(c.x()) - n(a.x()));
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

TEST(Orientation, SimpleCases) {
  EXPECT_EQ(orientation({0, 0}, {1, 0}, {0, 1}), Orientation::kCounterClockwise);
  EXPECT_EQ(orientation({0, 0}, {1, 0}, {0, -1}), Orientation::kClockwise);
  EXPECT_EQ(orientation({0, 0}, {1, 1}, {3, 3}), Orientation::kCollinear);
}

// Shewchuk's classic failure of naive orientation: points near the line y = x, perturbed
// by a few ulps. The naive double determinant gets many of these wrong; ours must not.
TEST(Orientation, ExactNearDegenerateGrid) {
  const Vec2 b(12, 12), c(24, 24);
  int naiveWrong = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const Vec2 a(0.5 + i * std::ldexp(1.0, -53), 0.5 + j * std::ldexp(1.0, -53));
      const int expected = exactSign(a, b, c);
      EXPECT_EQ(static_cast<int>(orientation(a, b, c)), expected) << i << " " << j;
      const double naive = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      naiveWrong += (naive > 0 ? 1 : (naive < 0 ? -1 : 0)) != expected;
    }
  }
  EXPECT_GT(naiveWrong, 0) << "the test should exercise cases where doubles fail";
}

TEST(Orientation, RandomAgainstIntegerOracle) {
  std::mt19937_64 rng(3);
  // Coordinates in [8, 16): every double there, c included, is a multiple of 2^-53.
  std::uniform_int_distribution<std::int64_t> u(std::int64_t{1} << 56, (std::int64_t{1} << 57) - 1);
  for (int k = 0; k < 20000; ++k) {
    const auto pt = [&] {
      return Vec2(std::ldexp(double(u(rng)), -53), std::ldexp(double(u(rng)), -53));
    };
    const Vec2 a = pt(), b = pt();
    // c on the line a-b up to rounding: the hard case.
    const double s = std::ldexp(double(u(rng) % 1024), -10);
    const Vec2 c = a + s * (b - a);
    EXPECT_EQ(static_cast<int>(orientation(a, b, c)), exactSign(a, b, c))
        << std::hexfloat << a.transpose() << " " << b.transpose() << " " << c.transpose();
  }
}

TEST(SideOfLine, AgreesWithOrientationForExactDirections) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p(u(rng), u(rng)), a(u(rng), u(rng));
    const Vec2 d = Vec2(std::round(u(rng)), std::round(u(rng))) + Vec2(0.5, 0.25);
    // p + d is exact here only if no rounding happens; compare with the robust sign of
    // cross(d, a − p) computed in long double as a sanity check away from degeneracy.
    const long double cr =
        static_cast<long double>(d.x()) * (a.y() - static_cast<long double>(p.y())) -
        static_cast<long double>(d.y()) * (a.x() - static_cast<long double>(p.x()));
    if (std::fabs(static_cast<double>(cr)) < 1e-9) continue;
    EXPECT_EQ(sideOfLine(p, d, a), cr > 0 ? 1 : -1);
  }
  EXPECT_EQ(sideOfLine({0, 0}, {1, 1}, {3, 3}), 0);
  EXPECT_EQ(sideOfLine({0.1, 0.1}, {0.1, 0.1}, {0.3, 0.3}), 0);  // exact, though 0.1+0.1 rounds
}

TEST(SegmentIntersection, Kinds) {
  auto r = intersectSegments({0, 0}, {2, 2}, {0, 2}, {2, 0});
  EXPECT_EQ(r.kind, SegmentIntersection::kPoint);
  EXPECT_EQ(r.first, Vec2(1, 1));
  r = intersectSegments({0, 0}, {2, 0}, {1, 0}, {1, 5});  // T-junction
  EXPECT_EQ(r.kind, SegmentIntersection::kPoint);
  EXPECT_EQ(r.first, Vec2(1, 0));
  r = intersectSegments({0, 0}, {3, 0}, {2, 0}, {5, 0});  // collinear overlap
  EXPECT_EQ(r.kind, SegmentIntersection::kOverlap);
  EXPECT_EQ(r.first.cwiseMin(r.second), Vec2(2, 0));
  EXPECT_EQ(r.first.cwiseMax(r.second), Vec2(3, 0));
  EXPECT_EQ(intersectSegments({0, 0}, {1, 0}, {2, 0}, {3, 0}).kind, SegmentIntersection::kNone);
  EXPECT_EQ(intersectSegments({0, 0}, {1, 0}, {0, 1}, {1, 1}).kind, SegmentIntersection::kNone);
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 1}, {1.5, 0}, {1.5, 1}));
  EXPECT_TRUE(onSegment({0, 0}, {4, 2}, {2, 1}));
  EXPECT_FALSE(onSegment({0, 0}, {4, 2}, {6, 3}));
}

TEST(SegmentIntersection, PointMatchesClosedForm) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 500; ++k) {
    const Vec2 a0(u(rng), u(rng)), a1(u(rng), u(rng)), b0(u(rng), u(rng)), b1(u(rng), u(rng));
    const auto r = intersectSegments(a0, a1, b0, b1);
    const Vec2 da = a1 - a0, db = b1 - b0;
    const double den = cross2(da, db);
    const double s = cross2(b0 - a0, db) / den, t = cross2(b0 - a0, da) / den;
    const bool expect = s > 1e-9 && s < 1 - 1e-9 && t > 1e-9 && t < 1 - 1e-9;
    const bool expectNot = s < -1e-9 || s > 1 + 1e-9 || t < -1e-9 || t > 1 + 1e-9;
    if (expect) {
      ASSERT_EQ(r.kind, SegmentIntersection::kPoint);
      EXPECT_NEAR((r.first - (a0 + s * da)).norm(), 0.0, 1e-12);
    } else if (expectNot) {
      EXPECT_EQ(r.kind, SegmentIntersection::kNone);
    }
  }
}

}  // namespace
}  // namespace viscon
