#include "viscon/planning/random_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/polygon_set.h"

namespace viscon {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMinVertices = 3;
constexpr int kMaxVertices = 8;
// Gap kept between an obstacle's circumcircle and the side of its cell (fraction of a cell).
constexpr double kCellMargin = 0.05;
// Goal end points sit at multiples of 2^-kGoalBits of their edge.
constexpr int kGoalBits = 10;

// Uniform draws built on the (standardised) mt19937_64 output only, so a seed gives the same
// scene with any standard library.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform integer in [0, n), n ≥ 1 (modulo bias below n / 2^64).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

// Vertex counts in [kMinVertices, kMaxVertices] that sum to exactly `edges`.
std::vector<int> vertexCounts(std::size_t edges, Draw& draw) {
  std::vector<int> counts;
  std::size_t left = edges;
  while (left > 0) {
    int k = 0;
    if (left <= static_cast<std::size_t>(kMaxVertices)) {
      k = static_cast<int>(left);
    } else {
      // Leave at least kMinVertices for the polygons still to come.
      const std::size_t hi = std::min<std::size_t>(kMaxVertices, left - kMinVertices);
      k = kMinVertices + static_cast<int>(draw.below(hi - kMinVertices + 1));
    }
    counts.push_back(k);
    left -= static_cast<std::size_t>(k);
  }
  return counts;
}

// Rounds to the scene's dyadic grid (quantum a power of two, so x / quantum is exact).
struct Snap {
  double quantum;
  double operator()(double x) const { return std::round(x / quantum) * quantum; }
  Vec2 operator()(const Vec2& p) const { return Vec2((*this)(p.x()), (*this)(p.y())); }
};

// Angles of a jittered star: increasing, each gap in [0.4, 1.6] · 2π/k.
std::vector<double> starAngles(int k, Draw& draw) {
  const double phase = draw.uniform(0.0, kTwoPi);
  std::vector<double> a(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) a[i] = phase + kTwoPi * (i + draw.uniform(0.2, 0.8)) / k;
  return a;
}

// Angular distance, around the centre, between the two neighbours of vertex i.
double neighbourSpan(const std::vector<double>& a, std::size_t i) {
  const std::size_t k = a.size();
  const double span = a[(i + 1) % k] - a[(i + k - 1) % k];
  return span > 0.0 ? span : span + kTwoPi;
}

Polygon randomObstacle(const Vec2& centre, double radius, int k, bool convex, Draw& draw,
                       const Snap& snap) {
  std::vector<double> angles = starAngles(k, draw);
  if (convex) {
    std::vector<Vec2> v;
    for (int i = 0; i < k; ++i)
      v.push_back(snap(centre + radius * Vec2(std::cos(angles[i]), std::sin(angles[i]))));
    return Polygon(std::move(v), "random obstacle");
  }
  // The dent goes at the vertex whose neighbours are closest in angle. They are less than π
  // apart (the k spans sum to 4π, so the smallest is at most 4π/k ≤ π), so their chord
  // passes between the centre and the dent's direction, and a vertex pulled inside the
  // chord is reflex. Redraw the rare fans whose best span is close to π, which would put
  // the dent almost on the centre.
  std::size_t dent = 0;
  for (;;) {
    dent = 0;
    for (std::size_t i = 1; i < angles.size(); ++i)
      if (neighbourSpan(angles, i) < neighbourSpan(angles, dent)) dent = i;
    if (neighbourSpan(angles, dent) <= 0.9 * std::numbers::pi) break;
    angles = starAngles(k, draw);
  }
  std::vector<double> radii(angles.size());
  for (double& r : radii) r = radius * draw.uniform(0.75, 1.0);
  const std::size_t prev = (dent + angles.size() - 1) % angles.size();
  const std::size_t next = (dent + 1) % angles.size();
  // The chord between the neighbours stays at least min(r_prev, r_next) · cos(span / 2)
  // (about) from the centre; a dent well inside that distance is reflex.
  radii[dent] = draw.uniform(0.3, 0.8) * std::cos(0.5 * neighbourSpan(angles, dent)) *
                std::min(radii[prev], radii[next]);
  for (int attempt = 0;; ++attempt) {
    std::vector<Vec2> v;
    for (int i = 0; i < k; ++i)
      v.push_back(snap(centre + radii[i] * Vec2(std::cos(angles[i]), std::sin(angles[i]))));
    Polygon p(std::move(v), "random obstacle");
    // The bound above is approximate for unequal neighbour radii: pull further if needed.
    if (!p.isConvex() || attempt == 8) return p;
    radii[dent] *= 0.5;
  }
}

// A candidate goal edge: obstacle `polygon`, edge `edge` (vertex edge → edge + 1).
struct EdgeRef {
  std::size_t polygon = 0;
  std::size_t edge = 0;
  double facing = 0.0;  // −n·v̂*, n the outward unit normal
};

// Index of an obstacle boundary edge of `cspace` that holds the segment [p, q], if any.
// Boundary vertices are rounded from exact ones, so the test allows `tol`.
std::optional<std::size_t> holdingEdge(const CSpace& cspace, const Vec2& p, const Vec2& q,
                                       double tol) {
  const std::vector<BoundaryEdge>& edges = cspace.boundaryEdges();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const BoundaryEdge& e = edges[i];
    if (e.kind != BoundaryEdge::kObstacle) continue;
    const double len = (e.b - e.a).norm();
    const auto holds = [&](const Vec2& x) {
      const Vec2 r = x - e.a;
      const double along = r.dot(e.tangent);
      return std::abs(cross2(e.tangent, r)) <= tol && along >= -tol && along <= len + tol;
    };
    if (holds(p) && holds(q)) return i;
  }
  return std::nullopt;
}

}  // namespace

