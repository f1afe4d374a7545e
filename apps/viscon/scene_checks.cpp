#include "scene_checks.h"

#include <algorithm>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon::app {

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
  }
  return problem;
}

}  // namespace viscon::app
