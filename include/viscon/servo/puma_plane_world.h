// A planar scene executed by the PUMA 560 (DESIGN §7, `viscon simulate --world puma`): the
// scene stands in a vertical plane of the MuJoCo work cell (Scene::puma), its obstacles
// extruded across the plane; the arm's tool carries P̂ (a red sphere); a 640×480 MuJoCo
// camera at the scene camera's place renders frames at the camera rate, delivered with
// latency; a wrist force/torque sensor reads the tool's load. The arm's controller sees only
// joints, frames and the wrist sensor, and has a wrong kinematic model and camera pose.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viscon/control/perturbed_model.h"
#include "viscon/physics/execution_world.h"
#include "viscon/physics/puma_world.h"
#include "viscon/robot/damped_least_squares.h"
#include "viscon/planning/plan.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// How the arm carries out the executor's commands. Zero means "derived" as documented.
struct PumaPlaneOptions {
  /// |v*| in scene units per second (the executor's speed); 0: 0.1 × the bounds' diagonal.
  double speed = 0;
  /// Radius of P̂'s sphere in scene units; 0: pumaMarkerRadius(scene).
  double marker_radius = 0;
  /// The admittance (generalized damper) v = v* + B⁻¹ F: B is chosen so that a head-on
  /// push at |v*| reads this force, newtons (> 0). 10 N makes B (about 130 N·s/m in the
  /// examples) larger than the joint servo's own velocity feed-forward seen at the tool
  /// (kv/ℓ², about 120 N·s/m), so the path commanded speed → sensed force → commanded speed
  /// has a gain below 1, and it makes the retreat that the impact's impulse m v_n commands
  /// (m v_n / B, m ≈ 2 kg the arm's apparent mass) a fraction of a millimetre: with 2 N the
  /// tool bounced off at every landing and the release and lost-contact predicates fired
  /// mid-face (docs/simulation.md).
  double push_force = 10.0;
  /// The executor's v* reaches the arm through a first-order filter of this time constant,
  /// seconds (≥ 0; 0: unfiltered): an arm whose joints are servoed one by one follows a step
  /// in the Cartesian command with a transient off its direction (the coupled inertia), and a
  /// step of a sliding command lifted the tool off the surface it slid on. 30 ms is one
  /// camera frame, the rate at which the visual servos change their command.
  double command_filter = 0.03;
  /// Out-of-plane correction (Type I on the scene's plane, whose image is the middle row):
  /// ṗ = k J_v⁻¹ e on the row error, 1/s (≥ 0; 0: uncorrected).
  double plane_gain = 8.0;
  /// The tool's orientation is held at its start by ω = k_r (rotation error), 1/s (≥ 0).
  double orientation_gain = 5.0;
  /// Half-thickness of the extruded obstacles across the plane, metres (> 0; less than the
  /// tool's length, so that only the tool meets them).
  double extrusion = 0.04;
  /// The arm, servo, MuJoCo step and image (width × height, multisampling: 8 here). The
  /// joint servo's position gain is the servo tasks' 2000 N·m/rad (about 8 kN/m at the
  /// tool): with B of the 10 N push the force loop's bandwidth K/B is about 60 /s, well
  /// below the force filter's 200 rad/s; a softer servo (200) let the landing's rebound
  /// lift the tool off for longer than the contact filters' 10 ms (docs/simulation.md).
  physics::PumaWorldOptions world = [] {
    physics::PumaWorldOptions w;
    w.samples = 8;
    return w;
  }();
  /// The controller's wrong model: links 2 %, joint offsets 1°, camera 1 cm / 1°.
  PerturbationOptions model_error;
  DlsOptions dls;

  bool isValid(std::string* why = nullptr) const;
};

/// The width of P̂'s marker image on the PUMA's camera at the farthest depth the task takes
/// it to, pixels. Measured on fig4's floor (depth 0.8, 385 positions 1.3 mm apart), the line
/// reading's total marker coverage with the 8× multisampled 640-pixel camera: 0.70 px wide
/// (the earlier 1.25 × the slide-joint world's sphere) was found at 159 of 385 positions
/// (coverage 0–0.47 px), 0.8 px at 299, 1.0 px at all (coverage ≥ 0.45), 1.2 px at all
/// (≥ 0.69): the marker must cover more than the quarter pixel the pipeline needs wherever
/// it is, with a margin for partial occlusion at a rim corner.
inline constexpr double kPumaMarkerPixels = 1.25;

/// The radius of P̂'s sphere on the PUMA, in scene units: its image kPumaMarkerPixels wide on
/// the `image_width`-pixel cell camera at the farthest of the start, the features in view and
/// the goal (the depth of physics::defaultRobotRadius), clamped to [1e-4, 2e-3] × the
/// bounds' diagonal.
double pumaMarkerRadius(const Scene& scene, int image_width = 640);