bool RandomSceneOptions::isValid(std::string* why) const {
  const auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = "random scene options: " + message;
    return false;
  };
  if (!velocity.allFinite() || velocity.norm() == 0.0)
    return fail("velocity must be finite and non-zero, got " + format(velocity));
  if (!std::isfinite(cell) || cell <= 0.0) return fail("cell must be > 0, got " + format(cell));
  if (!(occupancy > 0.0 && occupancy <= 1.0))
    return fail("occupancy must be in (0, 1], got " + format(occupancy));
  if (!(min_radius > 0.0 && min_radius <= max_radius && max_radius <= 0.5 - kCellMargin))
    return fail("radii must satisfy 0 < min_radius <= max_radius <= 0.45, got " +
                format(min_radius) + ", " + format(max_radius));
  if (!(convex_fraction >= 0.0 && convex_fraction <= 1.0))
    return fail("convex_fraction must be in [0, 1], got " + format(convex_fraction));
  if (!(goal_min_facing >= 0.0 && goal_min_facing < 1.0))
    return fail("goal_min_facing must be in [0, 1), got " + format(goal_min_facing));
  if (!(goal_fraction >= std::ldexp(1.0, 1 - kGoalBits) && goal_fraction <= 1.0))
    return fail("goal_fraction must be in [2^-9, 1], got " + format(goal_fraction));
  return true;
}

