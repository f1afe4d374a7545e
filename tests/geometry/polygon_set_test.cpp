#include "viscon/geometry/polygon_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <span>

#include "geometry/random_polygons.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

// Grid estimate of the area of {x in box : inside(x)} with n×n cell-centre samples.
double sampledArea(const Box& box, int n, const std::function<bool(const Vec2&)>& inside) {
  int hits = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      hits += inside(box.lo() + Vec2((i + 0.5) / n * box.width(), (j + 0.5) / n * box.height()));
  return box.area() * hits / (double(n) * n);
}

// Every point of the exact set's rounded pieces agrees with PolygonSet::locate.
void expectPiecesAgree(const PolygonSet& set, std::mt19937& rng, const Box& box) {
  const auto pieces = set.polygons();
  std::uniform_real_distribution<double> ux(box.lo().x(), box.hi().x()),
      uy(box.lo().y(), box.hi().y());
  for (int k = 0; k < 500; ++k) {
    const Vec2 q(ux(rng), uy(rng));
    bool inPieces = false;
    for (const auto& p : pieces) inPieces |= p.locate(q) != Containment::kOutside;
    EXPECT_EQ(set.contains(q), inPieces) << format(q);
  }
}

struct Pair {
  std::vector<Vec2> a, b;
};

class BooleanOps : public ::testing::TestWithParam<int> {};

TEST_P(BooleanOps, AreasAndContainmentMatchSampling) {
  std::mt19937 rng(100 + GetParam());
  const auto va = test::randomStar(rng, {0, 0}, 5 + GetParam() % 9, 0.4, 1.5);
  const auto vb = test::randomStar(rng, {0.6, 0.3}, 4 + GetParam() % 7, 0.4, 1.5);
  const Polygon a(va), b(vb);
  const PolygonSet sa(a), sb(b);
  const Box box({-2.5, -2.5}, {3.5, 3.5});
  const int n = 500;
  // A grid sample misclassifies at most the cells the boundaries cross: tolerance of
  // (perimeter × cell size).
  const double tol = (test::perimeter(va) + test::perimeter(vb)) * box.width() / n;
  const auto in = [](const Polygon& p, const Vec2& q) { return p.contains(q); };
  EXPECT_NEAR(sa.area(), test::shoelace(va), 1e-12);
  EXPECT_NEAR(sa.unionWith(sb).area(),
              sampledArea(box, n, [&](const Vec2& q) { return in(a, q) || in(b, q); }), tol);
  EXPECT_NEAR(sa.intersection(sb).area(),
              sampledArea(box, n, [&](const Vec2& q) { return in(a, q) && in(b, q); }), tol);
  EXPECT_NEAR(sa.difference(sb).area(),
              sampledArea(box, n, [&](const Vec2& q) { return in(a, q) && !in(b, q); }), tol);
  // Inclusion–exclusion holds to rounding of the exact areas.
  EXPECT_NEAR(sa.unionWith(sb).area() + sa.intersection(sb).area(), sa.area() + sb.area(), 1e-12);
  EXPECT_NEAR(sa.complement(box).area(), box.area() - sa.area(), 1e-12);
  // Point containment agrees with the booleans of the single polygons at random points.
  std::uniform_real_distribution<double> u(-2.5, 3.5);
  const PolygonSet uni = sa.unionWith(sb), inter = sa.intersection(sb), diff = sa.difference(sb);
  for (int k = 0; k < 400; ++k) {
    const Vec2 q(u(rng), u(rng));
    EXPECT_EQ(uni.contains(q), in(a, q) || in(b, q));
    EXPECT_EQ(inter.contains(q), in(a, q) && in(b, q));
    EXPECT_EQ(diff.contains(q), in(a, q) && !in(b, q));
  }
  expectPiecesAgree(uni, rng, box);
  expectPiecesAgree(diff, rng, box);
}

INSTANTIATE_TEST_SUITE_P(RandomPairs, BooleanOps, ::testing::Range(0, 12));

