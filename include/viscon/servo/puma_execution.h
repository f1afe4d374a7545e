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

/// Checks, before any trial, that the arm can run `plan` in `world`: P̂ reachable with the
/// tool's orientation, within the joint limits and away from singularities (σ_min of the
/// Jacobian ≥ the damping threshold) at the start ball's rim (radius `start_radius`) and at
/// every vertex of every step's expected set and preimage (clipped to the bounds), and every
/// vision step's feature and goal in the 640×480 camera's view. Throws InputError naming the
/// step (or the start), the point and the reason.
void checkPlanOnArm(const PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
                    double start_radius);

/// Monte Carlo on the PUMA: one PumaPlaneWorld per worker thread; results labelled "puma".
MonteCarloResults runPumaMonteCarlo(const physics::PhysicsExecutor& executor,
                                    const MonteCarloOptions& options,
                                    const PumaPlaneOptions& puma = {});

}  // namespace viscon
