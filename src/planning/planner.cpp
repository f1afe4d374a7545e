// The planner's entry points (DESIGN §6): statuses, options, plan().
#include "viscon/planning/planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner_internal.h"
#include "viscon/common/check.h"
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

namespace {

std::string outOfRange(const char* name, double got, const std::string& range) {
  return std::string(name) + ": got " + format(got) + "; expected " + range;
}

std::string intRange(int lo, int hi) {
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

std::string PlannerOptions::invalidReason() const {
  if (uniform_directions < 4 || uniform_directions > kMaxDirections)
    return outOfRange("uniform_directions", uniform_directions, intRange(4, kMaxDirections));
  if (critical_directions < 0 || critical_directions > kMaxDirections)
    return outOfRange("critical_directions", critical_directions, intRange(0, kMaxDirections));
  if (beam < 0 || beam > kMaxLevelNodes)
    return outOfRange("beam", beam, intRange(0, kMaxLevelNodes) + " (0: exhaustive)");
  if (max_level_nodes < 1 || max_level_nodes > kMaxLevelNodes)
    return outOfRange("max_level_nodes", max_level_nodes, intRange(1, kMaxLevelNodes));
  if (max_steps && (*max_steps < 1 || *max_steps > kMaxSteps))
    return outOfRange("max_steps", *max_steps, intRange(1, kMaxSteps));
  if (!(std::isfinite(timeout_s) && timeout_s > 0.0 && timeout_s <= kMaxTimeout))
    return outOfRange("timeout_s", timeout_s, "seconds in (0, " + format(kMaxTimeout) + "]");
  if (!(std::isfinite(robust_margin_deg) && robust_margin_deg >= 0.0 &&
        robust_margin_deg < kMaxMarginDeg))
    return outOfRange("robust_margin_deg", robust_margin_deg,
                      "degrees in [0, " + format(kMaxMarginDeg) + ")");
  if (sensing && sensing->empty()) return "sensing: empty; expected at least one sensing";
  return {};
}

Plan plan(const PlanningProblem& problem, const std::string& scene_name,
          const PlannerOptions& options) {
  if (const std::string why = options.invalidReason(); !why.empty())
    throw InputError("planner option " + why);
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