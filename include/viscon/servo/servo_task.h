// PUMA 560 visual servo tasks (paper §3–5): their description, the task file reader and the
// runner behind `viscon servo` (docs/SERVO_TASKS.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/control/perturbed_model.h"
#include "viscon/control/servo_simulation.h"
#include "viscon/physics/puma_world.h"

namespace viscon {

/// The servo law a task runs.
enum class ServoLawKind { kTypeOne, kTypeTwo, kGuardedStop, kVisionForce };
std::string_view toString(ServoLawKind kind);

/// Where the true arm lives: the kinematic ServoSimulation (exact projection with noise and
/// rounding) or MuJoCo with rendered frames and the vision pipeline.
enum class ServoWorld { kKinematic, kPhysics };
std::string_view toString(ServoWorld world);

/// Where P̂ starts: explicit joints, a point (joints by inverse kinematics of the true arm
/// from `seed_joints`), or a point on the feature's visual constraint surface:
/// X(tau) + standoff (c − X(tau))/|c − X(tau)| + shift (c the true camera centre).
struct ServoStart {
  JointVector seed_joints = JointVector::Zero();  ///< radians
  std::optional<JointVector> joints;
  std::optional<Vec3> point;
  bool on_surface = false;
  double tau = 0.5;
  double standoff = 0.25;  ///< metres toward the camera from the feature
  Vec3 shift = Vec3::Zero();
};

/// A servo task (docs/SERVO_TASKS.md). Lengths in metres, angles in radians, world frame =
/// the arm's base frame.
struct ServoTask {
  std::string name = "servo";
  ServoLawKind law = ServoLawKind::kTypeOne;
  Camera camera = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(),
                                 0.008, Sensor::fromSize(0.0064, 0.0048, 640, 480));
  Vec3 point_in_tool = Vec3(0, 0, 0.1);
  double marker_radius = 0.008;
  physics::WorkCell cell;
  std::string feature = "block_px";  ///< a WorkCell edge name (not used by vision_force)
  ServoStart start;

  // Motion.
  double speed = 0.05;               ///< m/s: Type I along the feature, Type II (> 0 toward camera)
  double tau_end = 0.9;              ///< Type I: done when the image reaches this τ
  double travel = 0.1;               ///< Type II: done after this change of depth (m)
  Vec3 velocity = Vec3(0, 0.04, 0);  ///< guarded stop: v*, m/s
  double nominal_speed = 0.03;       ///< vision+force: |v*| in a random direction per start
  int starts = 1;                    ///< vision+force: number of random starts on the table
  double start_radius_min = 0.03;    ///< vision+force: start distance from Ĝ range, metres
  double start_radius_max = 0.12;
  std::uint64_t start_seed = 1;
  double desired_force = 2.0;  ///< vision+force f_d, newtons
  double converged_px = 0.3;   ///< vision+force: done within this image distance
  double tolerance = 0.0015;   ///< vision+force: success when |P̂ − Ĝ| < this (m)

  // Controller model and loop.
  std::uint64_t model_seed = 1;  ///< 0: the controller's model is exact
  PerturbationOptions model_error;
  double gain = 10.0;  ///< k of the correction, 1/s
  double servo_rate = 1000.0;
  double camera_rate = 30.0;
  int latency_frames = 1;
  double duration = 6.0;
  double noise_px = 0.2;                   ///< kinematic world: image noise before rounding
  double quantisation_px = 0.1;            ///< kinematic world: rounding of the image
  bool compare_without_correction = true;  ///< also run with gain 0 and report the drift

  /// Highest servo.rate, Hz.
  static constexpr double kMaxServoRate = 100000.0;
  /// Most servo ticks in one run (servo.duration × servo.rate): every tick keeps a trace
  /// sample, so this bounds a run's memory (e.g. 2000 s at 1 kHz).
  static constexpr double kMaxServoTicks = 2e6;

  /// Throws InputError naming the field unless every value is valid.
  void validate() const;
};

