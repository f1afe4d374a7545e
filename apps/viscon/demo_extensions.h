// `viscon demo`'s hook points for parts of viscon that may be missing from a build: the
// physics world (MuJoCo) and the PUMA 560 visual servo examples. Each hook either runs
// its part or says, in one sentence, why it could not; the report shows that sentence
// and never a number that was not computed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viscon/planning/plan.h"
#include "viscon/scene/scene.h"
#include "viscon/sim/monte_carlo.h"

namespace viscon::app {

/// Called with (trials done, trials in all).
using TrialProgress = std::function<void(std::size_t, std::size_t)>;

/// Runs `trials` seeded trials of `plan` in the physics world (DESIGN §7). Returns the
/// results (world "physics"), or nullopt with the reason in `why` when this build has no
/// physics world that can execute plans.
std::optional<MonteCarloResults> runPhysicsTrials(const Scene& scene, const Plan& plan,
                                                  std::size_t trials, std::uint64_t seed,
                                                  const TrialProgress& progress, std::string* why);

/// The PUMA 560 executing a plan in its work cell (`viscon simulate --world puma`).
struct PumaPlanRun {
  MonteCarloResults results;        ///< world "puma"; paths of every trial kept
  std::vector<std::string> frames;  ///< trial 0's camera views (its start, each step's end)
};

/// Runs `trials` seeded PUMA trials of `plan` after the arm's reach and view checks, and
/// writes trial 0's camera views as FOLDER/STEM_stepK.png (K = 0: the start). Returns
/// nullopt with the reason in `why` when the build has no PUMA world, rendering is
/// unavailable, `trials` is 0 or the arm cannot run the plan.
std::optional<PumaPlanRun> runPumaTrials(const Scene& scene, const Plan& plan, std::size_t trials,
                                         std::uint64_t seed, const std::string& folder,
                                         const std::string& stem, const TrialProgress& progress,
                                         std::string* why);

/// One servo example run (a PUMA 560 visual servo task, `viscon servo`).
struct ServoExampleRun {
  std::string file;      ///< the task file
  std::string name;      ///< the task's name
  std::string law;       ///< Type I, Type II, visual guarded stop, vision + force
  std::string world;     ///< where it ran: physics (MuJoCo, rendered camera) or kinematic
  std::string status;    ///< why it stopped
  bool success = false;  ///< the task's own success criterion
  double simulated_s = 0;
  double wall_ms = 0;
  std::string summary;  ///< one line of tracking statistics
};

/// Runs every servo example (`*servo*.yaml`) in `examples_dir`, in the physics world when
/// offscreen rendering works here, else in the kinematic one. Returns the runs, or nullopt
/// with the reason in `why` when this build has no servo task runner or there are no
/// servo examples.
/// `progress` is called with (examples done, examples in all) and may be empty.
std::optional<std::vector<ServoExampleRun>> runServoExamples(const std::string& examples_dir,
                                                             const TrialProgress& progress,
                                                             std::string* why);

}  // namespace viscon::app
