// The planner's entry points (DESIGN §6): statuses, options, plan().
#include "viscon/planning/planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner_internal.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound: return "found";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kStepLimit: return "step_limit";
    case PlanStatus::kPruned: return "pruned";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
  }
  return "?";
}

double PlanStep::preimageSize() const {
  return action == Action::kMove ? preimage.area() : planning_detail::totalLength(preimage_segments);
}

Plan plan(const PlanningProblem& problem, const std::string& scene_name,
          const PlannerOptions& options) {
  if (!(std::isfinite(options.robust_margin_deg) && options.robust_margin_deg >= 0))
    throw InputError("planner option robust_margin_deg: expected a finite angle >= 0 degrees");
  PlanningProblem robust = problem;
  robust.motion.cone_half_angle =
      std::min(problem.motion.cone_half_angle + options.robust_margin_deg * kDeg,
               0.5 * std::numbers::pi - 1e-6);
  return planning_detail::searchPlan(robust, scene_name, options);
}

Plan plan(const Scene& scene, const PlannerOptions& options) {
  const PlanningProblem problem = makeProblem(scene);
  return plan(problem, scene.name, options);
}

}  // namespace viscon