// Internal to the planner: helpers shared by the search, the candidate directions and the
// vision + force preimage.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "viscon/planning/planner.h"

namespace viscon::planning_detail {

/// The pieces of the closed segment s inside the closed region (exact containment).
std::vector<Segment> clipSegment(const Segment& s, const PolygonSet& region);
double totalLength(const std::vector<Segment>& segments);
/// A thin closed rectangle around each segment, united.
PolygonSet thicken(const std::vector<Segment>& segments, double half_width);

/// The commanded directions tried for a goal: `uniform` evenly spaced ones, plus at most
/// `critical_cap` (an even subsample) of the scene's edge-critical directions, each taken
/// 1e-4 rad to both sides.
std::vector<Vec2> candidateDirections(const PlanningProblem& p, const std::vector<Segment>& goals,
                                      int uniform, std::size_t critical_cap);

/// The breadth-first back-chaining search (preimage_search.cpp).
Plan searchPlan(const PlanningProblem& problem, const std::string& scene_name,
                const PlannerOptions& options);

}  // namespace viscon::planning_detail
