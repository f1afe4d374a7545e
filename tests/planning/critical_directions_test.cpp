#include "viscon/planning/critical_directions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "viscon/common/error.h"
#include "viscon/planning/contact_modes.h"
#include "viscon/planning/random_scene.h"

namespace viscon {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTheta = 10.0 * kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 rotate(const Vec2& v, double angle) {
  return Eigen::Rotation2Dd(angle) * v;
}

Vec2 unit(double angle) {
  return Vec2(std::cos(angle), std::sin(angle));
}

// The defining equations of DESIGN §6's events, written as cross products of unit vectors
// (independently of the angle arithmetic of the implementation).
struct Equations {
  std::vector<BoundaryEdge> edges;
  std::vector<Segment> goals;
  std::vector<std::pair<Vec2, Vec2>> pairs;  // vertex pairs whose events count
  double theta = 0.0;
  double phi = 0.0;

  // The smallest residual, over all equations, at the commanded direction of angle a.
  double residual(double a) const {
    double best = kInf;
    const auto parallel = [&](const Vec2& d, const Vec2& u) {
      best = std::min(best, std::abs(cross2(d, u.normalized())));
    };
    for (const double sigma : {1.0, -1.0}) {
      const Vec2 d = rotate(unit(a), sigma * theta);  // a cone boundary
      for (const BoundaryEdge& e : edges) {
        parallel(d, e.tangent);  // contact / leave threshold
        if (e.kind != BoundaryEdge::kObstacle) continue;
        for (const double tau : {1.0, -1.0}) {  // d = R(±φ)(−n), same sense
          const Vec2 f = rotate(-e.normal, tau * phi);
          if (d.dot(f) > 0) parallel(d, f);
        }
      }
      for (const Segment& g : goals) parallel(d, g.b - g.a);
      for (const auto& [p, q] : pairs) parallel(d, q - p);
    }
    return best;
  }
};

std::vector<Vec2> allVertices(const std::vector<BoundaryEdge>& edges,
                              const std::vector<Segment>& goals) {
  std::vector<Vec2> v;
  for (const BoundaryEdge& e : edges) v.insert(v.end(), {e.a, e.b});
  for (const Segment& g : goals) v.insert(v.end(), {g.a, g.b});
  return v;
}

// Every distinct pair of vertices at most r apart (brute force).
std::vector<std::pair<Vec2, Vec2>> pairsWithin(const std::vector<Vec2>& v, double r) {
  std::vector<std::pair<Vec2, Vec2>> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      if (v[i] != v[j] && (v[j] - v[i]).norm() <= r) out.emplace_back(v[i], v[j]);
  return out;
}

void expectSortedInRange(const std::vector<double>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_GT(a[i], -kPi);
    EXPECT_LE(a[i], kPi);
    if (i > 0) {
      EXPECT_LT(a[i - 1], a[i]);
    }
  }
}

// Is some returned angle within tol of `angle` (circularly)?
bool containsAngle(const std::vector<double>& sorted, double angle, double tol) {
  for (const double shift : {0.0, 2 * kPi, -2 * kPi}) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), angle + shift - tol);
    if (it != sorted.end() && *it <= angle + shift + tol) return true;
  }
  return false;
}

bool sameModes(const EdgeModes& a, const EdgeModes& b) {
  return a.contact == b.contact && a.can_stick == b.can_stick &&
         a.slides_forward == b.slides_forward && a.slides_backward == b.slides_backward &&
         a.can_leave == b.can_leave;
}

std::vector<BoundaryEdge> randomEdges(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> angle(-kPi, kPi), coord(-5, 5);
  std::vector<BoundaryEdge> edges;
  for (int i = 0; i < count; ++i) {
    BoundaryEdge e;
    e.a = Vec2(coord(rng), coord(rng));
    e.tangent = unit(angle(rng));
    e.b = e.a + e.tangent;
    e.normal = rotateCcw90(e.tangent);
    edges.push_back(e);
  }
  return edges;
}

