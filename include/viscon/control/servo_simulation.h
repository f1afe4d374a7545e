// A kinematic simulation of a servo law on an arm watched by a fixed camera.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/control/contact_plane.h"
#include "viscon/control/servo_law.h"
#include "viscon/robot/dh_chain.h"

namespace viscon {

/// Rates, latency, image quality and the environment of a simulation.
struct SimulationOptions {
  double servo_rate = 1000.0;    ///< joint loop, Hz (> 0)
  double camera_rate = 50.0;     ///< frames per second (> 0, <= servo_rate)
  int latency_frames = 1;        ///< a frame exposed at t is delivered at t + latency/rate (>= 0)
  double quantisation_px = 1.0;  ///< the image of P̂ is rounded to this step (px, 0 = off)
  double noise_px = 0.0;         ///< Gaussian noise on (u, v) before rounding (px, >= 0)
  std::uint64_t seed = 1;        ///< noise seed
  double duration = 5.0;         ///< time limit, seconds (> 0)
  std::optional<ContactPlane> table;  ///< a physical plane P̂ may touch
  double table_stiffness = 2e4;       ///< N/m: sensed force = stiffness × penetration (> 0)
  bool record_trace = true;           ///< keep one TraceSample per servo tick

  bool isValid(std::string* why = nullptr) const;
};

/// Why a run stopped.
enum class SimulationStatus {
  kLawDone,     ///< the law's termination condition fired
  kTimeLimit,   ///< options.duration elapsed
  kJointLimit,  ///< the true arm reached a joint limit (it is stopped there)
  kNoImage,     ///< the law lost the image of P̂
  kDegenerate,  ///< the law found its task degenerate
};

std::string_view toString(SimulationStatus status);

/// The true state at one servo tick (recorded for analysis, never shown to the law).
struct TraceSample {
  double time = 0;
  JointVector q = JointVector::Zero();  ///< true joints, radians
  Vec3 point = Vec3::Zero();            ///< true P̂, world metres
  Projection image;                     ///< exact image of the true P̂ (true camera)
  double normal_force = 0;              ///< simulated contact force, newtons
  double image_error_px = 0;            ///< what the law reported correcting, pixels
  double damping = 0;                   ///< DLS λ of the command
};

/// The outcome of a run.
struct SimulationResult {
  SimulationStatus status = SimulationStatus::kTimeLimit;
  double time = 0;                      ///< seconds simulated
  JointVector q = JointVector::Zero();  ///< final true joints
  Vec3 point = Vec3::Zero();            ///< final true P̂
  int joint = -1;                       ///< 0-based joint at its limit (kJointLimit), or −1
  long frames = 0;                      ///< frames delivered to the law
  long ticks = 0;                       ///< servo ticks run
  double max_damping = 0;               ///< largest DLS λ commanded
  std::vector<TraceSample> trace;       ///< one per tick when options.record_trace

  /// One line: status, time, ticks, frames, final P̂.
  std::string briefReport() const;
};

/// Frames on their way from the camera to the controller, shared by the servo simulations
/// (this kinematic one and the MuJoCo one, servo/physics_servo_simulation.h): a frame is
/// exposed every `frame_period` seconds and reaches the controller `latency` seconds after
/// its exposure. At most 18 frames in flight (latency ≤ 16 frames); no heap allocation.
class FrameQueue {
 public:
  FrameQueue(double frame_period, double latency) : period_(frame_period), latency_(latency) {}
  /// Whether the next frame is to be exposed at time t.
  bool due(double t) const { return t + 1e-12 >= static_cast<double>(exposed_) * period_; }
  /// Exposes the due frame with the joints q then: stamps it (capture time, q, index) and
  /// returns its measurement, not yet valid, for the caller to fill in (valid, pixel).
  ImageMeasurement& expose(const JointVector& q);
  /// Hands every frame that has arrived by time t to `latest` (the newest wins); returns
  /// how many arrived.
  int deliver(double t, ImageMeasurement& latest);
  long exposed() const { return exposed_; }

 private:
  struct Pending {
    double available = 0;
    ImageMeasurement measurement;
  };
  std::array<Pending, 18> ring_{};
  std::size_t head_ = 0, count_ = 0;
  long exposed_ = 0;
  double period_, latency_;
};

/// The bookkeeping of one servo tick, shared by the servo simulations: the largest damping,
/// the trace sample (when `record_trace`), the time, tick, joints and P̂ of the latest tick.
/// Returns true when the run ends here: the time is up (`out_of_time`; status stays
/// kTimeLimit) or the law stopped (status from the law's).
bool recordServoTick(SimulationResult& result, bool record_trace, long tick, double t,
                     const JointVector& q, const Vec3& point, const Projection& image,
                     double normal_force, const LawCommand& cmd, bool out_of_time);

/// Runs a ServoLaw on a purely kinematic arm (DESIGN §4, §7): no dynamics, the commanded
/// joint rates are integrated exactly over each servo period (zero-order hold, so Euler is
/// exact for q). The *true* arm and camera live here; the law holds its own (perturbed)
/// models and sees only ServoInput:
/// - joints: exact encoder readings of the true arm;
/// - camera: every 1/camera_rate s the true camera projects the true P̂ (eq. 1), adds
///   Gaussian noise (noise_px), rounds to quantisation_px and delivers the frame
///   latency_frames frames later, stamped with its exposure time and the joints then; the
///   law always gets the latest delivered frame (asynchronous correction);
/// - contact (when `table` is set): penetration δ = −signedDistance(P̂) > 0 gives the
///   sensed normal force stiffness · δ (a stiff, frictionless table; the kinematic arm
///   is not stopped by it, the force law must hold it).
/// A tick that would leave the joint limits stops the arm at the limit (kJointLimit).
/// Immutable; run() may be called many times.
class ServoSimulation {
 public:
  /// Throws InputError on invalid options or a non-finite point.
  ServoSimulation(DhChain arm, Camera camera, const Vec3& point_in_tool,
                  const SimulationOptions& options = {});

  const DhChain& arm() const { return arm_; }
  const Camera& camera() const { return camera_; }
  const Vec3& pointInTool() const { return point_; }
  const SimulationOptions& options() const { return options_; }

  /// Runs `law` from the true joints q0 (which must be inside the limits: InputError).
  SimulationResult run(ServoLaw& law, const JointVector& q0) const;

  /// The true P̂ at q (world metres); for tests and set-up, never for a law.
  Vec3 truePoint(const JointVector& q) const;

 private:
  DhChain arm_;
  Camera camera_;
  Vec3 point_;
  SimulationOptions options_;
};

}  // namespace viscon