/// Reads a task file (YAML, docs/SERVO_TASKS.md). Throws InputError naming the file and
/// the key for a missing, mistyped, out-of-range or unknown key, or a malformed file.
ServoTask readServoTask(const std::string& path);
/// The same from YAML text; `what` names it in messages.
ServoTask parseServoTask(const std::string& yaml, const std::string& what);

/// Why a task run ended, as a whole.
enum class ServoOutcome {
  kSuccess,      ///< the law finished and the task's own check held
  kFailed,       ///< the law finished but the check failed (tracking, convergence, crossing)
  kNoImage,      ///< the marker or a feature could not be seen (out of view, occluded)
  kDegenerate,   ///< ill-posed from this camera (e.g. the plane through the camera centre)
  kUnreachable,  ///< the start is out of reach, outside the joint limits, or a joint limit
                 ///< stopped the motion
  kTimeLimit,    ///< the law did not finish in time
};
std::string_view toString(ServoOutcome outcome);

/// Max and RMS of a tracked quantity.
struct ErrorStats {
  double max = 0, rms = 0, final = 0;
};

/// The figures of one task run.
struct ServoReport {
  std::string task;
  ServoLawKind law = ServoLawKind::kTypeOne;
  ServoWorld world = ServoWorld::kKinematic;
  ServoOutcome outcome = ServoOutcome::kSuccess;
  std::string message;                                     ///< one sentence on the outcome
  SimulationStatus status = SimulationStatus::kTimeLimit;  ///< the (first) run's status
  /// True image error, pixels: Type I the distance of the true P̂'s exact image from the
  /// true edge's image line; Type II from X'(τ₁); guarded stop at the localised crossing;
  /// vision+force |Ĝ' − P̂'| at the end.
  ErrorStats image_px;
  std::optional<ErrorStats> drift_px;  ///< the same with the correction off (gain 0)
  double travel = 0;                   ///< path length of the true P̂, metres
  double max_damping = 0;              ///< largest DLS λ commanded, m/rad
  long frames = 0;                     ///< frames delivered to the law
  double sim_time = 0;                 ///< simulated seconds (sum over runs)
  double wall_seconds = 0;             ///< wall time of the whole task
  double model_error_mm = 0;           ///< |model P̂ − true P̂| at the start, millimetres
  // Vision (physics world).
  double extraction_max_px = 0;  ///< |extracted marker − exact image| over all frames
  double extraction_rms_px = 0;
  double edge_error_px = 0;  ///< max distance of the true edge's image ends from the
                             ///< extracted line
  double render_ms = 0;      ///< mean per frame
  double extract_ms = 0;
  // Guarded stop.
  double stop_error_mm = 0;  ///< |f_true(q*) − exact crossing of the true path|
  // Vision + force.
  int starts = 0, converged = 0, away = 0;  ///< away: nominal pointing away from Ĝ
  double worst_miss_mm = 0;
  double final_force = 0;

  /// A few lines: outcome, tracking figures, drift, damping, frames, time.
  std::string summary() const;
  /// The report as JSON (format "viscon-servo/1").
  std::string json() const;
};

/// A frame to write out (physics world): its index, its pixels and the extraction on it.
struct ServoFrameOut {
  long index = 0;
  int width = 0, height = 0;
  const std::uint8_t* rgb = nullptr;
  std::optional<Vec2> marker;
  std::vector<std::pair<Vec2, Vec2>> edges;
  std::vector<Vec2> edge_points;
  std::optional<Vec2> target;
  std::string caption;
};

struct ServoRunOptions {
  ServoWorld world = ServoWorld::kPhysics;
  /// Called for every rendered frame of the first run (physics world); may be empty.
  std::function<void(const ServoFrameOut&)> on_frame;
};

/// Runs the task: builds the true arm (puma560) and camera, the controller's perturbed
/// model, the start joints, the observed feature (physics: extracted from the first rendered
/// frame; kinematic: its exact image), the law, and runs it (and again without correction
/// when asked). Expected failures are outcomes; InputError for an ill-formed task (feature
/// behind the camera, start out of reach is kUnreachable, not an exception).
ServoReport runServoTask(const ServoTask& task, const ServoRunOptions& options = {});

}  // namespace viscon
