// The physics-world hook of `viscon demo` (demo_extensions.h): a plan's trials in MuJoCo
// through viscon::physics's plan executor, with rendered camera images when offscreen
// rendering works on this machine.
#include <exception>

#include "demo_extensions.h"

#if __has_include("viscon/physics/physics_executor.h")
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/physics_executor.h"
#define VISCON_DEMO_HAS_PHYSICS 1
#endif

namespace viscon::app {

#ifdef VISCON_DEMO_HAS_PHYSICS

std::optional<MonteCarloResults> runPhysicsTrials(const Scene& scene, const Plan& plan,
                                                  std::size_t trials, std::uint64_t seed,
                                                  const TrialProgress& progress, std::string* why) {
  if (trials == 0) {
    if (why) *why = "no physics-world trials were asked for (--physics-trials 0)";
    return std::nullopt;
  }
  physics::PhysicsOptions options;
  // Without offscreen rendering the executor's geometric image model stands in for the
  // rendered camera; the report names which one ran (MonteCarloResults::world).
  std::string no_render;
  options.rendered = physics::offscreenAvailable(&no_render);
  std::optional<physics::PhysicsExecutor> executor;
  try {
    executor.emplace(scene, plan, options);
  } catch (const std::exception& e) {
    if (why) *why = std::string("the physics world could not run this plan: ") + e.what();
    return std::nullopt;
  }
  MonteCarloOptions mo;
  mo.trials = trials;
  mo.seed = seed;
  mo.keep_paths = 0;
  mo.threads = 0;  // one per core: each has its own MuJoCo world; rendering takes turns
  mo.progress = progress;
  MonteCarloResults results = physics::runPhysicsMonteCarlo(*executor, mo);
  if (!options.rendered) results.world += " (geometric image model: " + no_render + ")";
  return results;
}

#else

std::optional<MonteCarloResults> runPhysicsTrials(const Scene& /*scene*/, const Plan& /*plan*/,
                                                  std::size_t /*trials*/, std::uint64_t /*seed*/,
                                                  const TrialProgress& /*progress*/,
                                                  std::string* why) {
  if (why)
    *why =
        "this build has no plan executor for the physics world "
        "(viscon/physics/physics_executor.h)";
  return std::nullopt;
}

#endif

}  // namespace viscon::app
