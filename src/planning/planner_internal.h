// Internal to the planner: helpers shared by the search, the candidate directions and the
// vision + force preimage.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "viscon/planning/planner.h"

namespace viscon::planning_detail {

/// How far, relative to the workspace diagonal, each reported preimage keeps away from the
/// cells of its closure that do not succeed (BackprojectionOptions::closure_margin).
inline constexpr double kClosureMargin = 1e-7;

double totalLength(const std::vector<Segment>& segments);
/// A thin closed rectangle around each segment, united.
PolygonSet thicken(const std::vector<Segment>& segments, double half_width);

/// A position-region subgoal of a preimage (or goal region) P with sensing error ε: the
/// predicate watches Q = P ⊖ ε' (ε' = ε / cos(π/32), the polygonal dilation's excess), is
/// certain to fire once the true position is in `goal` = Q ⊖ ε, and fires only where the
/// sensed position is in Q, so the true position at firing lies in `terminal` = Q ⊕ ε ⊂ P.
/// ε = 0: all three are P ⊖ δ, δ = 1e-7 of P's box diagonal (P's own boundary points may
/// fail the next step, and a motion can first meet P at one).
struct PositionSubgoal {
  PolygonSet watched, goal, terminal;
};
PositionSubgoal positionSubgoal(const PolygonSet& region, double epsilon);
/// positionSubgoal(region, ε).goal alone, by one erosion (what the search backprojects; the
/// watched and terminal sets are needed only for the steps of a plan).
PolygonSet positionGoal(const PolygonSet& region, double epsilon);

/// The set a physical robot may reach from lift-off points `pts` (one point or a segment's
/// two ends) within `travel`, moving in the cone of half-angle θ about the unit direction
/// `d`: the convex hull of the points and their offsets by (travel / cos θ) along the cone's
/// two boundary directions (it contains every such sector). A thin polygon around a point
/// when travel is 0.
Polygon releaseWidening(const std::vector<Vec2>& pts, const Vec2& d, double theta, double travel);
/// A convex polygon that contains releaseWidening(pts, d, θ, travel) for every d in `dirs`:
/// the hull of the points and their offsets over the arc of directions the cones span (a
/// test of it stands for all of theirs). Nothing when the arc reaches 0.9π.
std::optional<Polygon> releaseFan(const std::vector<Vec2>& pts, const std::vector<Vec2>& dirs,
                                  double theta, double travel);

/// The commanded directions tried for a goal: `uniform` evenly spaced ones, plus at most
/// `critical_cap` (an even subsample) of the scene's edge-critical directions, each taken
/// 1e-4 rad to both sides.
std::vector<Vec2> candidateDirections(const PlanningProblem& p, const std::vector<Segment>& goals,
                                      int uniform, std::size_t critical_cap);

/// The breadth-first back-chaining search (preimage_search.cpp).
Plan searchPlan(const PlanningProblem& problem, const std::string& scene_name,
                const PlannerOptions& options);

}  // namespace viscon::planning_detail
