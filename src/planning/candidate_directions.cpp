// The commanded directions the planner tries for a goal.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner_internal.h"
#include "viscon/planning/critical_directions.h"

namespace viscon::planning_detail {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// The commanded directions tried for a goal: `uniform` evenly spaced ones, plus at most
// `critical_cap` (an even subsample) of the scene's edge-critical directions (no vertex
// pairs), each taken 1e-4 rad to both sides: the structure is constant between critical
// directions, so one direction just beside each stands for it.
std::vector<Vec2> candidateDirections(const PlanningProblem& p, const std::vector<Segment>& goals,
                                      int uniform, std::size_t critical_cap) {
  std::vector<double> angles;
  const int m = std::max(4, uniform);
  for (int i = 0; i < m; ++i) angles.push_back(-kPi + (i + 0.5) * 2.0 * kPi / m);
  CriticalDirectionOptions co;
  co.vertex_pairs = false;
  std::vector<double> extra;
  for (const double a : criticalDirections(p.cspace.boundaryEdges(), goals,
                                           p.motion.cone_half_angle, p.motion.friction, co)) {
    extra.push_back(wrapAngle(a + 1e-4));
    extra.push_back(wrapAngle(a - 1e-4));
  }
  if (extra.size() > critical_cap) {
    std::vector<double> sub;
    for (std::size_t i = 0; i < critical_cap; ++i) sub.push_back(extra[i * extra.size() / critical_cap]);
    extra = std::move(sub);
  }
  angles.insert(angles.end(), extra.begin(), extra.end());
  std::vector<Vec2> out;
  for (const double a : angles) out.emplace_back(std::cos(a), std::sin(a));
  return out;
}

}  // namespace viscon::planning_detail
