// Plans executed by the PUMA 560 (DESIGN §7, `viscon simulate --world puma`): the physics
// executor's steps (physics/physics_executor.h) run against PumaPlaneWorld.
#pragma once

#include "viscon/physics/physics_executor.h"
#include "viscon/servo/puma_plane_world.h"

namespace viscon {

/// The executor's options for the PUMA world of `scene`: its camera rate (Scene::puma), the
/// 640-pixel image, a camera known only to 1 cm / 1° (so the goal's image is located relative
/// to a measured feature), the servo gain that the latency allows (4 /s: gain × the two-frame
/// delay ≈ 0.27), and P̂'s sphere radius for the physics tolerance.
physics::PhysicsOptions pumaExecutorOptions(const Scene& scene, const PumaPlaneOptions& puma,
                                            double inflate, bool rendered);

/// Checks, before any trial, that the arm can run `plan` in `world`: checkReachOnArm, then
/// checkViewOnArm. Throws InputError naming the step (or the start), the point (scene and
/// work-cell coordinates) and the reason; `viscon simulate` exits 2 with that message.
void checkPlanOnArm(PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
                    double start_radius);

/// P̂ reachable with the tool's orientation, within the joint limits and away from
/// singularities (σ_min of the Jacobian ≥ the damping threshold) at the start ball's rim
/// (radius `start_radius`) and centre and at every step's terminal set (segment ends and
/// midpoints, region vertices; clipped to the bounds). Preimages are not checked: they may
/// reach far corners that no trial visits.
void checkReachOnArm(const PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
                     double start_radius);

/// What the camera must see for every vision step, in frames of the 640-pixel camera (the
/// exact arm and camera) read by the executor's vision pipeline (sim/line_image.h), P̂'s
/// sphere resting a radius off any contact edge:
/// - a crossing or Type II step's feature inside the field of view and found in a frame
///   with the arm hidden (an edge within 3 px of its image);
/// - a crossing: P̂ seen at one at least of its terminal set's ends and midpoints (on the
///   feature's ray), else no trial could see it cross;
/// - a Type II step: P̂ seen at every end and midpoint of its terminal set, where it stops;
/// - vision + force: P̂ seen at its goal (the first terminal segment's midpoint), where it
///   converges.
/// Refused with the reason: outside the field of view, touching the image's end, covering
/// less than the quarter pixel the pipeline needs (hidden by an obstacle or the arm, or too
/// small at that depth), or a hidden feature. Points a trial may pass but need not (the
/// start ball, the far ends of a terminal set) are not checked. Leaves `world` placed;
/// nothing for a scene without a camera.
void checkViewOnArm(PumaPlaneWorld& world, const Scene& scene, const Plan& plan);

/// Monte Carlo on the PUMA: one PumaPlaneWorld per worker thread; results labelled "puma";
/// `on_step_end` as physics::runPhysicsMonteCarlo's.
MonteCarloResults runPumaMonteCarlo(const physics::PhysicsExecutor& executor,
                                    const MonteCarloOptions& options,
                                    const PumaPlaneOptions& puma = {},
                                    const physics::StepEndHook& on_step_end = {});

/// A step-end hook that writes the PUMA's camera view, rendered at a trial's start and at
/// every step's end, as `dir`/trialNNNN_stepK.png (K = 0: the start; `dir` must exist): P̂'s
/// marker extracted from the frame (a cross and circle), the true P̂'s image (a square, with
/// the features' images), the plane's image row (the 1-D camera) and a caption with the
/// trial, step, simulated time, whether the step ended in its terminal set and the true P̂.
/// Throws InputError naming the file when it cannot be written.
physics::StepEndHook pumaFrameWriter(const std::string& dir);

}  // namespace viscon