TEST(PolygonSet, ClosedFormsOfSquares) {
  const PolygonSet a(Polygon::rectangle(Box({0, 0}, {2, 2})));
  const PolygonSet b(Polygon::rectangle(Box({1, 1}, {3, 4})));
  EXPECT_DOUBLE_EQ(a.unionWith(b).area(), 4.0 + 6.0 - 1.0);
  EXPECT_DOUBLE_EQ(a.intersection(b).area(), 1.0);
  EXPECT_DOUBLE_EQ(a.difference(b).area(), 3.0);
  EXPECT_TRUE(a.difference(a).empty());
  EXPECT_TRUE(PolygonSet().empty());
  EXPECT_EQ(PolygonSet().area(), 0.0);
  // Squares sharing an edge merge into one rectangle.
  const PolygonSet c(Polygon::rectangle(Box({2, 0}, {3, 2})));
  EXPECT_EQ(a.unionWith(c).size(), 1u);
  EXPECT_DOUBLE_EQ(a.unionWith(c).area(), 6.0);
  EXPECT_EQ(a.unionWith(c).locate({2, 1}), Containment::kInside);
  EXPECT_EQ(a.locate({2, 1}), Containment::kBoundary);
  // A frame: the difference has a hole, returned counter-clockwise.
  const PolygonSet frame = PolygonSet(Box({-1, -1}, {3, 3})).difference(a);
  const auto pieces = frame.polygons();
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].holes().size(), 1u);
  EXPECT_GT(test::shoelace(pieces[0].holes()[0].vertices()), 0.0);
  EXPECT_DOUBLE_EQ(pieces[0].area(), 12.0);
  EXPECT_EQ(frame.locate({1, 1}), Containment::kOutside);
  EXPECT_EQ(frame.boundingBox().lo(), Vec2(-1, -1));
}

// Inputs that break inexact-construction kernels: many rotated copies of a square about a
// common centre (intersection points computed from rotated doubles), near-coincident
// copies, and differences that leave slivers far below the input's scale.
TEST(PolygonSetDegenerate, UnionOfRotatedSquares) {
  for (int k : {2, 3, 7, 16}) {
    std::vector<Polygon> squares;
    for (int i = 0; i < k; ++i)
      squares.emplace_back(test::square({0.3, -0.2}, 1.0, i * std::numbers::pi / (2 * k)));
    const PolygonSet u = PolygonSet::unionOf(squares);
    ASSERT_EQ(u.size(), 1u);
    // The intersection of all k squares is the regular 4k-gon with inradius 1/2.
    PolygonSet inter(squares[0]);
    for (const Polygon& s : squares) inter = inter.intersection(PolygonSet(s));
    EXPECT_NEAR(inter.area(), k * std::tan(std::numbers::pi / (4 * k)), 1e-12) << k;
    // The union against sampling.
    const Box box({-0.5, -1.0}, {1.1, 0.6});
    const int n = 600;
    const double sampled = sampledArea(box, n, [&](const Vec2& q) {
      for (const Polygon& s : squares)
        if (s.contains(q)) return true;
      return false;
    });
    EXPECT_NEAR(u.area(), sampled, 4.0 * 2 * std::numbers::pi * 0.71 * box.width() / n) << k;
  }
  // k = 2 has a closed form: 2 − (octagon of inradius 1/2) = 2 − 2 tan(π/8).
  const PolygonSet star =
      PolygonSet(Polygon(test::square({0, 0}, 1, 0)))
          .unionWith(PolygonSet(Polygon(test::square({0, 0}, 1, std::numbers::pi / 4))));
  EXPECT_NEAR(star.area(), 2.0 - 2.0 * std::tan(std::numbers::pi / 8), 1e-12);
}

