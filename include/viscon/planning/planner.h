// Preimage back-chaining with visual and physical constraints (DESIGN §6, paper §6).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viscon/camera/camera2d.h"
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
  std::optional<Camera2D> camera;  ///< the scene's camera, if any
  Vec2 p_hat = Vec2::Zero();       ///< P̂ in the robot frame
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

/// The one-step preimage of an edge goal with and without goal-driven vision + force
/// (paper §5 and Fig. 4), for the commanded direction whose compliant (sticking)
/// preimage is largest.
///   without: the compliant move alone — its 2-D strong preimage and the contact-edge
///            pieces from which it succeeds;
///   with:    in addition, the contact-edge pieces from which the vision + force law
///            converges on the goal (kept in contact, driven along the surface to shrink
///            the image distance to the goal's image): the boundary walked from the goal
///            across straight runs and concave corners (not past a convex corner, where
///            contact would be lost), as far as the camera sees it and the image distance
///            to the goal keeps decreasing toward it; and the 2-D region from which one
///            guarded move ends in contact on those pieces.
struct VisionForcePreimage {
  Vec2 velocity = Vec2::Zero();  ///< the commanded direction used
  PolygonSet area_without, area_with;
  std::vector<Segment> edges_without, edges_with;
  double length_without = 0.0, length_with = 0.0;  ///< total lengths (overlaps counted once)
};
/// Throws InputError unless the scene has an edge goal and a camera.
VisionForcePreimage visionForcePreimage(const PlanningProblem& problem,
                                        const PlannerOptions& options = {});
Plan plan(const PlanningProblem& problem, const std::string& scene_name,
          const PlannerOptions& options = {});

}  // namespace viscon
