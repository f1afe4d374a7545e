// Internal: one run of a servo task (runServoTask), in four parts, each in its own file:
// - set-up (servo_setup.cpp): the true arm and the controller's model, the feature, the
//   start joints, the table plane and the true goal Ĝ;
// - observation (servo_observation.cpp): what the controller sees before the motion — P̂'s
//   marker, the feature's image line, the goal mark — exactly (kinematic world) or
//   extracted from a rendered frame (physics world);
// - the law factory (servo_law_factory.cpp): the task's law built on the observation;
// - evaluators (servo_evaluators.cpp): the runs of the law and the task's own check —
//   tracking (Type I, Type II), the localised crossing (guarded stop), convergence from
//   many starts (vision + force).
// servo_runner.cpp runs a law in the chosen world and keeps the report's running figures.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viscon/control/contact_plane.h"
#include "viscon/control/perturbed_model.h"
#include "viscon/control/servo_law.h"
#include "viscon/control/vision_force_law.h"
#include "viscon/control/visual_guarded_stop.h"
#include "viscon/robot/puma560.h"
#include "viscon/servo/physics_servo_simulation.h"
#include "viscon/servo/servo_task.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon::servo_detail {

using Clock = std::chrono::steady_clock;

/// Joints that put the true P̂ (`point_in_tool`) at `target`, by damped Newton steps from
/// `q`; nothing when the residual stays above 1e-6 m (out of reach) or the result leaves
/// the joint limits. `residual`: the last distance from the target, metres.
std::optional<JointVector> solvePoint(const DhChain& arm, const Vec3& point_in_tool,
                                      const Vec3& target, JointVector q, double* residual);

/// The physics servo simulation's rates, latency, duration and work cell from `task`.
PhysicsServoOptions physicsServoOptions(const ServoTask& task);

/// `r` with its outcome and message set.
ServoReport failed(ServoReport r, ServoOutcome outcome, std::string message);

/// The image measurements the controller's set-up needs, observed before the motion
/// (pixels).
struct Observation {
  bool ok = true;
  std::string why;             ///< !ok: what could not be seen
  Vec2 marker = Vec2::Zero();  ///< P̂'s image at the start
  Vec2 edge_from = Vec2::Zero(), edge_to = Vec2::Zero();  ///< the feature's image line
  std::vector<Vec2> edge_points;  ///< physics world: the extracted edge samples
  Vec2 goal = Vec2::Zero();       ///< the goal mark's image, when asked for
};

/// What the set-up fixes: the true arm, the controller's wrong model of arm and camera, the
/// start joints, the feature (Type I, Type II, guarded stop) and the table plane with the
/// true goal Ĝ on it (vision + force).
struct ServoSetup {
  /// The PUMA 560 and the controller's model of it and of the task's camera.
  explicit ServoSetup(const ServoTask& task);

  DhChain arm = puma560::model();
  PerturbedModel model;
  JointVector q0 = JointVector::Zero();
  std::optional<physics::CellEdge> edge;
  std::optional<VisualSurface> truth;  ///< the true edge's surface (oracle)
  ContactPlane plane;                  ///< the plane P̂ moves in on the table
  Vec3 goal_true = Vec3::Zero();       ///< Ĝ: true ray through the goal mark ∩ plane
};

/// The controller's model for `task`: the true arm and camera when model_seed is 0, else
/// perturbedModel with the task's error bounds.
PerturbedModel controllerModel(const ServoTask& task, const DhChain& arm, std::uint64_t seed);

/// The task's law on the observed feature (Type I, Type II, guarded stop), with correction
/// gain `gain` (0: open loop).
std::unique_ptr<ServoLaw> makeImageLaw(const ServoTask& task, const PerturbedModel& model,
                                       const VisualSurface& observed, const Observation& ob,
                                       double gain);
/// Type II's image target: the start image projected onto the observed line (pixels);
/// nothing for the other laws.
std::optional<Vec2> typeTwoTarget(const ServoTask& task, const Camera& model_camera,
                                  const VisualSurface& observed, const Observation& ob);
/// Vision + force from start `n` (its model drawn from model_seed + n mod 10) with nominal
/// velocity `nominal` (m/s), toward the observed goal image `goal_px`.
std::unique_ptr<VisionForceLaw> makeVisionForceLaw(const ServoTask& task, const ServoSetup& su,
                                                   int n, const Vec3& nominal,
                                                   const Vec2& goal_px);

/// One task run: set-up, observation, law, runs and check, filling one ServoReport.
class TaskRun {
 public:
  TaskRun(const ServoTask& task, const ServoRunOptions& options, Clock::time_point start);
  ServoReport run();

 private:
  // servo_setup.cpp
  bool setUp();  // false: report_ says why (unreachable start, feature out of view)
  bool setUpFeature(Vec3& start_point, bool& have_point);
  void setUpPlane();
  bool setUpJoints(const Vec3& start_point, bool have_point);
  void startWorld();
  // servo_observation.cpp
  Observation observe(const JointVector& q, bool want_goal);
  Observation observeExact(const JointVector& q) const;
  Observation observeRendered(const JointVector& q, bool want_goal);
  VisualSurface observedSurface(const Observation& ob) const;
  // servo_runner.cpp
  SimulationResult runLaw(ServoLaw& law, const JointVector& q0, bool write_frames,
                          const std::optional<ContactPlane>& table, const Observation& ob,
                          std::optional<Vec2> target);
  std::function<void(const RenderedFrame&)> frameWriter(const Observation& ob,
                                                        std::optional<Vec2> target) const;
  void account(const SimulationResult& r);
  ServoReport finish(ServoReport r) const;
  // servo_evaluators.cpp
  ServoReport evaluateVisionForce();
  bool runVisionForceStart(int n, const JointVector& q_goal, double angle, double radius,
                           double heading, const Observation& goal_view,
                           std::string& first_failure);
  ServoReport evaluateImageLaw();
  ServoReport evaluateGuardedStop(const VisualGuardedStop& guard, const SimulationResult& r);
  ErrorStats trackingErrors(const SimulationResult& r, const std::optional<Vec2>& target) const;

  const ServoTask& task_;
  const ServoRunOptions& options_;
  Clock::time_point start_;
  const Camera& cam_;
  ServoReport report_;
  ServoSetup su_;
  std::unique_ptr<PhysicsServoSimulation> psim_;
};

/// Whether the run's status is kLawDone; otherwise `rep`'s outcome and message say why.
bool statusOutcome(const SimulationResult& r, ServoReport& rep);
/// Max, RMS and last value of v.
ErrorStats statsOf(const std::vector<double>& v);
/// The true P̂'s path length over the trace, metres.
double pathLength(const SimulationResult& r);

}  // namespace viscon::servo_detail
