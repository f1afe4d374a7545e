// The scene turned into what the planner works on, built once (DESIGN §6): the problem,
// separate from any search state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "viscon/camera/camera2d.h"
#include "viscon/geometry/cspace.h"
#include "viscon/planning/motion.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// A visual constraint surface in configuration space: the configurations that put P̂ on
/// the projection ray through a feature, as far as P̂ is visible (not behind an obstacle
/// along the line of sight), clipped to the bounds.
struct CSpaceSurface {
  std::string name;           ///< the feature's name
  Segment segment;            ///< from the end near the camera to the far end
  /// The segment as the planner inserts it: through the feature's configuration exactly
  /// (two pieces meeting there when it lies between the ends, so that a surface through an
  /// obstacle corner shares that vertex instead of passing a unit of the last place beside
  /// it), else the segment itself.
  std::vector<Segment> pieces;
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

}  // namespace viscon