TEST(CriticalDirections, EveryAngleSolvesADefiningEquation) {
  const RandomScene scene = generateScene(60, 5);
  const std::vector<BoundaryEdge>& edges = scene.cspace.boundaryEdges();
  for (const double mu : {0.0, 0.3}) {
    const std::vector<double> angles = criticalDirections(edges, scene.goal.segments, kTheta, mu);
    expectSortedInRange(angles);
    Equations eq{edges, scene.goal.segments,
                 pairsWithin(allVertices(edges, scene.goal.segments), kInf), kTheta, std::atan(mu)};
    for (const double a : angles) EXPECT_LE(eq.residual(a), 1e-12) << "angle " << a;
    // And conversely: each vertex pair's four directions are all there.
    for (const auto& [p, q] : eq.pairs) {
      const double d = std::atan2(q.y() - p.y(), q.x() - p.x());
      for (const double a : {d - kTheta, d + kTheta, d - kTheta + kPi, d + kTheta + kPi})
        EXPECT_TRUE(containsAngle(angles, wrapAngle(a), 2e-12));
    }
  }
}

TEST(CriticalDirections, SquareObstacleByHand) {
  // Bounds [0,4]² with the obstacle [1,3]²; the goal is the obstacle's top edge.
  const CSpace cs(Box({0, 0}, {4, 4}), {Polygon::rectangle(Box({1, 1}, {3, 3}))}, std::nullopt);
  ASSERT_EQ(cs.boundaryEdges().size(), 8u);
  const std::vector<Segment> goal{{Vec2(1, 3), Vec2(3, 3)}};
  const double mu = 0.3, phi = std::atan(mu);
  CriticalDirectionOptions edges_only;
  edges_only.vertex_pairs = false;
  // Every edge is axis-aligned. Parallel events: v* at kπ/2 ± θ, 8 angles. Friction events:
  // −n at kπ/2, so v* at kπ/2 ± φ ± θ: with μ = 0 these are the same 8 angles, with μ > 0
  // 16 new ones (φ ± θ = 26.7°, 6.7° are not ±θ).
  EXPECT_EQ(criticalDirections(cs.boundaryEdges(), goal, kTheta, 0.0, edges_only).size(), 8u);
  EXPECT_EQ(criticalDirections(cs.boundaryEdges(), goal, kTheta, mu, edges_only).size(), 24u);
  // Lines through two of the 8 corners run in 8 directions mod π: 0, π/2, ±π/4 (sides and
  // diagonals), ±atan(1/3) and ±atan 3 (a bounds corner to a square corner that is not on
  // its diagonal). Each gives 4 commanded directions (δ ± θ + kπ): 32 in all, a superset
  // of the 8 parallel events; no two coincide since no two line directions are 2θ = 20°
  // apart (mod π). With μ > 0 the 16 friction events come on top: 48.
  const double s = std::atan(1.0 / 3.0), t = std::atan(3.0);
  std::vector<double> expected;
  for (const double delta : {0.0, kPi / 2, kPi / 4, -kPi / 4, s, -s, t, -t})
    for (const double sigma : {kTheta, -kTheta})
      for (const double k : {0.0, kPi}) expected.push_back(wrapAngle(delta - sigma + k));
  std::sort(expected.begin(), expected.end());
  const std::vector<double> frictionless =
      criticalDirections(cs.boundaryEdges(), goal, kTheta, 0.0);
  ASSERT_EQ(frictionless.size(), 32u);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(frictionless[i], expected[i], 1e-12) << i;

  for (const double gamma : {0.0, kPi / 2, kPi, -kPi / 2})
    for (const double sigma : {kTheta, -kTheta})
      for (const double f : {phi, -phi}) expected.push_back(wrapAngle(gamma + f - sigma));
  std::sort(expected.begin(), expected.end());
  const std::vector<double> with_friction =
      criticalDirections(cs.boundaryEdges(), goal, kTheta, mu);
  ASSERT_EQ(with_friction.size(), 48u);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(with_friction[i], expected[i], 1e-12) << i;
}

