// Adversarial search for a failing velocity policy: the "outside" oracle of a strong
// backprojection (DESIGN §6, "Oracles": from points outside it by a margin, some policy
// must fail).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "viscon/sim/model_world.h"

namespace viscon {

/// The battery findFailure() tries, in this order, and its budget.
struct AdversaryOptions {
  /// 1. Constant directions: the extremes s = ±1, the centre, and this many more interior
  ///    coordinates evenly spaced in (−1, 1) (s = −1 + 2k/(n+1)).
  int interior_directions = 4;
  /// 2. One switch between the extremes (−1 → +1 and +1 → −1) at this many times, evenly
  ///    spaced in (0, T) where T is the longest run of stage 1.
  int switch_times = 8;
  /// 3. Event-reactive tree search: at every decision point choose the left or right extreme
  ///    or "push": the cone direction nearest the inward normal −n of the touched edge (so it
  ///    sticks whenever some direction can stick there; at a vertex nearest −(n_A + n_B), in
  ///    free space the centre); after `tree_depth` decisions the last choice is kept.
  ///    Decision points are the start, every contact event and `tree_switch_times` times
  ///    evenly spaced in (0, T). Breadth first, at most 3 · (2^depth − 1) runs.
  int tree_depth = 6;
  int tree_switch_times = 2;
  /// 4. Random piecewise-constant policies (RandomPolicy) with mean duration
  ///    random_mean_fraction × T, seeds derived from `seed`.
  int random_policies = 64;
  double random_mean_fraction = 0.25;
  std::uint64_t seed = 1;
  /// Hard cap on the runs of all stages together; each run is capped by `run`.
  std::size_t max_runs = 4000;
  RunOptions run;

  bool isValid(std::string* why = nullptr) const;
};

/// A policy that fails, and what it did.
struct Counterexample {
  /// Replays the failure: task.run(start, *policy) gives `outcome` again.
  std::unique_ptr<VelocityPolicy> policy;
  Outcome outcome;
  std::size_t runs = 0;  ///< runs tried, this one included
  /// One line: the policy and the outcome.
  std::string briefReport() const;
};

/// The first policy of the AdversaryOptions battery whose run from `start` fails (status
/// other than kGoal), or nullopt when every run succeeds. With no cone (θ = 0), or when the
/// constant runs end at t = 0, only stage 1 runs (every policy does the same). Budget: at
/// most options.max_runs runs; with the defaults at most 7 + 16 + 189 + 64 = 276 when nothing
/// fails, each a few microseconds (about 0.2 ms per start in all on a 58-edge scene), each run
/// capped by options.run. Throws InputError on invalid options.
std::optional<Counterexample> findFailure(const MotionTask& task, const Vec2& start,
                                          const AdversaryOptions& options = {});

/// The same for a motion not yet prepared (builds the MotionTask once).
std::optional<Counterexample> findFailure(const ModelWorld& world, const Vec2& start,
                                          const MotionModel& motion, const Termination& termination,
                                          const Goal& goal, const AdversaryOptions& options = {});

}  // namespace viscon
