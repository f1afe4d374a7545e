// The checks of a scene that need its configuration space but no planning, shared by
// `viscon validate` and `viscon plan` so that the same mistake reads the same from both.
#pragma once

#include <string>
#include <vector>

#include "viscon/planning/planning_problem.h"
#include "viscon/scene/scene.h"

namespace viscon::app {

/// Builds the planning problem of `scene` (read from `source`) and throws InputError
/// "SOURCE: KEY: problem" when it cannot be planned at all: the start ball not wholly in
/// free space (inside or across a C-obstacle, or leaving world.bounds), a goal region not
/// wholly in free space, a goal edge that is not on one C-obstacle edge, or a goal the
/// `sensing` cannot recognize (an edge needs force, a region position). The planner
/// reports the same as the statuses invalid_start and invalid_goal.
PlanningProblem checkedProblem(const Scene& scene, const std::string& source,
                               const std::vector<Sensing>& sensing);

}  // namespace viscon::app