TEST(PolygonSetDegenerate, NearlyCoincidentCopies) {
  const Polygon a(test::square({0.1, 0.7}, 1.0, 0.3));
  for (double angle : {1e-9, 1e-13, 1e-15}) {
    const Polygon b(test::square({0.1, 0.7}, 1.0, 0.3 + angle));
    const PolygonSet u = PolygonSet(a).unionWith(PolygonSet(b));
    const PolygonSet d = PolygonSet(a).difference(PolygonSet(b));
    EXPECT_NEAR(u.area(), 1.0, 1e-8) << angle;
    // Two slivers (four thin triangles) of total area ~ angle/4 · side²·…: tiny but exact.
    EXPECT_LT(d.area(), 1e-8) << angle;
    EXPECT_NEAR(u.area() - PolygonSet(a).intersection(PolygonSet(b)).area(),
                d.area() + PolygonSet(b).difference(PolygonSet(a)).area(), 1e-12);
  }
  // A difference with a copy shifted by 2^-40: the exact area of the sliver is 2^-40.
  const Polygon s = Polygon::rectangle(Box({0, 0}, {1, 1}));
  const Polygon t =
      Polygon::rectangle(Box({std::ldexp(1.0, -40), 0}, {1 + std::ldexp(1.0, -40), 1}));
  EXPECT_DOUBLE_EQ(PolygonSet(s).difference(PolygonSet(t)).area(), std::ldexp(1.0, -40));
  // Chains of operations stay exact: (s ∪ t) \ t \ s is empty.
  EXPECT_TRUE(PolygonSet(s)
                  .unionWith(PolygonSet(t))
                  .difference(PolygonSet(t))
                  .difference(PolygonSet(s))
                  .empty());
}

TEST(PolygonSet, DilationIsConservative) {
  const Polygon sq = Polygon::rectangle(Box({0, 0}, {1, 1}));
  const double r = 0.25;
  const int sides = 16;
  const PolygonSet grown = PolygonSet(sq).dilated(r, sides);
  const double big = r / std::cos(std::numbers::pi / sides);
  // area(S ⊕ P) = area(S) + perimeter-support term + area(P) for this aligned k-gon.
  EXPECT_NEAR(grown.area(), 1.0 + 4.0 * big + sides * r * r * std::tan(std::numbers::pi / sides),
              1e-9);
  EXPECT_GT(grown.area(), 1.0 + 4.0 * r + std::numbers::pi * r * r);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.6, 1.6);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q(u(rng), u(rng));
    const double dist = sq.contains(q) ? 0.0 : test::distanceToBoundary(sq.vertices(), q);
    if (dist <= r) {
      EXPECT_TRUE(grown.contains(q)) << format(q);
    }
    if (dist > big * (1 + 1e-9)) {
      EXPECT_FALSE(grown.contains(q)) << format(q);
    }
  }
  EXPECT_THROW(PolygonSet(sq).dilated(-1.0), InputError);
  EXPECT_THROW(PolygonSet(sq).dilated(0.1, 2), InputError);
}

