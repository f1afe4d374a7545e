// Drawing hooks for plans and simulations: preimages of plan steps, commanded velocity
// cones and simulated trajectories, from plain data so that the planner and the
// simulators need not know the Canvas's internals (DESIGN §9).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/polygon_with_holes.h"
#include "viscon/viz/canvas.h"
#include "viscon/viz/palette.h"

namespace viscon {

/// The preimage of one plan step: the configurations from which the step is guaranteed
/// to reach its goal (DESIGN §6), configuration coordinates, metres.
struct PreimageDrawing {
  int step = 1;                          ///< plan step, 1-based; picks the colour
  std::vector<PolygonWithHoles> region;  ///< its pieces
  std::string label;                     ///< drawn inside the largest piece; empty: "P<step>"
  /// A one-dimensional preimage (a Type II step's piece of surface, a vision + force
  /// step's contact edges), drawn as thick strokes in the step's colour.
  std::vector<std::pair<Vec2, Vec2>> segments = {};
};
/// The terminal set a plan step was proven to end in (DESIGN §6, the plan's `expected`):
/// segments (contact, stick, visual crossings) or a region (position predicates),
/// configuration coordinates, metres.
struct ExpectedSetDrawing {
  int step = 1;  ///< plan step, 1-based
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<PolygonWithHoles> region;
};

/// A commanded velocity with its control uncertainty cone (DESIGN §4): every actual
/// velocity lies within `half_angle` of `velocity`.
struct VelocityConeDrawing {
  Vec2 apex = Vec2::Zero();       ///< where the cone is drawn from, metres
  Vec2 velocity = Vec2::UnitX();  ///< commanded direction v*, non-zero (length ignored)
  double half_angle = 0;          ///< θ, radians, in [0, π/2)
  double length = 0.1;            ///< drawn radius of the cone, metres, > 0
  std::string label;              ///< e.g. "v*1"; empty: none
};

/// One simulated run: the positions visited, in order, and whether it succeeded.
struct TrajectoryDrawing {
  std::vector<Vec2> points;  ///< configuration coordinates, metres; ≥ 2 to be drawn
  bool success = true;
};

/// Shades each preimage (layer::kRegions, step colours cycling through
/// palette.preimages, labelled) and adds a legend entry per step. One-dimensional pieces
/// (PreimageDrawing::segments) are drawn as 4-point strokes on layer::kSurfaces + 1,
/// labelled at their longest piece when the step has no region.
void drawPreimages(Canvas& canvas, const std::vector<PreimageDrawing>& preimages,
                   const ScenePalette& palette = {});

/// Draws each cone as a translucent sector with an arrow along v* (layer::kMotion).
/// InputError for a zero velocity or a half-angle outside [0, π/2).
void drawVelocityCones(Canvas& canvas, const std::vector<VelocityConeDrawing>& cones,
                       const ScenePalette& palette = {});

/// Draws each step's expected set (layer::kMarkers − 1): segments as dark strokes with
/// end ticks, regions as dashed outlines, labelled "E<step>" at their largest piece; one
/// legend entry.
void drawExpectedSets(Canvas& canvas, const std::vector<ExpectedSetDrawing>& sets,
                      const ScenePalette& palette = {});
/// Draws trajectories (layer::kMotion): successes in palette.success ending in a dot,
/// failures in palette.failure ending in a cross; one legend entry for successes and one
/// for failures (when there are any).
void drawTrajectories(Canvas& canvas, const std::vector<TrajectoryDrawing>& trajectories,
                      const ScenePalette& palette = {});

}  // namespace viscon