TEST(CriticalDirections, FrictionAddsTwoEventsPerObstacleEdge) {
  std::mt19937 rng(17);
  std::vector<BoundaryEdge> edges = randomEdges(rng, 30);
  for (int i = 0; i < 5; ++i) edges[i].kind = BoundaryEdge::kBounds;  // no friction events
  CriticalDirectionOptions o;
  o.vertex_pairs = false;
  // Generic directions: 4 parallel events per edge; friction events 2 (μ = 0: ±θ) or 4
  // (μ > 0: ±φ ± θ) per obstacle edge.
  EXPECT_EQ(criticalDirections(edges, {}, kTheta, 0.0, o).size(), 30u * 4 + 25 * 2);
  EXPECT_EQ(criticalDirections(edges, {}, kTheta, 0.5, o).size(), 30u * 4 + 25 * 4);
  // θ = 0: the cone is one direction: ±t (2) and, per obstacle edge, −n (μ = 0) or
  // R(±φ)(−n) (μ > 0).
  EXPECT_EQ(criticalDirections(edges, {}, 0.0, 0.0, o).size(), 30u * 2 + 25 * 1);
  EXPECT_EQ(criticalDirections(edges, {}, 0.0, 0.5, o).size(), 30u * 2 + 25 * 2);
}

// The independent check: contact modes (contact_modes.h) are constant between consecutive
// critical directions, and each critical direction changes the modes of some edge.
TEST(CriticalDirections, ContactModesConstantBetweenCriticalDirections) {
  std::mt19937 rng(23);
  for (const double mu : {0.0, 0.3, 2.0}) {
    const std::vector<BoundaryEdge> edges = randomEdges(rng, 25);
    CriticalDirectionOptions o;
    o.vertex_pairs = false;
    const std::vector<double> angles = criticalDirections(edges, {}, kTheta, mu, o);
    ASSERT_GT(angles.size(), 2u);
    MotionModel motion;
    motion.cone_half_angle = kTheta;
    motion.friction = mu;
    const auto modesAt = [&](double a) {
      motion.velocity = unit(a);
      std::vector<EdgeModes> m;
      for (const BoundaryEdge& e : edges) m.push_back(edgeModes(e, motion));
      return m;
    };
    const auto same = [&](const std::vector<EdgeModes>& x, const std::vector<EdgeModes>& y) {
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!sameModes(x[i], y[i])) return false;
      return true;
    };
    int changes = 0;
    for (std::size_t i = 0; i < angles.size(); ++i) {
      const double lo = angles[i];
      const double hi = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * kPi;
      ASSERT_GT(hi - lo, 1e-8) << "intervals this short would need finer sampling";
      const std::vector<EdgeModes> first = modesAt(lo + 0.5 / 7 * (hi - lo));
      for (int k = 1; k < 7; ++k)
        EXPECT_TRUE(same(first, modesAt(lo + (k + 0.5) / 7 * (hi - lo))))
            << "mu " << mu << ", interval " << i << " (" << lo << ", " << hi << ")";
      // Minimality: just before and just after the angle, some edge's modes differ.
      const double prev = i > 0 ? angles[i - 1] : angles.back() - 2 * kPi;
      const double h = 1e-7;
      if (lo - prev > 2 * h && hi - lo > 2 * h) {
        EXPECT_FALSE(same(modesAt(lo - h), modesAt(lo + h))) << "mu " << mu << ", angle " << lo;
        ++changes;
      }
    }
    EXPECT_EQ(changes, static_cast<int>(angles.size()));
  }
}