TEST(PolygonSet, ErosionIsConservative) {
  const std::vector<Vec2> l{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  const Polygon shape(l);
  const double r = 0.2;
  const int sides = 12;
  const double big = r / std::cos(std::numbers::pi / sides);
  const PolygonSet shrunk = PolygonSet(shape).eroded(r, sides);
  EXPECT_GT(shrunk.area(), 0.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 3.5);
  for (int k = 0; k < 3000; ++k) {
    const Vec2 q(u(rng), u(rng));
    const double dist = shape.contains(q) ? test::distanceToBoundary(l, q) : -1.0;
    if (dist < r) {
      EXPECT_FALSE(shrunk.contains(q)) << format(q);
    }
    if (dist > big * (1 + 1e-9)) {
      EXPECT_TRUE(shrunk.contains(q)) << format(q);
    }
  }
  EXPECT_TRUE(PolygonSet(shape).eroded(0.6).empty());  // the arms are 1 wide
}

// A strip narrower than 2r erodes to nothing (the box test, before any Minkowski sum); one
// just wider keeps the points at least r from its sides, as the disc's erosion would.
TEST(PolygonSet, ErosionOfANarrowStrip) {
  const PolygonSet strip(Box(Vec2(0, 0), Vec2(5, 0.1)));
  EXPECT_TRUE(strip.eroded(0.05).empty());
  EXPECT_TRUE(strip.eroded(0.0500001).empty());
  const PolygonSet kept = strip.eroded(0.049);
  ASSERT_FALSE(kept.empty());
  const Box b = kept.boundingBox();
  EXPECT_GE(b.lo().y(), 0.049 - 1e-12);
  EXPECT_LE(b.hi().y(), 0.051 + 1e-12);
  EXPECT_TRUE(kept.contains(Vec2(2.5, 0.05)));
}

TEST(PolygonSet, ClassifySegment) {
  const PolygonSet s(Polygon({{0, 0}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}));  // notched square
  EXPECT_EQ(s.classifySegment({1, 1}, {3, 1}), SegmentPlacement::kInside);
  EXPECT_EQ(s.classifySegment({0, 0}, {4, 0}), SegmentPlacement::kInside);   // along an edge
  EXPECT_EQ(s.classifySegment({1, 3}, {3, 3}), SegmentPlacement::kCrosses);  // through the notch
  EXPECT_EQ(s.classifySegment({-1, -1}, {5, -1}), SegmentPlacement::kOutside);
  EXPECT_EQ(s.classifySegment({-1, 1}, {1, -1}), SegmentPlacement::kCrosses);
  EXPECT_EQ(s.classifySegment({-1, 0}, {-1, 4}), SegmentPlacement::kOutside);
  EXPECT_EQ(s.classifySegment({2, 2}, {2, 5}), SegmentPlacement::kCrosses);  // touches at (2,2)
  EXPECT_EQ(s.classifySegment({1, 3}, {3, 3.0000001}), SegmentPlacement::kCrosses);
  EXPECT_EQ(s.classifySegment({0.5, 3.5}, {3.5, 3.5}), SegmentPlacement::kCrosses);
  EXPECT_EQ(s.classifySegment({0.5, 0.5}, {3.5, 3.5}), SegmentPlacement::kInside);  // to the tip
}

// A checkerboard of unit squares (pieces meeting at corners) beside a square ring, with
// integer vertices: the boundary lies on the integer grid lines.
PolygonSet checkerboardAndRing() {
  std::vector<Polygon> squares;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      if ((i + j) % 2 == 0) squares.push_back(Polygon::rectangle(Box(Vec2(i, j), Vec2(i + 1, j + 1))));
  return PolygonSet::unionOf(squares).unionWith(
      PolygonSet(Box(Vec2(20, 0), Vec2(30, 10))).difference(PolygonSet(Box(Vec2(22, 2), Vec2(28, 8)))));
}

// The parameters t in [0, len] at which a + t d (d of slope 0, ∞ or ±1, a on the
// quarter-unit grid) meets a vertical or horizontal integer grid line, with 0 and len,
// sorted and without repeats: all exact.
std::vector<double> gridMeets(const Vec2& a, const Vec2& d, double len) {
  std::vector<double> ts{0.0, len};
  for (int k = -10; k <= 40; ++k) {
    if (d.x() != 0.0) ts.push_back((k - a.x()) / d.x());
    if (d.y() != 0.0) ts.push_back((k - a.y()) / d.y());
  }
  std::erase_if(ts, [&](double t) { return t < 0.0 || t > len; });
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

// The batched queries against one-point location (CGAL's walk, a separate code path):
// locateAll point by point, and classifySegments on segments of slope 0, ∞ or ±1 with
// quarter-unit ends. Such a segment meets the grid lines at exact parameters, and between
// two consecutive meets it lies in one open grid cell or along one cell edge, so the
// location of its ends, its meets and the midpoints between them decides its placement.
TEST(PolygonSet, BatchedQueriesMatchPointLocation) {
  const PolygonSet set = checkerboardAndRing();
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-8, 124), length(0, 40), dir(0, 3);
  std::vector<Vec2> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(0.25 * coord(rng), 0.25 * (coord(rng) % 48));
  const std::vector<Containment> where = set.locateAll(points);
  ASSERT_EQ(where.size(), points.size());
  int boundary = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(where[i], set.locate(points[i])) << format(points[i]);
    boundary += where[i] == Containment::kBoundary;
  }
  EXPECT_GT(boundary, 100);  // vertices and edges are exercised
  // A few points at a time are located by edge parity instead of the sweep: the same.
  for (std::size_t i = 0; i + 6 <= points.size(); i += 6) {
    const std::vector<Containment> few = set.locateAll(std::span<const Vec2>(points).subspan(i, 6));
    for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(few[k], where[i + k]) << format(points[i + k]);
  }
  const Vec2 dirs[] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<SegmentPlacement> want;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 a(0.25 * coord(rng), 0.25 * (coord(rng) % 48));
    const Vec2 d = dirs[dir(rng)];
    const double len = 0.25 * length(rng);
    const std::vector<double> ts = gridMeets(a, d, len);
    bool in = false, out = false;
    const auto note = [&](double t) { (set.locate(a + t * d) == Containment::kOutside ? out : in) = true; };
    for (std::size_t k = 0; k < ts.size(); ++k) {
      note(ts[k]);
      if (k + 1 < ts.size()) note(0.5 * (ts[k] + ts[k + 1]));
    }
    segments.emplace_back(a, a + len * d);
    want.push_back(in && out ? SegmentPlacement::kCrosses : in ? SegmentPlacement::kInside : SegmentPlacement::kOutside);
  }
  const std::vector<SegmentPlacement> got = set.classifySegments(segments);
  ASSERT_EQ(got.size(), segments.size());
  int count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < segments.size(); ++i) {
    ++count[static_cast<int>(want[i])];
    EXPECT_EQ(got[i], want[i]) << format(segments[i].first) << " to " << format(segments[i].second);
    if (i % 50 == 0) {
      EXPECT_EQ(set.classifySegment(segments[i].first, segments[i].second), want[i]);
    }
    if (i % 3 == 0 && i + 3 <= segments.size()) {  // a few at a time: by edge parity
      const std::vector<std::pair<Vec2, Vec2>> few(segments.begin() + static_cast<std::ptrdiff_t>(i),
                                                   segments.begin() + static_cast<std::ptrdiff_t>(i + 3));
      const std::vector<SegmentPlacement> placed = set.classifySegments(few);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(placed[k], want[i + k]) << i + k;
    }
  }
  for (int c : count) EXPECT_GT(c, 100);  // every answer is exercised
  EXPECT_TRUE(set.locateAll({}).empty());
  EXPECT_TRUE(set.classifySegments({}).empty());
  EXPECT_EQ(PolygonSet().locateAll(points), std::vector<Containment>(points.size(), Containment::kOutside));
}

