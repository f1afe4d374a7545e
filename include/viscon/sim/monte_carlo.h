// Monte Carlo execution of a plan (DESIGN §7): N seeded trials in parallel, the success
// rate, every failure with its step and reason, and the time per trial.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "viscon/sim/executor.h"

namespace viscon {

struct MonteCarloOptions {
  std::size_t trials = 1000;  ///< N > 0
  std::uint64_t seed = 1;     ///< S: trial i uses Executor::trialSeed(S, i)
  /// Worker threads; 0: one per core (TBB's default). More than the cores TBB may use run
  /// as that many (MonteCarloResults::threads says how many ran). Results do not depend
  /// on it.
  int threads = 0;
  /// Trajectories to keep for pictures: up to half of them failures, the rest the first
  /// successes (recorded by running those trials again, which gives the same results).
  std::size_t keep_paths = 100;
  /// Physics worlds: also keep the traces (TrialResult::trace) of trials 0 … keep_paths − 1.
  bool keep_traces = false;
  /// Called on the calling thread with (trials done, trials in all), a few hundred times
  /// per run at most. May be empty.
  std::function<void(std::size_t, std::size_t)> progress;
  /// Checked on the calling thread between chunks of trials (at most a few seconds apart);
  /// when it returns true the run ends early: MonteCarloResults::interrupted is set and
  /// `trials` counts the trials done. May be empty.
  std::function<bool()> stop;

  bool isValid(std::string* why = nullptr) const;
};

/// A failed trial.
struct TrialFailure {
  std::size_t trial = 0;
  int step = 0;  ///< 1-based
  FailureReason reason = FailureReason::kOutsideExpected;
  Vec2 point = Vec2::Zero();   ///< true configuration where it failed
  Vec2 sensed = Vec2::Zero();  ///< sensed position there
  std::string detail;          ///< one sentence (TrialResult::detail)
};

/// A trial's trajectory, kept for pictures.
struct TrialPath {
  std::size_t trial = 0;
  bool success = true;
  std::vector<Vec2> points;
};

/// A kept trial's trace (physics worlds).
struct TrialTrace {
  std::size_t trial = 0;
  bool success = true;
  std::vector<TracePoint> points;
  std::vector<std::pair<std::string, double>> figures;  ///< TrialResult::figures
};

struct MonteCarloResults {
  std::string world = "model";
  std::string scene;
  std::size_t trials = 0;
  std::size_t successes = 0;
  /// Every failed trial, in trial order: trials − successes == failures.size().
  std::vector<TrialFailure> failures;
  std::uint64_t seed = 0;
  double inflate = 1.0;
  int threads = 1;            ///< worker threads used
  bool interrupted = false;   ///< MonteCarloOptions::stop ended the run early
  double wall_ms = 0.0;       ///< elapsed time of the trials (all threads together)
  double ms_per_trial = 0.0;  ///< wall_ms / trials (throughput, not latency)
  std::vector<TrialPath> paths;
  std::vector<TrialTrace> traces;  ///< in trial order; empty unless keep_traces

  double successRate() const { return trials ? double(successes) / double(trials) : 0.0; }
  double trialsPerSecond() const { return wall_ms > 0.0 ? 1000.0 * double(trials) / wall_ms : 0.0; }
  /// Failures counted per (step, reason), e.g. "step 2 outside_expected: 17".
  std::vector<std::string> failureSummary() const;
  /// One line: trials, successes and rate, failures, time per trial and threads.
  std::string briefReport() const;
};

/// The worker threads a run with `requested` threads uses: the cores TBB may use when
/// `requested` is 0 or more than that, else `requested`.
int monteCarloThreads(int requested);

/// Runs options.trials trials of `executor` in parallel (oneTBB), deterministic for a given
/// seed whatever the thread count. Throws InputError on invalid options.
MonteCarloResults runMonteCarlo(const Executor& executor, const MonteCarloOptions& options);

/// Runs trial `trial` of the run; called on a worker thread (a world kept per thread may
/// be looked up there), at most once per trial.
using TrialRunner = std::function<TrialResult(std::size_t trial)>;
/// Takes what it keeps of trial `trial`'s result (its path or trace) before the result is
/// counted; called on the calling thread, in trial order. May be empty.
using TrialKeeper = std::function<void(std::size_t trial, TrialResult& result)>;

/// The Monte Carlo driver of every world: options.trials trials in chunks of `chunk` over an
/// arena of monteCarloThreads(options.threads) TBB threads, each trial's result depending on
/// its index alone (so on the seed, not on the threads); per chunk, on the calling thread,
/// the results counted in trial order (successes, failures with their detail), progress
/// reported and options.stop asked. Fills trials, successes, failures, threads,
/// interrupted, wall_ms and ms_per_trial; the caller names the world, scene, seed and
/// inflation. Throws InputError on invalid options.
MonteCarloResults runTrials(const MonteCarloOptions& options, std::size_t chunk,
                            const TrialRunner& run, const TrialKeeper& keep = {});

}  // namespace viscon
