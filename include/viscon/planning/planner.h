// Preimage back-chaining with visual and physical constraints (DESIGN §6, paper §6).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viscon/planning/plan.h"
#include "viscon/planning/planning_problem.h"
#include "viscon/scene/scene.h"

namespace viscon {

struct PlannerOptions {
  /// Override the scene's sensing (e.g. {force, position}: the force-only baseline).
  std::optional<std::vector<Sensing>> sensing;
  /// Override planner.max_steps.
  std::optional<int> max_steps;
  /// Number of uniformly spaced commanded directions (the critical directions of the
  /// scene are added to them).
  int uniform_directions = 32;
  /// At most this many critical directions are added (an even subsample).
  int critical_directions = 16;
  /// Preimages kept per level, largest first (a beam; a pruned search reports
  /// kStepLimit rather than kInfeasible).
  int beam = 24;
  /// Wall-clock budget in seconds.
  double timeout_s = 60.0;
  /// Robustness margin, degrees: the planner backprojects with the control cone widened
  /// from θ to θ + margin (capped below 90°). A plan then never relies on a motion slower
  /// than sin(margin) of the commanded speed — such as sliding along an edge that the
  /// cone's boundary meets almost head-on, which the exact damper completes at a crawl but
  /// a physical robot with stiction or soft contacts does not — and stays correct for
  /// control errors up to θ + margin. 0: plan for θ exactly. Finite, >= 0.
  double robust_margin_deg = 0.5;
  /// Called after each level with (level, nodes, backprojections so far).
  std::function<void(int, std::size_t, std::size_t)> progress;
};

/// Plans by breadth-first back-chaining from the goal: each level backprojects the
/// recognizable subgoals of the previous level's preimages (visual surface segments,
/// force-recognizable contact edges, position-recognizable regions eroded by 2ε, and the
/// Type II motions along surfaces) for every candidate direction. The first level whose
/// preimage contains the start ball gives a plan with the fewest steps; among those, the
/// one with the largest first preimage.
Plan plan(const Scene& scene, const PlannerOptions& options = {});

Plan plan(const PlanningProblem& problem, const std::string& scene_name,
          const PlannerOptions& options = {});

}  // namespace viscon
