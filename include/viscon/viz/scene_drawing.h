// Pictures of a scene (DESIGN §9): workspace, C-space, robot, camera, field of view,
// visual constraint surfaces with their resolution bands, start ball and goal.
#pragma once

#include <string>
#include <vector>

#include "viscon/geometry/box.h"
#include "viscon/scene/scene.h"
#include "viscon/viz/canvas.h"
#include "viscon/viz/palette.h"

namespace viscon {

/// What to draw and how large.
struct SceneDrawOptions {
  double page_width = 760;  ///< points; the height follows the world's aspect
  /// Draw the C-obstacles O ⊕ (−R) of the robot shape (DESIGN §6) under the obstacles,
  /// and the visual surfaces in configuration coordinates (translated by −P̂).
  bool cspace = false;
  bool labels = true;  ///< feature names, G, c*_init, obstacle names, camera
  bool legend = true;
  bool title = true;  ///< the scene's name in the top margin
  ScenePalette palette;
};

/// The world box a scene picture shows: the bounds, grown to take in the camera centre
/// and its sensor, plus 3 % of the larger side on each side.
Box sceneViewBox(const Scene& scene);

/// An empty canvas for `scene`: its view box fitted to options.page_width, with margins
/// for the title, the scale bar and (when options.legend) a legend column on the right.
Canvas makeSceneCanvas(const Scene& scene, const SceneDrawOptions& options = {});

/// What drawScene() drew, for messages and tests.
struct SceneDrawReport {
  int obstacles = 0;   ///< obstacle polygons
  int cobstacles = 0;  ///< C-obstacle pieces (with options.cspace)
  int surfaces = 0;    ///< visual surfaces (features)
  int surfaces_in_view = 0;
  bool camera = false;  ///< camera, sensor and field of view drawn
  /// Things left out, each a sentence (e.g. the C-space when it could not be built).
  std::vector<std::string> notes;
};

/// Draws every object of the scene on `canvas`, each on its layer (see namespace layer)
/// with a legend entry:
/// - the view box outside the bounds (shaded) and the bounds' outline;
/// - the obstacles (opaque, named); with options.cspace, the C-obstacles (clipped to the
///   bounds), from geometry's cObstacleUnion — a failure there becomes a note;
/// - the robot shape placed at the start centre (polygonal robots) and P̂;
/// - the camera: centre, the sensor segment on the image line, and the field of view —
///   the wedge between the rays from the centre through the sensor's two ends, clipped to
///   the bounds;
/// - per feature, its visual constraint surface (the projection-ray segment S(λ),
///   λ in [0, 1], from the feature to its image on the image line) and its resolution
///   band (PointSurface2D::bandPolygon(uncertainty.visual_px), DESIGN §3, drawn to scale);
///   a surface whose image is off the sensor is drawn grey and dashed; a feature with no
///   surface (at or behind the camera centre) is skipped with a note;
/// - the start ball (centre c*_init, radius ρ) and the goal edge or region (label G).
/// Start, goal and C-obstacles are configuration coordinates (positions of the robot
/// frame's origin); obstacles and camera are world coordinates.
SceneDrawReport drawScene(Canvas& canvas, const Scene& scene, const SceneDrawOptions& options = {});

/// makeSceneCanvas() then drawScene().
Canvas renderScene(const Scene& scene, const SceneDrawOptions& options = {},
                   SceneDrawReport* report = nullptr);

}  // namespace viscon
