// Plans executed in the physics world (DESIGN §7): every trial runs the plan step by step in
// MuJoCo, ends each step only on sensed quantities — the filtered contact force (contact, its
// normal, sticking, and its loss: physics/release_detector.h), the sensed position (true +
// error ≤ Kε), and the camera's rendered 1-D image read by the vision pipeline
// (viscon/sim/line_image.h) — and checks after each step, on the simulator's ground truth,
// that it ended in the terminal set the planner proved (Executor's checks, widened by the
// physics tolerance). An independent check that plans do not depend on the planner's own
// model of motion.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "viscon/physics/planar_world.h"
#include "viscon/sim/executor.h"
#include "viscon/sim/monte_carlo.h"

namespace viscon::physics {

/// How the trials run. Errors are drawn inside the scene's bounds times `inflate`.
struct PhysicsOptions {
  double inflate = 1.0;  ///< K, as ExecutorOptions::inflate
  PlanarWorldOptions world;
  /// Vision from rendered images (MuJoCo offscreen, the vision pipeline); false: the
  /// geometric shortcut (eq. 1 of the true P̂ plus an image error η ∈ [−K, K] visual_px).
  bool rendered = true;
  double camera_rate = 100.0;  ///< frames per simulated second (> 0)
  /// Servo gain of Type II and of vision + force, 1/s.
  double servo_gain = 40.0;
  /// Safety cap on simulated time per step, in units of diagonal / speed: 120 covers the
  /// slowest motion a plan relies on, sin(0.5°) of |v*| (the planner's default robust
  /// margin: a slide at the cone's extreme) across the bounds' diagonal (115). At 20,
  /// fig3's force-only slide along the table to the block, landing up to 0.6 from it, ran
  /// out of time on the arm once its force frame was calibrated (263 s at 0.87 % of |v*|).
  double max_time = 120.0;
  /// Pixels of the world's 1-D image (ExecutionWorld::linePixels); 0: the scene camera's.
  /// The executor's camera model keeps the scene camera's width and focal length, so its
  /// field of view, with this many pixels; visual_px stays in the scene camera's pixels.
  int line_pixels = 0;
  /// True: the executor's camera model is the world's camera (the goal's image is predicted
  /// from it). False (a camera whose pose is known to about 1 cm / 1°): the goal of vision +
  /// force is located relative to the measured image of the feature nearest to it.
  bool calibrated_camera = true;
  /// With calibrated_camera false: the bounds of the model's pose error seen in the plane,
  /// its centre's (scene units, ≥ 0) and its look direction's (radians, ≥ 0). The goal of
  /// vision + force is then known only to the set of poses within them that fit the frame.
  double camera_position_error = 0.0;
  double camera_angle_error = 0.0;
  /// Simulated seconds between two samples of a traced trial (TrialResult::trace), > 0; the
  /// trace also holds the instant each step ends.
  double trace_period = 0.02;
  bool isValid(std::string* why = nullptr) const;
};

/// Called on the trial's thread at a trial's start (step 0) and when each step ends, with
/// the world in that state: (trial, step 1-based, whether the step ended in its terminal set
/// (true at the start), world). For pictures (`viscon simulate --frames`).
using StepEndHook = std::function<void(std::uint64_t, int, bool, ExecutionWorld&)>;

/// A Plan prepared for trials in the physics world of its Scene. Validates the plan against
/// the scene exactly as Executor does (same InputError messages), and rejects a release step
/// whose travel bound (PlanStep::stop_travel, or kReleaseTravelFraction × the bounds'
/// diagonal when 0) is shorter than twice the robot's travel during the force filter's
/// shortest window (ReleaseDetector::kMinWindow physics steps): it could not fire within it
/// (docs/simulation.md). Trials may run in parallel: each thread builds its own MuJoCo world.
class PhysicsExecutor {
 public:
  PhysicsExecutor(const Scene& scene, const Plan& plan, const PhysicsOptions& options = {});
  ~PhysicsExecutor();

  /// Trial `trial` of the run seeded `seed` in `world` (which must be built from this
  /// executor's scene, see makeWorld()). Deterministic given (seed, trial).
  /// `record_trace`: fill TrialResult::trace; `on_step_end`: called at the start and after
  /// every step (may be null).
  TrialResult runTrial(ExecutionWorld& world, std::uint64_t seed, std::uint64_t trial,
                       bool record_path = false, bool record_trace = false,
                       const StepEndHook* on_step_end = nullptr) const;
  /// A world for this executor's scene and options (one per thread).
  PlanarWorld makeWorld() const;
  /// The tolerance added to the executor's checks: the point robot's sphere radius (its
  /// centre stops that far from a contact edge) plus 5e-4 × the bounds' diagonal (soft
  /// contacts penetrate, and the force filter reacts within a few steps).
  double slack() const;
  const Executor& model() const;
  const PhysicsOptions& options() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Monte Carlo in the physics world: `options.trials` trials over TBB worker threads (each
/// with its own world), results in the model world's format with world = "physics".
MonteCarloResults runPhysicsMonteCarlo(const PhysicsExecutor& executor,
                                       const MonteCarloOptions& options);

/// Makes one world per worker thread.
using WorldFactory = std::function<std::unique_ptr<ExecutionWorld>()>;
/// The same in the worlds `make` builds (which must be of the executor's scene), results
/// labelled `world_name`; `on_step_end` (may be empty) is called in trials 0 … keep_paths − 1.
MonteCarloResults runPhysicsMonteCarlo(const PhysicsExecutor& executor,
                                       const MonteCarloOptions& options,
                                       const WorldFactory& make, const std::string& world_name,
                                       const StepEndHook& on_step_end = {});

}  // namespace viscon::physics
