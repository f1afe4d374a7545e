// What a plan's executor sees of a physics world (DESIGN §7): sensors and actuators of a
// planar task, whatever carries it — the point robot on two slide joints
// (physics/planar_world.h) or the PUMA 560 (physics/puma_plane_world.h). The executor's
// steps are written once against this interface (physics/physics_executor.h).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>
#include <utility>
#include <string>

#include "viscon/camera/camera2d.h"
#include "viscon/common/types.h"
#include "viscon/sim/line_image.h"

namespace viscon::physics {

/// What the force sensor reads: the total contact force on the robot, in the plane.
struct PlanarTouch {
  bool obstacle = false;  ///< some obstacle pushes on the robot
  bool bounds = false;    ///< a bounds wall does
  /// Net force of the obstacles on the robot in the plane, newtons; its direction is the
  /// sensed contact normal (into free space).
  Vec2 force = Vec2::Zero();
};

/// A planar task's world as its executor sees it, in scene coordinates. Not thread-safe.
class ExecutionWorld {
 public:
  virtual ~ExecutionWorld() = default;

  /// Draws this world's own errors for the trial seeded `seed` (a PUMA's wrong kinematic
  /// model and camera pose); nothing in a world without any.
  virtual void beginTrial(std::uint64_t /*seed*/) {}
  /// Puts the robot's reference point at q at rest, time 0 (ground truth placement).
  virtual void place(const Vec2& q) = 0;
  /// Ground truth (for the executor's checks and recorded paths, never its predicates):
  /// the reference point.
  virtual Vec2 position() const = 0;
  /// The position sensor's reading before the executor's drawn error e: the reference
  /// point as the world's own sensors give it (ground truth in the slide-joint world).
  virtual Vec2 sensedPosition() const { return position(); }
  /// A bound on |sensedPosition() − position()|, scene units: the world's own position
  /// sensing error (the PUMA: the controller's wrong kinematic model); 0: exact. Where it is
  /// not 0 the executor calibrates the reading on contacts with the scene's edges.
  virtual double positionErrorBound() const { return 0.0; }
  /// How fast that error changes with the configuration: |e(x) − e(y)| ≤ this × |x − y|
  /// (the error left where the robot has moved on from a calibrating contact).
  virtual double positionErrorGrowth() const { return 0.0; }
  /// The sensed velocity of the reference point (sticking is sensed from it).
  virtual Vec2 sensedVelocity() const = 0;
  /// The commanded velocity v* of the generalized damper, scene units per second.
  virtual void command(const Vec2& v) = 0;
  virtual void step(int n = 1) = 0;
  virtual double time() const = 0;
  virtual double timestep() const = 0;
  /// The force sensor (and the bounds' limit switch).
  virtual PlanarTouch touch() const = 0;
  /// Turns the force sensor's readings (touch().force, and whatever the world's own force
  /// control reads) by −`angle` radians in the plane from now on, on top of the turns so far:
  /// the executor's estimate of the sensor frame's error from a contact with a known
  /// frictionless edge (the force lies along its normal). Until the next beginTrial. Nothing
  /// in a world whose sensor frame is exact (the slide-joint world).
  virtual void calibrateForceFrame(double /*angle*/) {}
  /// The damper's gain B: a head-on push at speed v reads about B v newtons.
  virtual double gain() const = 0;
  /// Seconds the robot's velocity takes to settle on a new commanded velocity (within a
  /// fraction of a percent of |v*|); sticking is not sensed sooner after the command changes.
  /// 0: at once (the slide-joint world's damper settles in a few milliseconds, inside the
  /// speed filter's 10 ms).
  virtual double responseTime() const { return 0.0; }
  /// The camera's 1-D image: the latest frame delivered to the controller, read into
  /// `image`; `with_robot` false: a frame with the robot hidden (for the features' images).
  /// Returns the frame's exposure time.
  virtual double senseLine(LineImage& image, bool with_robot = true) = 0;
  /// Pixels of that image (the executor's camera model has as many).
  virtual int linePixels() const = 0;
  /// The controller's model of the camera in this trial, scene coordinates, linePixels()
  /// cells; nothing: the scene's camera is exact.
  virtual std::optional<Camera2D> cameraModel() const { return std::nullopt; }
  /// Whether the executor may roll the world back to a saved state to localise a visual
  /// event between frames (a simulator's privilege; a world with camera latency and an
  /// arm's controller state does not allow it, and predicts the event from frames instead).
  virtual bool rewindable() const { return false; }
  /// What the world measured out of the executor's sight during the current trial, as
  /// (name, value) pairs for the results (the PUMA: out-of-plane drift, damped least
  /// squares, frames); nothing in a world without any.
  virtual std::vector<std::pair<std::string, double>> trialFigures() const { return {}; }
  virtual void saveState() {}
  virtual void restoreState() {}
};

}  // namespace viscon::physics
