// The physics world of a planar task (DESIGN §7): the scene extruded into 3-D in MuJoCo.
// The robot rides on two slide joints (x, y) driven by velocity actuators F = k_v (v* − v),
// which is the generalized damper; obstacles are convex prisms (a polygon's ear-clipped
// triangles, or the polygon itself when convex); the workspace bounds are four invisible
// walls; friction is the scene's μ; the scene's camera is a MuJoCo camera in the plane
// whose middle image row is the 1-D image, rendered offscreen.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/physics/execution_world.h"
#include "viscon/physics/mujoco_simulation.h"
#include "viscon/scene/scene.h"
#include "viscon/sim/line_image.h"

namespace viscon::physics {

/// Parameters of the extrusion. Zero means "derived from the scene" as documented.
struct PlanarWorldOptions {
  /// Commanded speed |v*| in scene units per second; 0: 0.1 × the bounds' diagonal per s.
  double speed = 0.0;
  /// Radius of the point robot's sphere (and of P̂'s marker); 0: defaultRobotRadius().
  double robot_radius = 0.0;
  double timestep = 5e-4;       ///< MuJoCo step, s
  double actuator_time = 2e-3;  ///< m / k_v of the damper, s (≥ 4 timesteps)
  double contact_time = 1e-3;   ///< contact stiffness: MuJoCo solref time constant, s
  /// Rendered rows; the middle one is read (odd). One row suffices: the camera's optical
  /// axis lies in the plane, so the middle row of a taller frame is the same pixels.
  int image_rows = 1;
  /// Antialiasing along the row by supersampling: each pixel rendered as `supersample`
  /// sub-pixels side by side (a frame that many times as wide), their colours averaged and
  /// the middle one's depth kept (odd, 1 to 15; capped so that the frame stays within 16384
  /// pixels). 1: none. An alternative to `samples` for comparisons (docs/simulation.md).
  int supersample = 1;
  int samples = 8;  ///< multisampling of the offscreen buffer (MSAA), 0 to 16
  /// True: a frame renders only the columns the robot's image can cover, over the frame
  /// without the robot (PlanarWorld::renderLine); false: every frame whole (the reference).
  bool render_window = true;
  bool isValid(std::string* why = nullptr) const;
};

/// One planar scene in MuJoCo. Not thread-safe: one world per thread. As an ExecutionWorld
/// its sensors are ground truth (the executor adds its drawn errors), its camera frame is
/// rendered when asked for, with no latency, and it may be rolled back.
class PlanarWorld final : public ExecutionWorld {
 public:
  /// Throws InputError for an invalid scene or options, or when MuJoCo rejects the model.
  explicit PlanarWorld(const Scene& scene, const PlanarWorldOptions& options = {});
  ~PlanarWorld();
  PlanarWorld(PlanarWorld&&) noexcept;
  PlanarWorld& operator=(PlanarWorld&&) noexcept;

  /// The generated MJCF text.
  const std::string& mjcf() const;
  Simulation& simulation();
  const PlanarWorldOptions& options() const;  ///< with the derived values filled in
  /// Puts the robot's reference point at q at rest (no command).
  void place(const Vec2& q) override;
  /// Ground truth (never shown to an executor's predicates): the reference point.
  Vec2 position() const override;
  Vec2 velocity() const;
  Vec2 sensedVelocity() const override { return velocity(); }
  /// The commanded velocity v* of the damper.
  void command(const Vec2& v) override;
  void step(int n = 1) override;
  double time() const override;
  double timestep() const override { return options().timestep; }
  PlanarTouch touch() const override;
  /// k_v: the damper's gain, N s / m (mass 1 kg).
  double gain() const override;
  /// renderLine now; returns time().
  double senseLine(LineImage& image, bool with_robot = true) override;
  int linePixels() const override;
  bool rewindable() const override { return true; }
  void saveState() override;
  void restoreState() override;

  /// Offscreen rendering of the camera's middle row into `image` (depth, grey level, marker
  /// coverage: the marker is pure emissive red, everything else grey). Throws InputError
  /// when the scene has no camera or rendering is unavailable (offscreenAvailable()).
  /// `with_robot` false hides the robot (and its marker) for this frame.
  /// The frame without the robot is rendered once (nothing else moves); a frame with it
  /// renders only the columns its image can cover (robotColumns()) over that one: the
  /// same pixels as a whole frame, at a fraction of the cost.
  void renderLine(LineImage& image, bool with_robot = true);
  /// The pixels [first, last] that hold every pixel the robot's image covers (its outline's
  /// images widened by the marker's radius, and two pixels); nullopt when the robot is too
  /// near the camera (or behind it) for that bound: the whole frame is rendered then.
  std::optional<std::pair<int, int>> robotColumns() const;

  struct Impl;

 private:
  void hideRobot(bool hidden);
  std::unique_ptr<Impl> impl_;
};

/// The point robot's radius (also P̂'s marker's): its image about 0.9 pixels wide at the
/// farthest of the features in view, the start centre and the goal from the camera, clamped to [1e-4, 2e-3] × the bounds' diagonal
/// (2e-3 × the diagonal without a camera).
double defaultRobotRadius(const Scene& scene);

/// Ear-clipping triangulation of a simple counter-clockwise polygon: index triples.
std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& polygon);

}  // namespace viscon::physics
