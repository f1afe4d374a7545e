#include "viscon/sim/monte_carlo.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool MonteCarloOptions::isValid(std::string* why) const {
  const auto fail = [&](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (trials == 0) return fail("trials must be > 0");
  if (threads < 0)
    return fail("threads must be >= 0 (0: one per core), got " + std::to_string(threads));
  return true;
}

std::vector<std::string> MonteCarloResults::failureSummary() const {
  std::map<std::pair<int, std::string>, std::size_t> counts;
  for (const TrialFailure& f : failures) ++counts[{f.step, std::string(toString(f.reason))}];
  std::vector<std::string> out;
  for (const auto& [key, n] : counts)
    out.push_back("step " + std::to_string(key.first) + " " + key.second + ": " +
                  std::to_string(n));
  return out;
}

std::string MonteCarloResults::briefReport() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu trials in the %s world (inflate %g): %zu successes (%.2f %%), %zu failures; "
                "%.4g ms per trial, %.0f trials/s on %d thread(s)",
                trials, world.c_str(), inflate, successes, 100.0 * successRate(), failures.size(),
                ms_per_trial, trialsPerSecond(), threads);
  return line;
}

int monteCarloThreads(int requested) {
  const int cores = tbb::info::default_concurrency();
  return requested > 0 ? std::min(requested, cores) : cores;
}

MonteCarloResults runTrials(const MonteCarloOptions& options, std::size_t chunk,
                            const TrialRunner& run, const TrialKeeper& keep) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("Monte Carlo options: " + why);
  MonteCarloResults r;
  r.trials = options.trials;
  r.seed = options.seed;
  // TBB runs no more workers than its concurrency limit, whatever an arena asks for.
  tbb::task_arena arena(monteCarloThreads(options.threads));
  r.threads = arena.max_concurrency();
  // Chunks keep the memory per chunk bounded and let progress be reported, and a stop
  // request seen, from this thread.
  std::size_t n = options.trials;
  chunk = std::max<std::size_t>(chunk, 1);
  std::vector<TrialResult> results;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t last = std::min(n, first + chunk);
    results.assign(last - first, TrialResult{});
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last, 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                            results[i - first] = run(i);
                        });
    });
    for (std::size_t i = first; i < last; ++i) {
      TrialResult& t = results[i - first];
      if (keep) keep(i, t);
      if (t.success) {
        ++r.successes;
        continue;
      }
      r.failures.push_back({i, t.step, t.reason, t.point, t.sensed, std::move(t.detail)});
    }
    if (options.progress) options.progress(last, n);
    if (last < n && options.stop && options.stop()) {
      r.interrupted = true;
      r.trials = n = last;
    }
  }
  r.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.ms_per_trial = r.wall_ms / static_cast<double>(n);
  VISCON_CHECK(r.trials - r.successes == r.failures.size(), "a trial neither succeeded nor failed");
  return r;
}

MonteCarloResults runMonteCarlo(const Executor& executor, const MonteCarloOptions& options) {
  const std::size_t chunk = std::clamp<std::size_t>(options.trials / 200, 256, 4096);
  MonteCarloResults r = runTrials(options, chunk, [&](std::size_t i) {
    return executor.runTrial(options.seed, i);
  });
  r.scene = executor.scene().name;
  r.inflate = executor.options().inflate;
  const std::size_t n = r.trials;

  // Trajectories for pictures: replay the chosen trials with recording on.
  const auto failed = [&](std::size_t i) {
    const auto it =
        std::lower_bound(r.failures.begin(), r.failures.end(), i,
                         [](const TrialFailure& f, std::size_t trial) { return f.trial < trial; });
    return it != r.failures.end() && it->trial == i;
  };
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < std::min(r.failures.size(), options.keep_paths / 2); ++k)
    chosen.push_back(r.failures[k].trial);
  for (std::size_t i = 0; i < n && chosen.size() < options.keep_paths; ++i)
    if (!failed(i)) chosen.push_back(i);
  std::sort(chosen.begin(), chosen.end());
  for (const std::size_t i : chosen) {
    TrialResult t = executor.runTrial(options.seed, i, true);
    VISCON_CHECK(t.success != failed(i), "trial " + std::to_string(i) + " did not replay the same");
    r.paths.push_back({i, t.success, std::move(t.path)});
  }
  return r;
}

}  // namespace viscon
