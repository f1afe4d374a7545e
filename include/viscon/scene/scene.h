// The planar task of a scene file (DESIGN §8): world, robot, camera, features,
// uncertainty bounds, goal and planner settings. A plain immutable value, read by
// io/scene_reader.h and consumed by the planner and the simulators.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "viscon/common/types.h"

namespace viscon {

/// An axis-aligned box [xmin, xmax] x [ymin, ymax]; the robot's reference point must stay
/// inside it.
struct SceneBounds {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool contains(const Vec2& p) const {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

/// A named obstacle: a simple counter-clockwise polygon in world coordinates (metres).
struct SceneObstacle {
  std::string name;
  std::vector<Vec2> polygon;
};

/// The translating robot: its shape in its own frame (empty: a point robot at the frame
/// origin) and the distinguished point P̂ in the robot frame.
struct SceneRobot {
  std::vector<Vec2> shape;
  Vec2 point = Vec2::Zero();
  bool isPoint() const { return shape.empty(); }
};

/// The planar camera: centre of projection, viewing direction (-K), focal length d_f,
/// pixel count and sensor width (metres) of its 1-D sensor.
struct SceneCamera {
  Vec2 center = Vec2::Zero();
  Vec2 look = Vec2(0, -1);
  double focal_length = 0;
  int pixels = 0;
  double width = 0;
};

/// A point feature (e.g. an object vertex) that generates a visual constraint surface; in
/// world coordinates.
struct SceneFeature {
  std::string name;
  Vec2 point = Vec2::Zero();
};

/// Uncertainty bounds (DESIGN §6). Configuration coordinates are positions of the robot
/// frame's origin.
struct SceneUncertainty {
  Vec2 start_center = Vec2::Zero();  ///< c*_init, configuration coordinates
  double start_radius = 0;           ///< rho >= 0, metres
  double control_cone_deg = 0;       ///< theta in [0, 90), degrees
  double position_sensing = 0;       ///< epsilon >= 0, metres
  double force_normal_deg = 0;       ///< delta in [0, 90), degrees
  double friction = 0;               ///< Coulomb mu >= 0
  double visual_px = 1.0;            ///< image localisation, pixels >= 0
};

/// The goal, in configuration coordinates: a segment on a C-obstacle boundary, or a
/// polygonal region of free space.
struct SceneGoal {
  enum class Kind { kEdge, kRegion };
  Kind kind = Kind::kEdge;
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();  ///< kEdge
  std::vector<Vec2> region;                     ///< kRegion, counter-clockwise
};

/// What the executor may sense; [force, position] is the force-only baseline.
enum class Sensing { kForce, kPosition, kVision };

struct ScenePlanner {
  std::vector<Sensing> sensing{Sensing::kForce, Sensing::kPosition, Sensing::kVision};
  int max_steps = 8;
  bool uses(Sensing s) const;
};

/// A whole scene file. `source` is the file it came from (for messages).
struct Scene {
  int version = 1;
  std::string name;
  std::string source;
  SceneBounds bounds;
  std::vector<SceneObstacle> obstacles;
  SceneRobot robot;
  std::optional<SceneCamera> camera;
  std::vector<SceneFeature> features;
  SceneUncertainty uncertainty;
  SceneGoal goal;
  ScenePlanner planner;

  /// The feature called `name`, or nullptr.
  const SceneFeature* feature(const std::string& name) const;
};

std::string_view toString(Sensing s);
/// "force", "position" or "vision" -> Sensing; nullopt for anything else.
std::optional<Sensing> parseSensing(std::string_view text);

}  // namespace viscon
