// The PUMA hook of `viscon demo` (demo_extensions.h): the PUMA 560 executing a plan in its
// work cell (`viscon simulate --world puma`), with trial 0's camera views.
#include <exception>
#include <filesystem>

#include "demo_extensions.h"

#if __has_include("viscon/servo/puma_execution.h")
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/servo/puma_execution.h"
#include "viscon/sim/executor.h"
#define VISCON_DEMO_HAS_PUMA 1
#endif

namespace viscon::app {

#ifdef VISCON_DEMO_HAS_PUMA

namespace {

// Trial 0's views (its start and every step's end) as FOLDER/STEM_stepK.png.
physics::StepEndHook firstTrialFrames(const std::string& folder, const std::string& stem,
                                      std::vector<std::string>& names) {
  const physics::StepEndHook write = pumaFrameWriter(folder);
  return [=, &names](std::uint64_t trial, int step, bool in_set, physics::ExecutionWorld& w) {
    if (trial != 0) return;
    write(trial, step, in_set, w);
    const std::string name = stem + "_step" + std::to_string(step) + ".png";
    std::filesystem::rename(std::filesystem::path(folder) / ("trial0000_step" + std::to_string(step) + ".png"),
                            std::filesystem::path(folder) / name);
    names.push_back(name);
  };
}

}  // namespace

std::optional<PumaPlanRun> runPumaTrials(const Scene& scene, const Plan& plan, std::size_t trials,
                                         std::uint64_t seed, const std::string& folder,
                                         const std::string& stem, const TrialProgress& progress,
                                         std::string* why) {
  if (trials == 0) {
    if (why) *why = "no PUMA trials were asked for (--puma-trials 0)";
    return std::nullopt;
  }
  std::string no_render;
  if (!physics::offscreenAvailable(&no_render)) {
    if (why) *why = "the PUMA's camera needs offscreen rendering: " + no_render;
    return std::nullopt;
  }
  try {
    const Executor model(scene, plan);
    const PumaPlaneOptions puma = pumaOptionsFor(scene, plan);
    const physics::PhysicsExecutor px(scene, plan, pumaExecutorOptions(scene, puma, 1.0, true));
    PumaPlaneWorld world(scene, puma);
    checkPlanOnArm(world, scene, plan, model.startRadius());
    MonteCarloOptions mo;
    mo.trials = trials;
    mo.seed = seed;
    mo.threads = 0;  // one PUMA world per core
    mo.keep_paths = trials;
    mo.progress = progress;
    PumaPlanRun run;
    run.results = runPumaMonteCarlo(px, mo, puma, firstTrialFrames(folder, stem, run.frames));
    return run;
  } catch (const std::exception& e) {
    if (why) *why = std::string("the PUMA could not run this plan: ") + e.what();
    return std::nullopt;
  }
}

#else

std::optional<PumaPlanRun> runPumaTrials(const Scene& /*scene*/, const Plan& /*plan*/,
                                         std::size_t /*trials*/, std::uint64_t /*seed*/,
                                         const std::string& /*folder*/,
                                         const std::string& /*stem*/,
                                         const TrialProgress& /*progress*/, std::string* why) {
  if (why) *why = "this build has no PUMA world (viscon/servo/puma_execution.h)";
  return std::nullopt;
}

#endif

}  // namespace viscon::app