// clipSegment against the same construction: on segments of slope 0, ∞ or ±1 with
// quarter-unit ends the inside length is the sum of the grid-cell pieces whose midpoints
// (or, for pieces along an edge, any point) lie in the set; every returned piece lies in the
// set, the pieces are disjoint and ordered from a.
TEST(PolygonSet, ClipSegmentMatchesTheGridPieces) {
  const PolygonSet set = checkerboardAndRing();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(-8, 124), length(1, 40), dir(0, 3);
  const Vec2 dirs[] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  int crossing = 0;
  for (int i = 0; i < 1500; ++i) {
    const Vec2 a(0.25 * coord(rng), 0.25 * (coord(rng) % 48));
    const Vec2 d = dirs[dir(rng)];
    const double len = 0.25 * length(rng);
    const std::vector<double> ts = gridMeets(a, d, len);
    double want = 0.0;
    for (std::size_t k = 0; k + 1 < ts.size(); ++k)
      if (set.contains(a + 0.5 * (ts[k] + ts[k + 1]) * d)) want += (ts[k + 1] - ts[k]) * d.norm();
    const Vec2 b = a + len * d;
    const auto pieces = set.clipSegment(a, b);
    double got = 0.0, last = -1.0;
    for (const auto& [p, q] : pieces) {
      EXPECT_EQ(set.classifySegment(p, q), SegmentPlacement::kInside) << format(p) << " to " << format(q);
      const double tp = (p - a).dot(d) / d.squaredNorm(), tq = (q - a).dot(d) / d.squaredNorm();
      EXPECT_LT(tp, tq);
      EXPECT_GT(tp, last);
      last = tq;
      got += (q - p).norm();
    }
    EXPECT_NEAR(got, want, 1e-12 * (1.0 + len)) << format(a) << " to " << format(b);
    crossing += want > 0.0 && want < len * d.norm() - 1e-12;
  }
  EXPECT_GT(crossing, 200);  // partly inside segments are exercised
  // A segment that only touches the set at a corner has no piece; one along an edge is whole.
  EXPECT_TRUE(set.clipSegment({0.5, 1.5}, {1.5, 0.5}).empty());
  const auto along = set.clipSegment({0, 0}, {1, 0});
  ASSERT_EQ(along.size(), 1u);
  EXPECT_EQ(along.front().first, Vec2(0, 0));
  EXPECT_EQ(along.front().second, Vec2(1, 0));
  // An end on a slanted boundary edge is pulled inside when rounding put it outside.
  const PolygonSet tri(Polygon({{0, 0}, {1, 0}, {0.1, 0.7}}));
  const auto cut = tri.clipSegment({0.05, 0.3}, {2.0, 0.3});
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(tri.classifySegment(cut.front().first, cut.front().second), SegmentPlacement::kInside);
  EXPECT_NEAR(cut.front().second.x(), 0.1 + 0.9 * (0.4 / 0.7), 1e-12);
}

