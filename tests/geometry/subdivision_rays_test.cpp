// Rays added to a Subdivision by insertion (the filtered mode) against the same rays added
// by a new exact sweep (the reference mode): the whole cell structure must agree — every
// vertex's rounded point, every edge's end points, labels and region sides, every face's
// boundary points and regions — in general position (where insertion is used) and in the
// degenerate cases where it must give up and sweep (a ray through a vertex, a ray along an
// edge, a component that no ray reaches).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "viscon/common/random.h"
#include "viscon/geometry/subdivision.h"

namespace viscon {
namespace {

using Key = std::tuple<double, double>;
Key key(const Vec2& p) { return {p.x(), p.y()}; }

// The subdivision described without its cell numbering.
struct Signature {
  std::vector<Key> vertices;
  std::vector<std::tuple<Key, Key, std::vector<int>, std::vector<int>>> edges;
  std::vector<std::tuple<std::vector<Key>, std::uint32_t, bool>> faces;
  bool operator==(const Signature&) const = default;
};

Signature signatureOf(const Subdivision& s) {
  Signature out;
  for (std::size_t v = 0; v < s.vertexCount(); ++v) out.vertices.push_back(key(s.point(v)));
  for (std::size_t e = 0; e < s.edgeCount(); ++e) {
    std::size_t h = 2 * e;
    // Canonical direction: from the lexicographically smaller end.
    if (key(s.point(s.target(h))) < key(s.point(s.source(h)))) h = 2 * e + 1;
    std::vector<int> sides;
    for (std::size_t r = 0; r < s.regionCount(); ++r)
      sides.push_back(h == 2 * e ? s.regionSide(e, r) : -s.regionSide(e, r));
    // An edge shorter than rounding (both ends round to one point) has no canonical
    // direction: its sides are listed in the larger of their two orders.
    if (key(s.point(s.target(h))) == key(s.point(s.source(h)))) {
      std::vector<int> flipped;
      for (const int x : sides) flipped.push_back(-x);
      sides = std::max(sides, flipped);
    }
    const auto l = s.labels(e);
    out.edges.emplace_back(key(s.point(s.source(h))), key(s.point(s.target(h))),
                           std::vector<int>(l.begin(), l.end()), sides);
  }
  for (std::size_t f = 0; f < s.faceCount(); ++f) {
    std::vector<Key> ring;
    for (const std::uint32_t h : s.faceHalfedges(f)) ring.push_back(key(s.point(s.source(h))));
    std::sort(ring.begin(), ring.end());
    std::uint32_t regions = 0;
    for (std::size_t r = 0; r < s.regionCount(); ++r)
      regions |= static_cast<std::uint32_t>(s.faceInRegion(f, r)) << r;
    out.faces.emplace_back(ring, regions, s.faceUnbounded(f));
  }
  std::sort(out.vertices.begin(), out.vertices.end());
  std::sort(out.edges.begin(), out.edges.end());
  std::sort(out.faces.begin(), out.faces.end());
  return out;
}

// Every vertex of `s` in free space (region 0) casts a ray along each direction, to just
// past the bounds [-1, 1]² (as the backprojection's rays end just past what stops them).
std::vector<VertexRay> raysFrom(const Subdivision& s, const std::vector<Vec2>& directions) {
  std::vector<VertexRay> rays;
  for (std::size_t v = 0; v < s.vertexCount(); ++v) {
    if (!s.vertexInRegion(v, 0)) continue;
    for (std::size_t k = 0; k < directions.size(); ++k) {
      bool along = false;
      for (const std::uint32_t h : s.outgoing(v))
        along = along || (s.side(h, directions[k]) == 0 && s.along(h, directions[k]) > 0);
      if (along) continue;
      const Vec2 p = s.point(v), d = directions[k];
      double exit = 10.0;
      for (int i = 0; i < 2; ++i)
        if (d[i] != 0.0) exit = std::min(exit, ((d[i] > 0.0 ? 1.0 : -1.0) - p[i]) / d[i]);
      rays.push_back({v, d, exit + 1e-9, 10 + static_cast<int>(k)});
    }
  }
  return rays;
}

// The rays added in both modes; returns whether the filtered one inserted them.
bool expectSameCells(const std::vector<PolygonSet>& regions,
                     const std::vector<LabeledSegment>& segments,
                     const std::vector<Vec2>& directions, const std::string& name) {
  SCOPED_TRACE(name);
  const Subdivision fast(regions, segments, SubdivisionMode::kFiltered);
  const Subdivision slow(regions, segments, SubdivisionMode::kReference);
  const Subdivision fast2 = fast.withRays(raysFrom(fast, directions));
  const Subdivision slow2 = slow.withRays(raysFrom(slow, directions));
  EXPECT_FALSE(slow2.raysInserted());
  EXPECT_EQ(fast2.vertexCount(), slow2.vertexCount());
  EXPECT_EQ(fast2.edgeCount(), slow2.edgeCount());
  EXPECT_EQ(fast2.faceCount(), slow2.faceCount());
  EXPECT_TRUE(signatureOf(fast2) == signatureOf(slow2));
  // Exact geometry of the inserted vertices: the union of the free faces is the free region.
  std::vector<char> free(fast2.faceCount(), 0);
  for (std::size_t f = 0; f < fast2.faceCount(); ++f)
    free[f] = fast2.faceInRegion(f, 0) && !fast2.faceUnbounded(f);
  const PolygonSet merged = fast2.unionOfFaces(free);
  EXPECT_LE(merged.difference(regions[0]).area() + regions[0].difference(merged).area(), 1e-20);
  return fast2.raysInserted();
}

Vec2 direction(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return Vec2(std::cos(a), std::sin(a));
}

// Squares at random places (some overlapping) cut out of the bounds.
PolygonSet freeSpace(std::uint64_t seed, int count) {
  SplitMix64 rng(seed);
  std::vector<Polygon> squares;
  for (int i = 0; i < count; ++i) {
    const double x = -0.9 + 1.6 * rng.uniform(), y = -0.9 + 1.6 * rng.uniform();
    const double w = 0.05 + 0.15 * rng.uniform();
    squares.push_back(Polygon({{x, y}, {x + w, y}, {x + w, y + 0.7 * w}, {x, y + 0.7 * w}}));
  }
  return PolygonSet(Box(Vec2(-1.0, -1.0), Vec2(1.0, 1.0))).difference(PolygonSet::unionOf(squares));
}

TEST(SubdivisionRays, InsertionMatchesTheSweepInGeneralPosition) {
  int inserted = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::vector<PolygonSet> regions{freeSpace(seed, 4 + static_cast<int>(seed))};
    const double a = -90.0 + 7.0 * static_cast<double>(seed);
    // A labelled segment in free space crossed by rays, as a goal or watched segment is.
    const std::vector<LabeledSegment> segments{{Segment{Vec2(-0.95, 0.93), Vec2(0.9, 0.97)}, 1}};
    inserted += expectSameCells(regions, segments, {direction(a - 9.0), direction(a + 9.0)},
                                "seed " + std::to_string(seed));
  }
  EXPECT_GE(inserted, 8);  // the comparison is of the insertion, not of two sweeps
}

TEST(SubdivisionRays, DegenerateRaysFallBackToTheSweep) {
  const PolygonSet box(Box(Vec2(-1.0, -1.0), Vec2(1.0, 1.0)));
  // Two squares on one diagonal: the ray along (1, 1) from a corner of the lower one passes
  // exactly through a corner of the upper one.
  const PolygonSet diagonal = box.difference(PolygonSet::unionOf(std::vector<Polygon>{
      Polygon({{-0.5, -0.5}, {-0.25, -0.5}, {-0.25, -0.25}, {-0.5, -0.25}}),
      Polygon({{0.0, 0.0}, {0.25, 0.0}, {0.25, 0.25}, {0.0, 0.25}})}));
  EXPECT_FALSE(expectSameCells({diagonal}, {}, {Vec2(1.0, 1.0), direction(100.0)}, "through a vertex"));
  // A vertical ray from the lower square's corner runs along the upper one's edge.
  const PolygonSet stacked = box.difference(PolygonSet::unionOf(std::vector<Polygon>{
      Polygon({{-0.5, -0.5}, {0.0, -0.5}, {0.0, -0.25}, {-0.5, -0.25}}),
      Polygon({{-0.5, 0.0}, {0.0, 0.0}, {0.0, 0.25}, {-0.5, 0.25}})}));
  EXPECT_FALSE(expectSameCells({stacked}, {}, {direction(90.0), direction(60.0)}, "along an edge"));
  // A region inside an obstacle casts no rays into free space: a component no ray joins.
  const PolygonSet hole = box.difference(PolygonSet(Box(Vec2(-0.5, -0.5), Vec2(0.5, 0.5))));
  const PolygonSet inside(Box(Vec2(-0.2, -0.2), Vec2(0.2, 0.2)));
  EXPECT_FALSE(expectSameCells({hole, inside}, {}, {direction(80.0), direction(100.0)}, "a lone component"));
}

// Rays that pass a unit of the last place beside vertices, and crossings a few units apart
// along one ray: the interval filter cannot decide them, exact arithmetic on the end points
// does, and the insertion must still agree with the sweep everywhere.
TEST(SubdivisionRays, NearlyDegenerateRaysAreDecidedExactly) {
  const PolygonSet box(Box(Vec2(-1.0, -1.0), Vec2(1.0, 1.0)));
  // cos 45° and sin 45° differ by one unit in the last place: the ray from (−0.25, −0.25)
  // passes beside the upper square's corner (0, 0), not through it.
  const PolygonSet diagonal = box.difference(PolygonSet::unionOf(std::vector<Polygon>{
      Polygon({{-0.5, -0.5}, {-0.25, -0.5}, {-0.25, -0.25}, {-0.5, -0.25}}),
      Polygon({{0.0, 0.0}, {0.25, 0.0}, {0.25, 0.25}, {0.0, 0.25}})}));
  EXPECT_TRUE(expectSameCells({diagonal}, {}, {direction(45.0), direction(100.0)}, "beside a vertex"));
  // A segment through a corner to within rounding (as a visual surface through a feature
  // at an obstacle's corner is): its crossings with the two edges there are units of the
  // last place apart along every ray that meets them.
  const Vec2 c(0.1, 0.3), far(-0.9, 0.9);
  const Vec2 u = (c - far).normalized();
  const std::vector<LabeledSegment> through{{Segment{far, c + 0.6 * u}, 1}};
  const PolygonSet corner = box.difference(PolygonSet(Box(Vec2(0.1, -0.6), Vec2(0.7, 0.3))));
  int inserted = 0;
  for (const double a : {-80.0, -60.0, -45.0, -30.0, 200.0, 225.0})
    inserted += expectSameCells({corner}, through, {direction(a), direction(a + 7.0)},
                                "through a corner, rays at " + std::to_string(a));
  EXPECT_GE(inserted, 5);
}

}  // namespace
}  // namespace viscon
