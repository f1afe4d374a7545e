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
  /// scene are added to them). In [4, kMaxDirections].
  int uniform_directions = 32;
  /// At most this many critical directions are added (an even subsample). In
  /// [0, kMaxDirections].
  int critical_directions = 16;
  /// Preimages kept per level, largest first; 0: exhaustive (every preimage that no
  /// explored one dominates is kept, up to `max_level_nodes`). A search cut by the beam or
  /// the cap reports kPruned rather than kInfeasible. In [0, kMaxLevelNodes].
  int beam = 0;
  /// Work cap: at most this many preimages per level (the largest are kept). In
  /// [1, kMaxLevelNodes].
  int max_level_nodes = 2000;
  /// Wall-clock budget in seconds, finite and > 0 (at most kMaxTimeout). It is checked
  /// between backprojections, inside each backprojection's construction and when the
  /// problem is built.
  double timeout_s = 60.0;
  /// Robustness margin, degrees: the planner backprojects with the control cone widened
  /// from θ to θ + margin (capped below 90°). A plan then never relies on a motion slower
  /// than sin(margin) of the commanded speed — such as sliding along an edge that the
  /// cone's boundary meets almost head-on, which the exact damper completes at a crawl but
  /// a physical robot with stiction or soft contacts does not — and stays correct for
  /// control errors up to θ + margin. 0: plan for θ exactly. In [0, kMaxMarginDeg).
  double robust_margin_deg = 0.5;
  /// Called after each level with (level, nodes, backprojections so far).
  std::function<void(int, std::size_t, std::size_t)> progress;

  static constexpr int kMaxDirections = 3600;
  static constexpr int kMaxLevelNodes = 100000;
  static constexpr int kMaxSteps = 64;
  static constexpr double kMaxTimeout = 1e6;
  static constexpr double kMaxMarginDeg = 45.0;
  /// Every option in its documented range.
  bool isValid() const { return invalidReason().empty(); }
  /// Empty when valid; else which option is out of range, its value and the range
  /// ("uniform_directions: got 2; expected an integer in [4, 3600]").
  std::string invalidReason() const;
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
