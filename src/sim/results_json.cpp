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

// A trace as one line: its columns named once, then one array per sample.
ordered_json traceJson(const TrialTrace& t) {
  ordered_json points = ordered_json::array();
  for (const TracePoint& p : t.points)
    points.push_back({rounded(p.time, 1e-6), p.step, p.position.x(), p.position.y(), p.sensed.x(),
                      p.sensed.y(), rounded(p.force.x(), 1e-6), rounded(p.force.y(), 1e-6)});
  ordered_json out = {{"trial", t.trial}, {"success", t.success}};
  if (!t.figures.empty()) {
    ordered_json figures = ordered_json::object();
    for (const auto& [name, value] : t.figures) figures[name] = value;
    out["figures"] = figures;
  }
  out["points"] = points;
  return out;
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
  if (r.traces.empty()) return j.dump(2);
  // Traces hold thousands of samples: one line per trace, after the indented summary.
  std::string out = j.dump(2);
  out.resize(out.size() - 2);  // the last line's "\n}"
  out += ",\n  \"trace_columns\": [\"t\", \"step\", \"x\", \"y\", \"sensed_x\", \"sensed_y\", "
         "\"force_x\", \"force_y\"],\n  \"traces\": [";
  for (std::size_t i = 0; i < r.traces.size(); ++i)
    out += (i ? ",\n    " : "\n    ") + traceJson(r.traces[i]).dump();
  return out + "\n  ]\n}";
}

void writeResultsFile(const MonteCarloResults& results, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the results file");
  out << resultsToJson(results) << '\n';
  if (!out) throw InputError(path + ": writing the results file failed");
}

}  // namespace viscon