TEST(CriticalDirections, PairDistanceLimitMatchesBruteForce) {
  const RandomScene scene = generateScene(120, 8);
  const std::vector<BoundaryEdge>& edges = scene.cspace.boundaryEdges();
  const std::vector<Segment>& goals = scene.goal.segments;
  const double r = 1.2;  // scene cells
  CriticalDirectionOptions o;
  o.max_pair_distance = r;
  const std::vector<double> angles = criticalDirections(edges, goals, kTheta, 0.3, o);
  expectSortedInRange(angles);
  Equations eq{edges, goals, pairsWithin(allVertices(edges, goals), r), kTheta, std::atan(0.3)};
  ASSERT_GT(eq.pairs.size(), 100u);
  for (const double a : angles) EXPECT_LE(eq.residual(a), 1e-12);
  for (const auto& [p, q] : eq.pairs) {
    const double d = std::atan2(q.y() - p.y(), q.x() - p.x());
    for (const double a : {d - kTheta, d + kTheta, d - kTheta + kPi, d + kTheta + kPi})
      EXPECT_TRUE(containsAngle(angles, wrapAngle(a), 2e-12));
  }
  // Fewer pairs than all of them, more than none.
  o.max_pair_distance = kInf;
  EXPECT_LT(angles.size(), criticalDirections(edges, goals, kTheta, 0.3, o).size());
  o.vertex_pairs = false;
  EXPECT_GT(angles.size(), criticalDirections(edges, goals, kTheta, 0.3, o).size());
}

TEST(CriticalDirections, PairCountLimitKeepsTheClosestPairs) {
  const RandomScene scene = generateScene(80, 9);
  const std::vector<BoundaryEdge>& edges = scene.cspace.boundaryEdges();
  std::vector<std::pair<Vec2, Vec2>> pairs = pairsWithin(allVertices(edges, {}), kInf);
  // Brute force: the 40 closest distinct pairs (distances are distinct in a random scene).
  std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) {
    return (x.second - x.first).squaredNorm() < (y.second - y.first).squaredNorm();
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const auto& x, const auto& y) {
                            return (x.first == y.first && x.second == y.second) ||
                                   (x.first == y.second && x.second == y.first);
                          }),
              pairs.end());
  pairs.resize(40);
  for (const double r : {kInf, 2.0}) {
    CriticalDirectionOptions o;
    o.max_pairs = 40;
    o.max_pair_distance = r;
    const std::vector<double> angles = criticalDirections(edges, {}, kTheta, 0.3, o);
    Equations eq{edges, {}, pairs, kTheta, std::atan(0.3)};
    for (const double a : angles) EXPECT_LE(eq.residual(a), 1e-12);
    for (const auto& [p, q] : pairs) {
      const double d = std::atan2(q.y() - p.y(), q.x() - p.x());
      for (const double a : {d - kTheta, d + kTheta, d - kTheta + kPi, d + kTheta + kPi})
        EXPECT_TRUE(containsAngle(angles, wrapAngle(a), 2e-12));
    }
  }
}

TEST(CriticalDirections, WrapAngle) {
  EXPECT_EQ(wrapAngle(-kPi), kPi);
  EXPECT_EQ(wrapAngle(0.5), 0.5);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(-0.5 - 4 * kPi), -0.5, 1e-14);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-14);
  }
}

TEST(CriticalDirections, RejectsBadInput) {
  const std::vector<BoundaryEdge> edges(1);
  EXPECT_THROW(criticalDirections(edges, {}, kPi / 2, 0.0), InputError);
  EXPECT_THROW(criticalDirections(edges, {}, -0.1, 0.0), InputError);
  EXPECT_THROW(criticalDirections(edges, {}, kTheta, -1.0), InputError);
  EXPECT_THROW(criticalDirections(edges, {}, kTheta, NAN), InputError);
  const std::vector<Segment> degenerate{{Vec2(1, 1), Vec2(1, 1)}};
  EXPECT_THROW(criticalDirections(edges, degenerate, kTheta, 0.0), InputError);
  CriticalDirectionOptions o;
  o.max_pair_distance = 0.0;
  std::string why;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("max_pair_distance"), std::string::npos);
  EXPECT_THROW(criticalDirections(edges, {}, kTheta, 0.0, o), InputError);
  o = {};
  o.merge_tolerance = 1.0;
  EXPECT_THROW(criticalDirections(edges, {}, kTheta, 0.0, o), InputError);
}

}  // namespace
}  // namespace viscon