/// The same for running `plan`: no larger than 0.8 of the offset at which a Type II step's
/// servo holds P̂'s image off its feature's ray (0.8 visual_px, at the feature's depth), so
/// that the sphere passes the rim corner and its image stays on the clear side of the
/// corner's ray (fig3: 0.82 of the offset was the sphere of the earlier measurements, 50 of
/// 50; the 1.25 px sphere is 1.4 times the offset, larger than the corner's clearance).
double pumaMarkerRadius(const Scene& scene, const Plan& plan, int image_width = 640);

/// PumaPlaneOptions for running `plan`: the defaults with marker_radius from
/// pumaMarkerRadius(scene, plan).
PumaPlaneOptions pumaOptionsFor(const Scene& scene, const Plan& plan);

/// What went on out of sight of the executor during the current trial.
struct PumaTrialFigures {
  double max_drift = 0;       ///< max |true P̂'s distance from the plane|, metres
  double max_damping = 0;     ///< max DLS λ used
  double min_singular = 1e9;  ///< min σ_min of the model's Jacobian
  long frames = 0;            ///< frames rendered
  long marker_lost = 0;       ///< frames without P̂'s marker
};

/// A picture of the work cell's current state (PumaPlaneWorld::snapshot).
struct PumaSnapshot {
  physics::Frame frame;         ///< rendered now (not the frame in flight to the controller)
  std::optional<Vec2> marker;   ///< P̂'s marker centroid extracted from it, pixels (u, v)
  std::optional<Vec2> truth;    ///< the true P̂'s image through the true camera, pixels
  std::vector<Vec2> features;   ///< the scene features' images through the true camera
};

/// The PUMA work cell of one scene. Not thread-safe: one per thread.
class PumaPlaneWorld final : public physics::ExecutionWorld {
 public:
  /// Throws InputError when the scene cannot run on the arm: a robot that is not a point,
  /// a camera MuJoCo cannot place, invalid options.
  PumaPlaneWorld(const Scene& scene, const PumaPlaneOptions& options = {});
  ~PumaPlaneWorld() override;

  const ScenePuma& plane() const;
  const std::string& mjcf() const;
  /// The true arm's joints with P̂ at configuration q and the tool at its fixed orientation
  /// (normal to the plane, pointing into it), from `seed`; nothing when out of reach or
  /// outside the joint limits. `min_singular` gets σ_min of the 6×6 Jacobian there.
  std::optional<JointVector> solve(const Vec2& q, const JointVector& seed,
                                   double* min_singular = nullptr) const;
  /// Joints of the bounds' centre, the seed of every solve.
  const JointVector& homeJoints() const;
  /// Radius of P̂'s sphere, scene units (PumaPlaneOptions::marker_radius or its default).
  double markerRadius() const;

  /// Draws the controller's arm model and the true camera's pose error.
  void beginTrial(std::uint64_t seed) override;
  void place(const Vec2& q) override;
  Vec2 position() const override;
  Vec2 sensedPosition() const override;
  Vec2 sensedVelocity() const override;
  /// The model's position error over the scene's bounds, from the model's tolerances
  /// (PumaPlaneOptions::model_error), not the trial's draw: the largest |FK_model − FK_true|
  /// in the plane, and the largest change of it per unit of motion, over 64 arms perturbed
  /// within those tolerances at a 5 × 5 grid of reachable configurations, times 1.25.
  double positionErrorBound() const override;
  double positionErrorGrowth() const override;
  void command(const Vec2& v) override;
  void step(int n = 1) override;
  double time() const override;
  double timestep() const override;
  physics::PlanarTouch touch() const override;
  /// The wrist force, in the plane, turned by −angle about the plane's normal (both the
  /// readings and the admittance's force).
  void calibrateForceFrame(double angle) override;
  double gain() const override;
  /// 5 command_filter + 50 ms: the command filter to within 1 % (4.6 time constants) and the
  /// force loop and joint servo behind it.
  double responseTime() const override;
  double senseLine(LineImage& image, bool with_robot = true) override;
  int linePixels() const override;
  /// The trial's wrong camera pose, seen in the plane: its centre's and look direction's
  /// projections on the plane, the scene camera's focal length and width, 640 cells.
  std::optional<Camera2D> cameraModel() const override;

  /// True P̂'s signed distance from the plane, metres (ground truth).
  double drift() const;
  const PumaTrialFigures& figures() const;
  /// figures() for the results: max_out_of_plane_drift_m, max_dls_damping,
  /// min_jacobian_singular_value, frames, frames_without_marker.
  std::vector<std::pair<std::string, double>> trialFigures() const override;
  /// The last rendered frame (for pictures).
  const physics::Frame& lastFrame() const;
  /// Renders the current state for a picture; InputError when the scene has no camera. Does
  /// not change what the controller has seen or will see.
  PumaSnapshot snapshot();

  struct Impl;

 private:
  void boundModelError();
  std::unique_ptr<Impl> impl_;
};

}  // namespace viscon
