#include "viscon/planning/critical_directions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <tuple>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kPi = std::numbers::pi;

// A vertex pair, ordered by squared distance and then by index, so that keeping "the
// closest max_pairs pairs" is deterministic.
struct Pair {
  double d2 = 0.0;
  std::size_t i = 0;
  std::size_t j = 0;
  bool operator<(const Pair& o) const { return std::tie(d2, i, j) < std::tie(o.d2, o.i, o.j); }
};

// The distinct end points of the edges and goal segments.
std::vector<Vec2> distinctVertices(std::span<const BoundaryEdge> edges,
                                   std::span<const Segment> goals) {
  std::vector<Vec2> v;
  v.reserve(2 * (edges.size() + goals.size()));
  for (const BoundaryEdge& e : edges) {
    v.push_back(e.a);
    v.push_back(e.b);
  }
  for (const Segment& s : goals) {
    v.push_back(s.a);
    v.push_back(s.b);
  }
  std::sort(v.begin(), v.end(), lexLess);
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Calls visit(i, j, d²) for every pair i < j of `v` at most `r` apart. Finite r: bucket the
// points in a grid of cells of side ≥ r and compare each point with the 3 × 3 cells around
// it. Infinite r: every pair.
template <typename Visit>
void forEachPair(const std::vector<Vec2>& v, double r, Visit&& visit) {
  const std::size_t n = v.size();
  if (!std::isfinite(r)) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) visit(i, j, (v[j] - v[i]).squaredNorm());
    return;
  }
  if (n < 2) return;
  Vec2 lo = v[0], hi = v[0];
  for (const Vec2& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Cells no smaller than r (so neighbours suffice) and at most 2^30 per side.
  const double side = std::max({r, (hi.x() - lo.x()) * 0x1.0p-30, (hi.y() - lo.y()) * 0x1.0p-30});
  const auto cellOf = [&](const Vec2& p) {
    return std::pair<std::int64_t, std::int64_t>(
        static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / side)),
        static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / side)));
  };
  std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, std::size_t>> byCell(n);
  for (std::size_t i = 0; i < n; ++i) byCell[i] = {cellOf(v[i]), i};
  std::sort(byCell.begin(), byCell.end());
  const double r2 = r * r;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [cx, cy] = cellOf(v[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::pair<std::int64_t, std::int64_t> key(cx + dx, cy + dy);
        auto it = std::lower_bound(byCell.begin(), byCell.end(), std::pair(key, std::size_t{0}));
        for (; it != byCell.end() && it->first == key; ++it) {
          const std::size_t j = it->second;
          if (j <= i) continue;
          const double d2 = (v[j] - v[i]).squaredNorm();
          if (d2 <= r2) visit(i, j, d2);
        }
      }
    }
  }
}

}  // namespace

double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

bool CriticalDirectionOptions::isValid(std::string* why) const {
  const auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = "critical direction options: " + message;
    return false;
  };
  if (!(max_pair_distance > 0.0))  // also rejects NaN; +infinity is allowed
    return fail("max_pair_distance must be > 0, got " + format(max_pair_distance));
  if (!(merge_tolerance >= 0.0 && merge_tolerance <= 1e-6))
    return fail("merge_tolerance must be in [0, 1e-6] radians, got " + format(merge_tolerance));
  return true;
}

std::vector<double> criticalDirections(std::span<const BoundaryEdge> edges,
                                       std::span<const Segment> goals, double cone_half_angle,
                                       double friction, const CriticalDirectionOptions& options) {
  const double theta = cone_half_angle;
  if (!std::isfinite(theta) || theta < 0.0 || theta >= kPi / 2)
    throw InputError("critical directions: cone half-angle must be in [0, 90) degrees, got " +
                     format(theta * 180.0 / kPi) + " degrees");
  if (!std::isfinite(friction) || friction < 0.0)
    throw InputError("critical directions: friction must be finite and >= 0, got " +
                     format(friction));
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  for (std::size_t i = 0; i < goals.size(); ++i)
    if (goals[i].a == goals[i].b || !goals[i].a.allFinite() || !goals[i].b.allFinite())
      throw InputError("critical directions: goal segment " + std::to_string(i) +
                       " must have finite, distinct end points, got " + format(goals[i].a) +
                       " and " + format(goals[i].b));

  std::vector<double> out;
  // v* such that d± = R(±θ) v* is parallel to the direction of angle δ, either sense:
  // α ± θ = δ + kπ.
  const auto parallel = [&](double delta) {
    for (const double s : {theta, -theta}) {
      out.push_back(wrapAngle(delta - s));
      out.push_back(wrapAngle(delta - s + kPi));
    }
  };

  // Events 1 and 2, per edge.
  const double phi = std::atan(friction);
  for (const BoundaryEdge& e : edges) {
    parallel(std::atan2(e.tangent.y(), e.tangent.x()));
    if (e.kind != BoundaryEdge::kObstacle) continue;
    // α + σθ = γ + τφ, γ the angle of −n: a cone boundary on a friction-cone boundary.
    const double gamma = std::atan2(-e.normal.y(), -e.normal.x());
    for (const double s : {theta, -theta})
      for (const double f : {phi, -phi}) out.push_back(wrapAngle(gamma + f - s));
  }
  for (const Segment& g : goals) parallel(std::atan2(g.b.y() - g.a.y(), g.b.x() - g.a.x()));

  // Event 3, per vertex pair.
  if (options.vertex_pairs) {
    const std::vector<Vec2> v = distinctVertices(edges, goals);
    const auto emit = [&](std::size_t i, std::size_t j) {
      const Vec2 d = v[j] - v[i];
      parallel(std::atan2(d.y(), d.x()));
    };
    if (options.max_pairs == std::numeric_limits<std::size_t>::max()) {
      forEachPair(v, options.max_pair_distance,
                  [&](std::size_t i, std::size_t j, double) { emit(i, j); });
    } else if (options.max_pairs > 0) {
      // A max-heap of the closest pairs seen so far.
      std::priority_queue<Pair> closest;
      forEachPair(v, options.max_pair_distance, [&](std::size_t i, std::size_t j, double d2) {
        const Pair p{d2, i, j};
        if (closest.size() < options.max_pairs) {
          closest.push(p);
        } else if (p < closest.top()) {
          closest.pop();
          closest.push(p);
        }
      });
      for (; !closest.empty(); closest.pop()) emit(closest.top().i, closest.top().j);
    }
  }

  std::sort(out.begin(), out.end());
  std::vector<double> kept;
  kept.reserve(out.size());
  for (const double a : out)
    if (kept.empty() || a - kept.back() > options.merge_tolerance) kept.push_back(a);
  while (kept.size() > 1 && kept.front() + 2.0 * kPi - kept.back() <= options.merge_tolerance)
    kept.pop_back();
  return kept;
}

}  // namespace viscon
