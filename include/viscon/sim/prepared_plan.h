// A plan prepared for execution in any world (DESIGN §7): checked against its scene once,
// its steps classified by how they run and described in words, its error bounds inflated,
// and the terminal sets the planner proved for its steps, against which every world's
// executor checks where each step ended. Nothing here depends on a world: the model world's
// executor (sim/executor.h), the physics worlds' (physics/physics_executor.h) and the plan's
// text (apps/viscon/plan_text.h) share it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viscon/planning/motion.h"
#include "viscon/planning/plan.h"
#include "viscon/planning/planning_problem.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// The action in words: "move v* = (x, y)", "Type II along surface A away from the camera",
/// "goal-driven vision + force: keep the contact, drive P̂'s image to the goal's".
std::string describeAction(const PlanStep& step);
/// The termination predicate in words: "first contact", "contact with sensed normal (x, y)",
/// "sticking", "crossing visual surface A", "sensed position in a region", "contact is lost".
std::string describeTermination(const PlanStep& step);

/// How a prepared step runs: one step runner per kind.
enum class StepKind {
  kContact,      ///< guarded move until (a sensed-normal) contact
  kStick,        ///< guarded move until sticking
  kCrossing,     ///< guarded move until a visual crossing of a surface
  kRegion,       ///< guarded move until the sensed position is in a region
  kRelease,      ///< move until contact is lost (lift-off)
  kAlong,        ///< Type II along a visual surface, until contact
  kVisionForce,  ///< goal-driven vision + force, until sticking at the goal's image
};

/// Whether a step of this kind senses images (a crossing, Type II, vision + force).
bool usesImages(StepKind kind);

/// A trial's error bounds: the scene's, each multiplied by the inflation K.
struct TrialErrorBounds {
  double inflate = 1.0;          ///< K
  double start_radius = 0.0;     ///< K ρ, configuration units
  double cone_half_angle = 0.0;  ///< K θ, radians (< π/2)
  double position = 0.0;         ///< K ε, position sensing
  double normal = 0.0;           ///< K δ, force-normal sensing, radians
  double visual_px = 0.0;        ///< K visual_px, pixels
};

/// One step of the plan as every world runs it.
struct PreparedStep {
  StepKind kind = StepKind::kContact;
  int number = 1;    ///< 1-based, as the plan lists it
  std::string name;  ///< "step k (ACTION, until TERMINATION)", for messages
  /// The commanded velocity v*, the inflated cone K θ and the scene's friction μ (validated
  /// for guarded moves; Type II and vision + force steer themselves).
  MotionModel motion;
  /// kContact, kStick, kRegion, kRelease: the predicate (sensed-normal condition, region Q).
  Termination termination;
  int feature = -1;            ///< kCrossing, kAlong: index in problem().surfaces
  bool toward_camera = false;  ///< kAlong
  Vec2 target = Vec2::Zero();  ///< kVisionForce: the centre of the goal segment
  double band = 0.0;           ///< kCrossing: the surface's band half-width w (K = 1)
};

/// A Plan checked against its Scene and prepared for trials in any world. Immutable;
/// queries are thread-safe.
///
/// Terminal sets (DESIGN §6, §7; ground truth is checked against them after each step): for
/// steps that end on contact or stick (Type II and vision + force included) within
/// tolerance() of the step's expected segments (or in its expected region); for visual
/// steps within 2 w of the expected segments along and across them (w: the surface's band
/// half-width at K = 1), or in the next step's preimage when a move follows; for position
/// steps in the expected region or within ε of the sensed region Q (Q = P ⊖ ε fires
/// somewhere in Q ⊕ ε ⊆ P); for release steps in the expected region. The last step must
/// also end in the scene goal (inGoal).
class PreparedPlan {
 public:
  /// Throws InputError when the plan cannot run against this scene: a plan for another
  /// scene (names differ), a plan whose status is not "found" or that has no steps, an
  /// inflation that is not finite and > 0 or that takes K θ to 90°, a step naming a surface
  /// the scene lacks (or one out of the camera's view, or a scene without a camera), a step
  /// with no expected set (a release step: no expected region), a step using force, vision
  /// or position sensing that the plan's sensing does not list, a Type II step not ending
  /// on contact, a vision + force step not ending on stick in expected segments or whose
  /// goal is out of view, a move with an invalid velocity. Costs one makeProblem(scene) and
  /// a few exact set operations per step.
  PreparedPlan(const Scene& scene, const Plan& plan, double inflate = 1.0);
  ~PreparedPlan();
  PreparedPlan(PreparedPlan&&) noexcept;
  PreparedPlan& operator=(PreparedPlan&&) noexcept;

  const Scene& scene() const;
  const Plan& plan() const;
  /// The planning problem of the scene (C-space, surfaces, goal, error bounds at K = 1).
  const PlanningProblem& problem() const;
  const TrialErrorBounds& errors() const;
  const std::vector<PreparedStep>& steps() const;
  /// The diagonal of the configuration space's bounds, and 1e-7 of it: the terminal sets'
  /// length tolerance.
  double diagonal() const;
  double tolerance() const;
  /// The start ball's centre c*_init (configuration coordinates) and its radius K ρ.
  Vec2 startCentre() const;
  double startRadius() const;

  /// Is x in the terminal set of step `step` (0-based; class comment), with every tolerance
  /// widened by `slack` (configuration units)? Precondition: 0 ≤ step < steps().size().
  bool inTerminalSet(int step, const Vec2& x, double slack = 0.0) const;
  /// x's distance from step `step`'s expected set (segments or region; 0 inside).
  double distanceToTerminalSet(int step, const Vec2& x) const;
  /// Is x in the scene goal, within tolerance() + slack?
  bool inGoal(const Vec2& x, double slack = 0.0) const;

  struct Impl;  // the terminal sets as exact rings (implementation only)

 private:
  std::unique_ptr<const Impl> impl_;
};

}  // namespace viscon