// containsConvex against the Boolean operations (W ⊂ S exactly when W − S is empty), on
// convex polygons with vertices on a coarse grid, so that many of them share edges,
// vertices and collinear pieces with a set that has a hole and a concave notch.
TEST(PolygonSet, ContainsConvexMatchesDifference) {
  const PolygonSet set =
      PolygonSet(Polygon({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {1, 2}, {1, 4}, {0, 4}}))
          .difference(PolygonSet(Box(Vec2(2.5, 0.5), Vec2(3.5, 1.5))))
          .unionWith(PolygonSet(Polygon::regular(Vec2(6, 2), 1.0, 5)));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(-2, 28), step(0, 4);
  std::vector<Polygon> polygons;
  while (polygons.size() < 400) {
    // The hull of 3 to 5 grid points (quarter units) within one unit of a base point,
    // when it has positive area.
    std::vector<Vec2> pts;
    const int k = 3 + static_cast<int>(polygons.size() % 3);
    const Vec2 base(0.25 * grid(rng), 0.25 * grid(rng));
    for (int i = 0; i < k; ++i) pts.push_back(base + 0.25 * Vec2(step(rng), step(rng)));
    std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::vector<Vec2> hull;
    for (int pass = 0; pass < 2; ++pass) {
      const std::size_t floor = hull.size();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec2& q = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
        while (hull.size() >= floor + 2 &&
               cross2(hull.back() - hull[hull.size() - 2], q - hull[hull.size() - 2]) <= 0.0)
          hull.pop_back();
        hull.push_back(q);
      }
      hull.pop_back();
    }
    if (hull.size() < 3) continue;
    polygons.emplace_back(hull);
  }
  // Rectangles along the set's own edges and around its hole, touching from inside.
  polygons.push_back(Polygon::rectangle(Box(Vec2(0, 0), Vec2(1, 4))));
  polygons.push_back(Polygon::rectangle(Box(Vec2(2, 1.5), Vec2(4, 4))));
  polygons.push_back(Polygon::rectangle(Box(Vec2(2, 0), Vec2(4, 0.5))));
  polygons.push_back(Polygon::rectangle(Box(Vec2(2.5, 0.5), Vec2(3.5, 1.5))));
  std::vector<const Polygon*> ptrs;
  for (const Polygon& w : polygons) ptrs.push_back(&w);
  const std::vector<char> got = set.containsConvex(ptrs);
  int inside = 0;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const bool want = PolygonSet(polygons[i]).difference(set).empty();
    inside += want;
    EXPECT_EQ(got[i] != 0, want) << "polygon " << i << " starting at " << format(polygons[i].vertex(0));
  }
  EXPECT_GT(inside, 20);  // both answers are exercised
  EXPECT_LT(inside, 380);
  EXPECT_EQ(set.containsConvex({ptrs.data() + polygons.size() - 4, 4}),
            (std::vector<char>{1, 1, 1, 0}));
  // containsSet on unions of two of them (not convex, some with pieces apart), and on the
  // set's own pieces, against the difference.
  int contained = 0;
  for (std::size_t i = 0; i + 1 < polygons.size(); i += 2) {
    const PolygonSet u = PolygonSet(polygons[i]).unionWith(PolygonSet(polygons[i + 1]));
    const bool want = u.difference(set).empty();
    contained += want;
    EXPECT_EQ(set.containsSet(u), want) << "union " << i;
    EXPECT_EQ(u.containsSet(set), set.difference(u).empty()) << "union " << i;
  }
  EXPECT_GT(contained, 5);
  EXPECT_TRUE(set.containsSet(set));
  EXPECT_TRUE(set.containsSet(PolygonSet()));
  EXPECT_FALSE(PolygonSet().containsSet(set));
  const Polygon notch({{0, 0}, {2, 0}, {1, 0.5}, {2, 1}, {0, 1}});
  const Polygon* bad = &notch;
  EXPECT_THROW(set.containsConvex({&bad, 1}), InputError);
}