RandomScene generateScene(std::size_t edges, std::uint64_t seed,
                          const RandomSceneOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  if (edges < static_cast<std::size_t>(kMinVertices))
    throw InputError("random scene: edges must be >= 3, got " + std::to_string(edges));

  Draw draw(seed);
  const double cell = options.cell;
  // Vertices on a grid of 2^-20 cells (about): fine enough not to matter, coarse enough that
  // the goal's dyadic fractions of an edge are exact doubles.
  const Snap snap{std::ldexp(1.0, std::ilogb(cell) - 20)};

  const std::vector<int> counts = vertexCounts(edges, draw);
  const std::size_t m = counts.size();
  const auto cells =
      static_cast<std::size_t>(std::ceil(static_cast<double>(m) / options.occupancy));
  const auto nx = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(cells))));
  const std::size_t ny = (cells + nx - 1) / nx;
  const Box bounds(Vec2::Zero(), snap(Vec2(nx * cell, ny * cell)), "random scene bounds");

  // Disjoint mode: m distinct cells, by a partial Fisher–Yates shuffle.
  std::vector<std::size_t> slots(nx * ny);
  for (std::size_t i = 0; i < slots.size(); ++i) slots[i] = i;
  if (!options.overlapping)
    for (std::size_t i = 0; i < m; ++i)
      std::swap(slots[i], slots[i + draw.below(slots.size() - i)]);

  std::vector<Polygon> obstacles;
  obstacles.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double r = cell * draw.uniform(options.min_radius, options.max_radius);
    const double keep = r + kCellMargin * cell;  // centre to cell side (or bounds), at least
    // The draws in sequence, y before x (the order GCC gave the unsequenced arguments these
    // scenes were first generated with), so that every compiler makes the same scene.
    Vec2 centre;
    if (options.overlapping) {
      const double y = draw.uniform(keep, bounds.height() - keep);
      const double x = draw.uniform(keep, bounds.width() - keep);
      centre = Vec2(x, y);
    } else {
      const double slack = 0.5 * cell - keep;
      const Vec2 middle((slots[i] % nx + 0.5) * cell, (slots[i] / nx + 0.5) * cell);
      const double dy = draw.uniform(-slack, slack);
      const double dx = draw.uniform(-slack, slack);
      centre = middle + Vec2(dx, dy);
    }
    const bool convex = counts[i] == 3 || draw.chance(options.convex_fraction);
    obstacles.push_back(randomObstacle(centre, r, counts[i], convex, draw, snap));
  }

  RandomScene scene{bounds, obstacles, CSpace(bounds, obstacles, std::nullopt), Goal{}, 0, edges};

  // Goal: a random obstacle edge that faces v*, whose centred piece lies on the free-space
  // boundary (always, without overlap; checked exactly with overlap).
  const Vec2 v = options.velocity.normalized();
  std::vector<EdgeRef> facing, all;
  for (std::size_t i = 0; i < m; ++i) {
    const Polygon& p = obstacles[i];
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec2 t = (p.vertex(j + 1) - p.vertex(j)).normalized();
      const Vec2 outward(t.y(), -t.x());  // the interior of a CCW polygon is on the left
      const EdgeRef ref{i, j, -outward.dot(v)};
      all.push_back(ref);
      if (ref.facing > options.goal_min_facing) facing.push_back(ref);
    }
  }
  for (std::size_t i = 0; i + 1 < facing.size(); ++i)
    std::swap(facing[i], facing[i + draw.below(facing.size() - i)]);
  // Fall-back order: the most facing edges first.
  std::sort(all.begin(), all.end(),
            [](const EdgeRef& a, const EdgeRef& b) { return a.facing > b.facing; });
  facing.insert(facing.end(), all.begin(), all.end());

  const double scale = std::ldexp(1.0, kGoalBits);
  const double s0 = std::round(0.5 * (1.0 - options.goal_fraction) * scale) / scale;
  const double s1 = 1.0 - s0;
  for (const EdgeRef& ref : facing) {
    if (ref.facing <= 0.0) break;  // sorted fall-back: nothing past here faces v*
    const Polygon& p = obstacles[ref.polygon];
    const Vec2 a = p.vertex(ref.edge), d = p.vertex(ref.edge + 1) - a;  // d is exact
    // Exact too; directed from vertex edge + 1 toward vertex edge, so that free space is
    // on its left, as on the boundary edge.
    const Segment goal{a + s1 * d, a + s0 * d};
    if (options.overlapping &&
        scene.cspace.free().classifySegment(goal.a, goal.b) != SegmentPlacement::kInside)
      continue;  // (partly) covered by another obstacle
    const std::optional<std::size_t> holder =
        holdingEdge(scene.cspace, goal.a, goal.b, 1e-9 * cell);
    if (!holder) continue;
    scene.goal.segments = {goal};
    scene.goal_edge = *holder;
    return scene;
  }
  // Every bounded region has a boundary edge with n·v* < 0, so this is unreachable.
  VISCON_CHECK(false, "random scene: no obstacle edge on the free-space boundary faces v*");
  return scene;
}

}  // namespace viscon
