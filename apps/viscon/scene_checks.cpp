#include "scene_checks.h"

#include <algorithm>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/segment_distance.h"

namespace viscon::app {

namespace {

// Whether `goal` lies on one C-obstacle edge of the free space's boundary, to the
// planner's tolerance (the backprojection refuses a contact goal that does not).
bool onObstacleEdge(const CSpace& cspace, const Segment& goal) {
  constexpr double kTolerance = 1e-9;
  for (const BoundaryEdge& be : cspace.boundaryEdges()) {
    if (be.kind != BoundaryEdge::kObstacle) continue;
    const Segment edge{be.a, be.b};
    if (distanceToSegment(goal.a, edge) <= kTolerance &&
        distanceToSegment(goal.b, edge) <= kTolerance)
      return true;
  }
  return false;
}

}  // namespace

PlanningProblem checkedProblem(const Scene& scene, const std::string& source,
                               const std::vector<Sensing>& sensing) {
  PlanningProblem problem = [&] {
    try {
      return makeProblem(scene);
    } catch (const InputError& e) {
      throw InputError(source + ": cannot build the planning problem: " + e.what());
    }
  }();
  const auto fail = [&](const std::string& key, const std::string& problem_text) {
    throw InputError(source + ": " + key + ": " + problem_text);
  };
  if (problem.start_ball.difference(problem.cspace.free()).area() > 0.0)
    fail("uncertainty.start",
         "the start ball (centre " + format(problem.start) + ", radius " +
             format(problem.start_radius) +
             ") is not wholly in free space (it overlaps an obstacle grown by the robot's "
             "shape, or leaves world.bounds)");
  const auto uses = [&](Sensing s) {
    return std::find(sensing.begin(), sensing.end(), s) != sensing.end();
  };
  if (problem.goal_is_region) {
    if (problem.goal.region.difference(problem.cspace.free()).area() > 0.0)
      fail("goal.region", "the goal region is not wholly in free space");
    if (!uses(Sensing::kPosition))
      fail("goal.region", "a goal region can only be recognized with position sensing; add "
                          "position to planner.sensing");
  } else if (!uses(Sensing::kForce)) {
    fail("goal.edge", "a goal edge can only be recognized with force sensing; add force to "
                      "planner.sensing");
  } else if (!onObstacleEdge(problem.cspace, problem.goal.segments.front())) {
    const Segment& g = problem.goal.segments.front();
    fail("goal.edge", "the goal edge from " + format(g.a) + " to " + format(g.b) +
                          " does not lie on one C-obstacle edge of the free-space boundary "
                          "(an obstacle's edge grown by the robot's shape); expected an edge "
                          "the robot can touch");
  }
  return problem;
}

}  // namespace viscon::app