// containsConvex decides a polygon that no boundary edge meets by one interior point:
// alone, by the parity of the edges right of it; in a large batch, by one batched point
// location. Both against each other and against the difference, on an annulus of two
// 300-gons (600 edges) with small triangles everywhere, some across its boundary.
TEST(PolygonSet, ContainsConvexByParityMatchesTheBatchedLocation) {
  const PolygonSet ring = PolygonSet(Polygon::regular(Vec2(0.1, 0.2), 1.0, 300))
                              .difference(PolygonSet(Polygon::regular(Vec2(0.1, 0.2), 0.6, 300)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> at(-1.2, 1.4), size(0.002, 0.05);
  std::vector<Polygon> tris;
  for (int i = 0; i < 1200; ++i) {
    const Vec2 c(at(rng), at(rng));
    const double r = size(rng);
    tris.push_back(Polygon({c, c + Vec2(r, 0.1 * r), c + Vec2(0.3 * r, r)}));
  }
  std::vector<const Polygon*> ptrs;
  for (const Polygon& t : tris) ptrs.push_back(&t);
  const std::vector<char> batched = ring.containsConvex(ptrs);
  int inside = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const std::vector<char> alone = ring.containsConvex({ptrs.data() + i, 1});
    EXPECT_EQ(alone.front(), batched[i]) << "triangle " << i;
    inside += batched[i];
    if (i % 12 == 0) {
      EXPECT_EQ(batched[i] != 0, PolygonSet(tris[i]).difference(ring).empty()) << "triangle " << i;
    }
  }
  EXPECT_GT(inside, 200);  // both answers are exercised
  EXPECT_LT(inside, 1000);
}

TEST(PolygonSet, RoundedToDoublesListsTheSameRings) {
  // Vertices constructed as intersections of slanted edges (not doubles).
  const PolygonSet a = PolygonSet(Polygon::regular(Vec2(0.0, 0.0), 1.0, 7))
                           .difference(PolygonSet(Polygon::regular(Vec2(0.3, 0.1), 0.4, 5)))
                           .unionWith(PolygonSet(Polygon::regular(Vec2(1.1, 0.3), 0.5, 9)));
  const PolygonSet r = a.roundedToDoubles();
  const auto rings = [](const PolygonSet& s) {
    std::vector<std::vector<Vec2>> out;
    for (const PolygonWithHoles& p : s.polygons()) {
      out.push_back(p.outer().vertices());
      for (const Polygon& h : p.holes()) out.push_back(h.vertices());
    }
    std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return lexLess(x.front(), y.front()); });
    return out;
  };
  EXPECT_EQ(rings(r), rings(a));  // the set the plan lists is the set that is used
  EXPECT_EQ(r.roundedToDoubles().polygons().size(), r.polygons().size());
  EXPECT_NEAR(r.area(), a.area(), 1e-14);
  EXPECT_LT(r.difference(a).area() + a.difference(r).area(), 1e-14);
  EXPECT_TRUE(PolygonSet().roundedToDoubles().empty());
}

TEST(PolygonWithHoles, AreaContainmentAndValidation) {
  const Polygon outer = Polygon::rectangle(Box({0, 0}, {4, 4}));
  const Polygon hole = Polygon::rectangle(Box({1, 1}, {2, 2}));
  const PolygonWithHoles p(outer, {hole});
  EXPECT_DOUBLE_EQ(p.area(), 15.0);
  EXPECT_EQ(p.locate({1.5, 1.5}), Containment::kOutside);
  EXPECT_EQ(p.locate({1, 1.5}), Containment::kBoundary);
  EXPECT_EQ(p.locate({3, 3}), Containment::kInside);
  EXPECT_DOUBLE_EQ(PolygonSet(p).area(), 15.0);
  EXPECT_THAT(
      [&] {
        (void)PolygonWithHoles(outer, {Polygon::rectangle(Box({3, 3}, {5, 5}))});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("hole 0 is not inside")));
  EXPECT_THAT(
      [&] {
        (void)PolygonWithHoles(outer, {hole, Polygon::rectangle(Box({1.5, 1.5}, {3, 3}))});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("hole 1")));
}

