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

/// Where the planar scene stands in the PUMA 560 work cell (`viscon simulate --world puma`,
/// docs/simulation.md): the scene point (x, y) is the work-cell point
///   X = origin + scale (x x_axis + y y_axis)     (world metres, the arm's base frame),
/// so the scene's plane is the plane through `origin` spanned by the two axes, and its
/// obstacles are extruded across it along n = x_axis × y_axis. Every scene length (obstacles,
/// start ball, ε, the camera's position) scales by `scale`; angles, pixels and the focal
/// length in pixels do not. The camera renders 640×480 frames at `camera_rate`, delivered
/// `latency_frames` frames late.
struct ScenePuma {
  Vec3 origin = Vec3(0.6, 0.0, -0.2);      ///< world metres of scene (0, 0)
  Vec3 x_axis = Vec3(0, 1, 0);             ///< unit world direction of scene +x
  Vec3 y_axis = Vec3(0, 0, 1);             ///< unit world direction of scene +y, ⊥ x_axis
  double scale = 0.3;                      ///< metres per scene unit, (0, 10]
  double camera_rate = 30.0;               ///< frames per second, [1, 1000]
  int latency_frames = 1;                  ///< frames, [0, 10]

  /// The work-cell point of scene point p, and the plane's unit normal x_axis × y_axis.
  Vec3 toWorld(const Vec2& p) const { return origin + scale * (p.x() * x_axis + p.y() * y_axis); }
  Vec3 normal() const { return x_axis.cross(y_axis); }
  /// The scene point of world point X (its projection on the plane), and X's signed distance
  /// from the plane along normal(), metres.
  Vec2 toScene(const Vec3& X) const {
    return Vec2((X - origin).dot(x_axis), (X - origin).dot(y_axis)) / scale;
  }
  double offPlane(const Vec3& X) const { return (X - origin).dot(normal()); }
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
  /// The `puma:` block; nothing: ScenePuma's defaults when run on the PUMA.
  std::optional<ScenePuma> puma;

  /// The feature called `name`, or nullptr.
  const SceneFeature* feature(const std::string& name) const;
};

std::string_view toString(Sensing s);
/// "force", "position" or "vision" -> Sensing; nullopt for anything else.
std::optional<Sensing> parseSensing(std::string_view text);

}  // namespace viscon
