#include "viscon/sim/results_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "viscon/common/error.h"

namespace viscon {

namespace {

using nlohmann::ordered_json;

ordered_json point(const Vec2& p) {
  return ordered_json::array({p.x(), p.y()});
}

// Timings are measurements: a few significant digits are all they carry.
double rounded(double v, double unit) {
  return std::round(v / unit) * unit;
}

}  // namespace

std::string resultsToJson(const MonteCarloResults& r) {
  ordered_json j;
  j["format"] = "viscon-results/1";
  j["world"] = r.world;
  j["scene"] = r.scene;
  j["trials"] = r.trials;
  j["successes"] = r.successes;
  ordered_json failures = ordered_json::array();
  for (const TrialFailure& f : r.failures)
    failures.push_back({{"trial", f.trial},
                        {"step", f.step},
                        {"reason", std::string(toString(f.reason))},
                        {"point", point(f.point)},
                        {"sensed", point(f.sensed)},
                        {"detail", f.detail}});
  j["failures"] = failures;
  j["ms_per_trial"] = rounded(r.ms_per_trial, 1e-6);
  j["trials_per_second"] = rounded(r.trialsPerSecond(), 1.0);
  j["threads"] = r.threads;
  j["seed"] = r.seed;
  j["inflate"] = r.inflate;
  return j.dump(2);
}

void writeResultsFile(const MonteCarloResults& results, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the results file");
  out << resultsToJson(results) << '\n';
  if (!out) throw InputError(path + ": writing the results file failed");
}

}  // namespace viscon
