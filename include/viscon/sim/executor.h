// The plan executor in the model world (DESIGN §7): one Monte Carlo trial of a Plan, step
// by step, using only sensed quantities to end each step, and checking after every step
// that it ended in the terminal set the planner proved for it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "viscon/planning/plan.h"
#include "viscon/scene/scene.h"
#include "viscon/sim/model_world.h"
#include "viscon/sim/prepared_plan.h"

namespace viscon {

/// How the errors of a trial are drawn. Every error is drawn inside the scene's bounds
/// times `inflate` (DESIGN §7; K > 1 for stress runs that must produce reported failures).
struct ExecutorOptions {
  /// K: multiplies every error bound — start radius ρ, control cone θ, position sensing ε,
  /// force-normal error δ and visual_px. Finite, > 0; K θ must stay below 90°.
  double inflate = 1.0;
  /// Safety caps for each step's run in the model world (record_path is set per trial).
  RunOptions run;

  bool isValid(std::string* why = nullptr) const;
};

/// Why a trial failed. Every failure is detected: a step that ends anywhere but in its
/// expected set stops the trial.
enum class FailureReason {
  kStartNotFree,     ///< the start drawn in the (inflated) start ball is not free space
  kOutsideExpected,  ///< the step's predicate fired outside the step's expected set
  kBounds,           ///< the robot touched the workspace bounds
  kStuck,            ///< it stuck while its predicate does not watch sticking
  kBudget,           ///< RunOptions::max_events or max_time ran out
  kMissedGoal,       ///< the last step ended in its expected set but not in the scene goal
  kLostContact,      ///< vision + force: no contact to keep, or the contact turned convex
  kOutOfView,        ///< vision + force: P̂ left the camera's field of view
};
/// A stable snake_case code for files: "start_not_free", "outside_expected", "bounds",
/// "stuck", "budget", "missed_goal", "lost_contact", "out_of_view".
std::string_view toString(FailureReason reason);

/// The outcome of one trial.
/// One sample of a physics trial's trace: ground truth beside what the executor sensed.
struct TracePoint {
  double time = 0.0;               ///< simulated seconds since the trial's start
  int step = 0;                    ///< the step running, 1-based (0: the start)
  Vec2 position = Vec2::Zero();    ///< true configuration (scene units)
  Vec2 sensed = Vec2::Zero();      ///< sensed position: the world's reading + the step's error
  Vec2 force = Vec2::Zero();       ///< the force sensor's in-plane reading, newtons (unfiltered)
};

struct TrialResult {
  bool success = false;
  /// On failure: the step that failed (1-based, as the plan lists it) and why.
  int step = 0;
  FailureReason reason = FailureReason::kOutsideExpected;
  Vec2 point = Vec2::Zero();   ///< true configuration where the trial ended (or failed)
  Vec2 sensed = Vec2::Zero();  ///< sensed position there: point + a position error ≤ K ε
  std::string detail;          ///< failures only: one sentence with what was sensed
  /// With recording: the true positions visited, all steps in order, and where each step
  /// that ran ended (the failed one included).
  std::vector<Vec2> path;
  std::vector<Vec2> step_ends;
  /// With tracing (physics worlds): samples every PhysicsOptions::trace_period of simulated
  /// time, one where each step ends, and the last at the trial's end (its `point`).
  std::vector<TracePoint> trace;
  /// Physics worlds: ExecutionWorld::trialFigures() at the trial's end.
  std::vector<std::pair<std::string, double>> figures;