// containsSet's early answer (a vertex strictly outside) decides each vertex by exact edge
// parity; vertices on the container's boundary — on a horizontal edge, at a local top or
// bottom vertex, at a container vertex — must not count as outside. The oracle is the
// difference.
TEST(PolygonSet, ContainsSetWithVerticesOnTheBoundary) {
  const PolygonSet box(Polygon::rectangle(Box(Vec2(0, 0), Vec2(4, 4))));
  const PolygonSet diamond(Polygon({{2, 0}, {4, 2}, {2, 4}, {0, 2}}));
  const std::vector<Polygon> inner{
      Polygon({{1, 1}, {3, 1}, {2, 4}}),             // apex on the top edge
      Polygon({{1, 0}, {3, 0}, {2, 3}}),             // base on the bottom edge
      Polygon({{0, 0}, {2, 1}, {1, 2}}),             // a vertex at the box's corner
      Polygon({{0, 4}, {1, 3}, {4, 4}}),             // two vertices on the top edge's ends
      Polygon({{1, 1}, {3, 1}, {2, 4.000001}}),      // apex just above
      Polygon({{2, 0}, {3, 1}, {2, 2}, {1, 1}}),     // the diamond's bottom vertex
      Polygon({{1.9, 0.1}, {2, -1e-9}, {2.1, 0.1}}),  // just below the diamond's bottom
  };
  for (const PolygonSet& outer : {box, diamond})
    for (std::size_t i = 0; i < inner.size(); ++i) {
      const PolygonSet p(inner[i]);
      EXPECT_EQ(outer.containsSet(p), p.difference(outer).empty()) << "polygon " << i;
    }
  EXPECT_TRUE(box.containsSet(PolygonSet(inner[0])));
  EXPECT_FALSE(box.containsSet(PolygonSet(inner[4])));
  EXPECT_TRUE(diamond.containsSet(PolygonSet(inner[5])));
  EXPECT_FALSE(diamond.containsSet(PolygonSet(inner[6])));
}

// enclosingBox: the vertices' interval enclosures contain the exact box, a few ulps at most
// beyond the rounded one; for vertices that are doubles it is the bounding box itself.
TEST(PolygonSet, EnclosingBoxContainsTheExactBox) {
  const PolygonSet square(Polygon::rectangle(Box(Vec2(0.1, 0.2), Vec2(1.3, 1.7))));
  EXPECT_EQ(square.enclosingBox().lo(), square.boundingBox().lo());
  EXPECT_EQ(square.enclosingBox().hi(), square.boundingBox().hi());
  // Rotated squares: the union's extreme vertices include constructed intersections.
  PolygonSet u;
  for (int k = 0; k < 5; ++k) {
    const double a = 0.3 * k + 0.1;
    std::vector<Vec2> ring;
    for (int j = 0; j < 4; ++j)
      ring.emplace_back(std::cos(a + j * std::numbers::pi / 2) + 0.01 * k, std::sin(a + j * std::numbers::pi / 2));
    u = u.unionWith(PolygonSet(Polygon(ring)));
  }
  const PolygonSet cut = u.intersection(PolygonSet(Polygon({{-2, -0.3}, {2, -0.7}, {2, 2}, {-2, 2}})));
  for (const PolygonSet& s : {u, cut}) {
    const Box e = s.enclosingBox(), b = s.boundingBox();
    EXPECT_LE(e.lo().x(), b.lo().x());
    EXPECT_LE(e.lo().y(), b.lo().y());
    EXPECT_GE(e.hi().x(), b.hi().x());
    EXPECT_GE(e.hi().y(), b.hi().y());
    EXPECT_LE((e.lo() - b.lo()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((e.hi() - b.hi()).cwiseAbs().maxCoeff(), 1e-14);
  }
  EXPECT_THROW(PolygonSet().enclosingBox(), InputError);
}

}  // namespace
}  // namespace viscon
