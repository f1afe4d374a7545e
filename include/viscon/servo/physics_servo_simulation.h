// A servo law on the PUMA 560 in MuJoCo, watched by a rendered camera through the vision
// pipeline (DESIGN §5, §7): the physics counterpart of control's ServoSimulation.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "viscon/camera/camera.h"
#include "viscon/control/servo_law.h"
#include "viscon/control/servo_simulation.h"
#include "viscon/physics/puma_world.h"
#include "viscon/robot/dh_chain.h"
#include "viscon/vision/marker_extractor.h"

namespace viscon {

/// One rendered camera frame and what the vision pipeline made of it.
struct RenderedFrame {
  long index = 0;   ///< frame counter (0 = the first exposure)
  double time = 0;  ///< exposure time, seconds
  const physics::Frame* frame = nullptr;
  vision::MarkerResult marker;     ///< P̂'s marker as extracted
  Vec2 true_pixel = Vec2::Zero();  ///< exact image of the true P̂ (for analysis only)
};

/// Rates, latency and the world of a physics servo simulation.
struct PhysicsServoOptions {
  double servo_rate = 1000.0;       ///< joint loop, Hz (> 0); MuJoCo steps options.world.timestep
  double camera_rate = 30.0;        ///< rendered frames per second (> 0, <= servo_rate)
  int latency_frames = 1;           ///< a frame exposed at t reaches the law at t + latency/rate
  double duration = 5.0;            ///< time limit, seconds (> 0)
  bool record_trace = true;         ///< one TraceSample per servo tick
  physics::PumaWorldOptions world;  ///< work cell, marker, joint servo, image size
  vision::MarkerOptions marker;     ///< how P̂'s marker is extracted (red by default)
  double marker_search_px = 40;     ///< look near the last detection first (0: whole image)
  /// Called with every rendered frame (e.g. to write it out); may be empty.
  std::function<void(const RenderedFrame&)> on_frame;

  bool isValid(std::string* why = nullptr) const;
};

/// Figures of the vision side of the last run.
struct VisionRunStats {
  long rendered = 0;             ///< frames rendered
  long marker_lost = 0;          ///< frames without a usable marker centroid
  double render_seconds = 0;     ///< wall time spent rendering
  double extract_seconds = 0;    ///< wall time spent extracting the marker
  double extraction_max_px = 0;  ///< max |extracted − exact image of the true P̂|
  double extraction_rms_px = 0;  ///< its RMS over the frames
};

/// Runs a ServoLaw on the PUMA 560 simulated by MuJoCo (physics::PumaWorld). The *true*
/// arm and camera live here; the law sees only ServoInput:
/// - joints: MuJoCo's joint positions (exact encoders);
/// - camera: every 1/camera_rate s the true camera is rendered offscreen and P̂'s red
///   marker is extracted (vision::extractMarker, sub-pixel centroid); the measurement is
///   delivered latency_frames frames later, stamped with its exposure time and the joints
///   then; the law always gets the latest delivered frame (asynchronous correction); a
///   frame without the marker is an invalid measurement;
/// - contact: the normal force between the tool tip and the table or block, from MuJoCo's
///   contacts.
/// The law's q̇ is held over each servo tick: the joint servo's target q_ref advances by
/// q̇ dt (interpolated over the MuJoCo steps of the tick) with q̇ as feed-forward rate. A
/// tick whose target would leave the joint limits stops the run (kJointLimit). The trace
/// records MuJoCo's true state. Not thread-safe (one MuJoCo state).
class PhysicsServoSimulation {
 public:
  /// Builds the MuJoCo work cell for `arm` and `camera` (InputError on invalid options,
  /// from physics::pumaMjcf, or when offscreen rendering is unavailable at run time).
  PhysicsServoSimulation(DhChain arm, Camera camera, const PhysicsServoOptions& options = {});
  ~PhysicsServoSimulation();

  const DhChain& arm() const { return arm_; }
  const Camera& camera() const { return camera_; }
  const PhysicsServoOptions& options() const { return options_; }
  physics::PumaWorld& world() { return *world_; }

  /// Puts the arm at rest at q0 (inside the limits: InputError otherwise) and renders the
  /// frame the camera sees there: the view the controller's set-up (edges, goal) is
  /// extracted from. Valid until the next call.
  const physics::Frame& look(const JointVector& q0);

  /// Runs `law` from rest at q0.
  SimulationResult run(ServoLaw& law, const JointVector& q0);

  /// The vision figures of the last run().
  const VisionRunStats& visionStats() const { return stats_; }

 private:
  DhChain arm_;
  Camera camera_;
  PhysicsServoOptions options_;
  std::unique_ptr<physics::PumaWorld> world_;
  std::unique_ptr<physics::Frame> frame_;
  VisionRunStats stats_;
};

}  // namespace viscon
