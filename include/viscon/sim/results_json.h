// The Monte Carlo results file (DESIGN §8, format viscon-results/1).
#pragma once

#include <string>

#include "viscon/sim/monte_carlo.h"

namespace viscon {

/// The results as JSON text (two-space indent):
/// {"format": "viscon-results/1", "world", "scene", "trials", "successes",
///  "failures": [{"trial", "step", "reason", "point": [x, y], "sensed": [x, y], "detail"}],
///  "ms_per_trial", "trials_per_second", "threads", "seed", "inflate"}.
/// Trials are 0-based (the trial index of Executor::trialSeed), steps 1-based; reasons are
/// the codes of toString(FailureReason). Trajectories are not written.
std::string resultsToJson(const MonteCarloResults& results);
/// Writes resultsToJson(results) to `path` (InputError if the file cannot be written).
void writeResultsFile(const MonteCarloResults& results, const std::string& path);

}  // namespace viscon
