// The planner's release widenings and their fans (src/planning/segment_pieces.cpp): a fan
// over several directions contains each direction's widening, exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../src/planning/planner_internal.h"
#include "viscon/geometry/polygon_set.h"

namespace viscon::planning_detail {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }

TEST(ReleaseFan, ContainsEveryWideningOfItsDirections) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 a(u(rng) * 4 - 2, u(rng) * 4 - 2);
    std::vector<Vec2> pts{a};
    if (trial % 2 == 0) pts.push_back(a + unit(2 * kPi * u(rng)) * (0.01 + u(rng)));
    const double theta = (2.0 + 15.0 * u(rng)) * kPi / 180.0;
    const double travel = 1e-4 + 0.05 * u(rng);
    // Directions within an arc narrower than 0.9π less the cones (the fan's limit).
    const double base = 2 * kPi * u(rng), spread = (0.9 * kPi - 2.0 * theta) * 0.98 * u(rng);
    std::vector<Vec2> dirs;
    const int n = 2 + trial % 9;
    for (int k = 0; k < n; ++k) dirs.push_back(unit(base + spread * (k == 0 ? 0.0 : u(rng))));
    const std::optional<Polygon> fan = releaseFan(pts, dirs, theta, travel);
    ASSERT_TRUE(fan) << trial;
    const PolygonSet fan_set(*fan);
    std::vector<Polygon> ws;
    for (const Vec2& d : dirs) ws.push_back(releaseWidening(pts, d, theta, travel));
    std::vector<const Polygon*> ptrs;
    for (const Polygon& w : ws) ptrs.push_back(&w);
    const std::vector<char> inside = fan_set.containsConvex(ptrs);
    for (std::size_t k = 0; k < ws.size(); ++k) EXPECT_TRUE(inside[k]) << trial << " " << k;
    // And it is not much larger: every vertex within the widened reach of a lift-off point.
    const double reach = travel / std::cos(theta) / std::cos(kPi / 24) * (1 + 1e-9);
    for (const Vec2& v : fan->vertices()) {
      double nearest = 1e300;
      for (const Vec2& p : pts) nearest = std::min(nearest, (v - p).norm());
      EXPECT_LE(nearest, reach) << trial;
    }
  }
}

TEST(ReleaseFan, NoneForAWideArcOrNoDirection) {
  const std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0)};
  const double theta = 10.0 * kPi / 180.0;
  EXPECT_FALSE(releaseFan(pts, {unit(0.1), unit(0.1 + 0.8 * kPi)}, theta, 0.01));
  EXPECT_FALSE(releaseFan(pts, {}, theta, 0.01));
  EXPECT_TRUE(releaseFan(pts, {unit(0.5 * kPi), unit(0.6 * kPi)}, theta, 0.01));
}

}  // namespace
}  // namespace viscon::planning_detail