  /// Marks the trial failed at `step` for `reason`, at the true configuration `at` sensed
  /// as `sensed_at`, with one sentence of what was sensed; returns the result so far.
  TrialResult failed(int failed_step, FailureReason why, const Vec2& at, const Vec2& sensed_at,
                     std::string what) {
    success = false;
    step = failed_step;
    reason = why;
    point = at;
    sensed = sensed_at;
    detail = std::move(what);
    return *this;
  }
};

/// The errors of one step run on its own (Executor::runStep): what a trial draws for the
/// step, chosen by the caller (e.g. at the extremes of their bounds, for exhaustive checks).
struct StepErrors {
  /// The velocity policy of a move step (a kMove action; reset() before the run); nullptr:
  /// the commanded direction throughout (s = 0).
  VelocityPolicy* policy = nullptr;
  /// The force sensor of a contact step with a sensed-normal condition; nullptr: exact.
  NormalSensor* normal_sensor = nullptr;
  /// The sensed-position error e, constant over the step (|e| ≤ K ε): a position step
  /// watches "x + e ∈ Q".
  Vec2 position = Vec2::Zero();
  /// The image error η, pixels (|η| ≤ K visual_px): a crossing's offset, a Type II servo's
  /// end offset η1, or vision + force's error at the goal's image.
  double image_px = 0.0;
  /// Vision + force: the force controller's tilt into the edge, radians, in [0, K θ].
  double tilt = 0.0;
};

/// A Plan prepared for trials in the model world of its Scene: its PreparedPlan (the
/// checks, steps and terminal sets every world shares) and the model world's motions.
/// Immutable once built; trials may run in parallel (runTrial is const and thread-safe).
///
/// Error models, all drawn from one generator seeded per trial (DESIGN §7), each bound
/// multiplied by K = options.inflate:
/// - start: uniform in the disc of radius Kρ around c*_init (20 % on its rim);
/// - control (kMove steps): a ConePolicy inside the cone Kθ per step (sim/cone_policy.h,
///   its mix: a constant direction, a cone extreme, a switching adversary between the
///   extremes (1–4 switches), random piecewise-constant directions, or a reactive adversary
///   that pushes into every contact: it sticks wherever sticking is possible), over the
///   length scale of the bounds' diagonal;
/// - position sensing (StopOn::kRegion): sensed = true + e, e uniform in the disc of radius
///   Kε (30 % on its rim), constant over the step; the predicate "sensed ∈ Q" is watched
///   exactly as "true ∈ Q − e";
/// - force sensing (StopOn::kContact with a normal condition): at every contact event the
///   sensed normal is the true one (at a vertex one in the cone of its edges' normals)
///   rotated by an angle in [−Kδ, Kδ] (30 % at an extreme);
/// - vision (StopOn::kCrossing): the image of P̂ is measured with an error η ∈ [−K, K] ·
///   visual_px pixels (30 % at an extreme), constant over the step, so the sensed image
///   crosses the feature's image exactly where the true configuration crosses the projection
///   ray at image offset η: a witness segment inside the resolution band, located exactly by
///   the event-driven world (never late). Where that ray is hidden behind an obstacle but
///   the feature's own ray is not (beyond an occluding feature such as a rim corner, one side
///   of the band is hidden), P̂ vanishes or appears at the feature's image as it crosses the
///   feature's ray, and that is the crossing;
/// - Type II (kAlongSurface): the servo holds the image of P̂ inside the band — P̂ moves on
///   the straight line from the step's start (image offset η0, the crossing's error) to
///   where the projection ray at a drawn offset η1 ∈ [−K, K] · visual_px first meets the
///   free-space boundary, so its image offset stays between η0 and η1; it stops at the first
///   contact;
/// - goal-driven vision + force (kVisualCompliant, paper §5): the servo keeps the contact and
///   slides along the contact edges, across concave corners, toward the goal centre's image,
///   and stops (the stick predicate) where the sensed image error vanishes: where the true
///   image is the goal's minus an error η ∈ [−K, K] · visual_px pixels. Its force controller
///   commands the edge's tangent tilted into the edge by up to Kθ; with friction it sticks at
///   once if that tilt reaches 90° − atan μ. A convex corner (contact lost) or P̂ leaving the
///   field of view is a failure.
/// - release (StopOn::kRelease): the step ends at the lift-off point itself, where the
///   damper leaves the C-obstacle boundary after a contact in this step (MotionTask); the
///   cone's policies apply as for any move, and a reactive one that pushes into every
///   contact makes it stick wherever sticking is possible (a failure: the step never ends).
/// Sticking, contact and its loss are sensed exactly (the force sensor sees them).
///
/// The check after each step is the simulator's ground truth (the true configuration)
/// against the terminal set the planner proved for the step (PreparedPlan::inTerminalSet);
/// the last step must also end in the scene goal.
class Executor {
 public:
  /// Throws InputError on invalid options or when the plan cannot run against this scene
  /// (PreparedPlan's constructor says when). Building costs one makeProblem(scene) (the
  /// C-space) and a few exact set operations per step.
  Executor(const Scene& scene, const Plan& plan, const ExecutorOptions& options = {});
  ~Executor();
  Executor(Executor&&) noexcept;
  Executor& operator=(Executor&&) noexcept;

  /// Runs trial `trial` of the run seeded `seed`: its generator is seeded with
  /// trialSeed(seed, trial), so a trial's result does not depend on which thread runs it
  /// or in which order. `record_path` keeps TrialResult::path and step_ends.
  TrialResult runTrial(std::uint64_t seed, std::uint64_t trial, bool record_path = false) const;

  /// Runs step `step` (0-based) alone from the true configuration `x` with the given
  /// errors, and applies runTrial's check to where it ends: success iff the step's predicate
  /// fired inside its terminal set (inTerminalSet; the scene goal is not tested). On failure
  /// `step`, `reason` and `detail` say why, as in runTrial. `contact`: the contact x lies on
  /// when known (a point computed on a rounded edge need not lie on it exactly), else x is
  /// located exactly. TrialResult::point is where the step ended (or failed).
  TrialResult runStep(int step, const Vec2& x, const StepErrors& errors,
                      std::optional<Contact> contact = std::nullopt,
                      bool record_path = false) const;

  /// The seed of trial `trial` of a run seeded `seed` (a 64-bit hash of both).
  static std::uint64_t trialSeed(std::uint64_t seed, std::uint64_t trial);

  /// The checks runTrial applies (prepared()'s, here for executors in other worlds):
  /// is x in the terminal set of step `step` (0-based; PreparedPlan), with every
  /// tolerance widened by `slack` metres? Its distance from that set; is x in the scene goal?
  bool inTerminalSet(int step, const Vec2& x, double slack = 0.0) const;
  double distanceToTerminalSet(int step, const Vec2& x) const;
  bool inGoal(const Vec2& x, double slack = 0.0) const;
  /// The start ball's centre c*_init (configuration coordinates) and the inflated radius.
  Vec2 startCentre() const;
  double startRadius() const;

  const Scene& scene() const;
  const Plan& plan() const;
  const ExecutorOptions& options() const;
  /// The model world the trials run in.
  const ModelWorld& world() const;
  /// The plan as every world runs it: its steps, error bounds and terminal sets.
  const PreparedPlan& prepared() const;

  struct Impl;  // the model world's motions and image model (implementation only)

 private:
  std::unique_ptr<const Impl> impl_;
};

}  // namespace viscon
