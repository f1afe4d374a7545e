// Preimage back-chaining with visual and physical constraints (DESIGN §6, paper §6).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viscon/geometry/cspace.h"
#include "viscon/planning/plan.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// A visual constraint surface in configuration space: the configurations that put P̂ on
/// the projection ray through a feature, as far as P̂ is visible (not behind an obstacle
/// along the line of sight), clipped to the bounds.
struct CSpaceSurface {
  std::string name;           ///< the feature's name
  Segment segment;            ///< from the end near the camera to the far end
  Vec2 toward_camera = Vec2::UnitX();  ///< unit direction along the ray toward the camera
  PolygonSet band;            ///< the resolution band (visual_px) in configuration space
  double band_half_width = 0; ///< largest half-width of the band along the segment
  bool in_view = false;       ///< the feature's image is on the sensor
};

/// The scene turned into what the planner works on, built once.
struct PlanningProblem {
  explicit PlanningProblem(CSpace c) : cspace(std::move(c)) {}
  CSpace cspace;
  MotionModel motion;          ///< θ and μ (velocity chosen per step)
  Vec2 start = Vec2::Zero();
  double start_radius = 0.0;
  PolygonSet start_ball;       ///< circumscribing polygon of the start disc
  Goal goal;                   ///< the scene goal (segments or region)
  bool goal_is_region = false;
  double position_sensing = 0.0;
  double normal_error = 0.0;   ///< δ, radians
  std::vector<CSpaceSurface> surfaces;
  std::vector<Sensing> sensing;
  int max_steps = 8;
};

/// Builds the problem. Throws InputError for scenes that cannot be planned at all (no
/// obstacles and an edge goal, a degenerate camera); invalid starts and goals are reported
/// as statuses by plan(), not thrown.
PlanningProblem makeProblem(const Scene& scene);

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
  int beam = 8;
  /// Wall-clock budget in seconds.
  double timeout_s = 60.0;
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
