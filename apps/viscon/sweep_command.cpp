#include "sweep_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "integer_option.h"
#include "interrupt.h"
#include "progress.h"
#include "scene_checks.h"
#include "sweep_records.h"
#include "sweep_spec.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/io/plan_json.h"
#include "viscon/io/plan_reader.h"
#include "viscon/sim/monte_carlo.h"

namespace viscon::app {

namespace {

using Json = nlohmann::ordered_json;

struct Shard {
  std::size_t index = 0, count = 1;
};

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw InputError("--shard: expected i/N (0 <= i < N <= 100000), got '" + text + "'");
  Shard s;
  try {
    s.count = parseIntegerOption("--shard N", text.substr(slash + 1), 1, SweepArgs::kMaxShards);
    s.index = parseIntegerOption("--shard i", text.substr(0, slash), 0, SweepArgs::kMaxShards - 1);
  } catch (const CLI::ValidationError& e) {
    throw InputError(std::string(e.what()) + " (--shard " + text + ")");
  }
  if (s.index >= s.count)
    throw InputError("--shard " + text + ": expected i < N (shards are numbered 0 to N-1)");
  return s;
}

Json simulateCase(const SweepSpec& spec, const Scene& scene, const Plan& plan, double inflate,
                  std::uint64_t seed, int threads, Json& timing) {
  Json j;
  j["inflate"] = inflate;
  try {
    ExecutorOptions eo;
    eo.inflate = inflate;
    const Executor executor(scene, plan, eo);
    MonteCarloOptions mo;
    mo.trials = static_cast<std::size_t>(spec.trials);
    mo.seed = seed;
    mo.threads = threads;
    mo.keep_paths = 0;
    const MonteCarloResults r = runMonteCarlo(executor, mo);
    j["trials"] = r.trials;
    j["successes"] = r.successes;
    j["failures"] = r.failureSummary();
    timing["ms_per_trial"].push_back(r.ms_per_trial);
  } catch (const InputError& e) {
    j["error"] = e.what();  // e.g. an inflated cone of 90 degrees or more
    timing["ms_per_trial"].push_back(nullptr);
  } catch (const std::exception& e) {
    j["error"] = std::string("internal error: ") + e.what();  // a bug, kept as the result
    timing["ms_per_trial"].push_back(nullptr);
  }
  return j;
}

// Plans and simulates one case; returns its record (docs/SWEEP_FORMAT.md).
Json runCase(const SweepSpec& spec, const SweepCase& c, int threads) {
  const SceneReadResult read = caseScene(spec, c);
  const Scene& scene = read.scene;
  PlannerOptions options = spec.planner;
  options.sensing = spec.sensings[c.sensing];
  Json record = caseHeader(spec, c);
  Json timing;
  Plan plan;
  std::string status;
  try {
    const PlanningProblem problem = checkedProblem(scene, scene.source, *options.sensing);
    plan = viscon::plan(problem, scene.name, options);
    status = toString(plan.status);
  } catch (const InputError& e) {
    status = "invalid";  // this case's scene cannot be planned (e.g. its start overlaps)
    plan.message = e.what();
  } catch (const std::exception& e) {
    // A bug in viscon on this case: recorded (and reported at the end), so that one case
    // does not stop the sweep.
    status = "internal_error";
    plan.message = e.what();
  }
  const bool found = plan.status == PlanStatus::kFound && status == "found";
  record["status"] = status;
  record["steps"] = found ? Json(plan.steps.size()) : Json(nullptr);
  record["backprojections"] = plan.backprojections;
  record["first_preimage_size"] = found ? Json(plan.steps.front().preimageSize()) : Json(nullptr);
  record["message"] = plan.message;
  record["seed"] = spec.caseSeed(c.index);
  timing["planning_ms"] = plan.planning_ms;
  timing["ms_per_trial"] = Json::array();
  Json sims = Json::array();
  if (found && spec.trials > 0) {
    // The plan as `viscon simulate` reads it from `viscon plan --json`.
    const Plan written = parsePlanJson(planToJson(plan), scene.name + " plan");
    for (double k : spec.inflate)
      sims.push_back(
          simulateCase(spec, scene, written, k, spec.caseSeed(c.index), threads, timing));
  }
  record["simulations"] = sims;
  record["timing"] = timing;  // last: the only part that differs between runs
  return record;
}

void writeShardFile(const std::string& path, const std::map<std::size_t, std::string>& lines) {
  std::string text;
  for (const auto& [index, line] : lines) text += line + "\n";
  OutputFiles out;
  out.add(path, "--out");
  out.write(path, text);
  out.commit();
}

std::string describe(const Json& r) {
  std::string s = r["status"].get<std::string>();
  if (!r["steps"].is_null()) s += ", " + std::to_string(r["steps"].get<std::size_t>()) + " step(s)";
  char ms[32];
  std::snprintf(ms, sizeof ms, ", %.0f ms", r["timing"]["planning_ms"].get<double>());
  s += ms;
  for (const Json& sim : r["simulations"]) {
    std::ostringstream k;
    k << sim["inflate"].get<double>();
    s += "; x" + k.str() + " " +
         (sim.contains("error") ? std::string("not run")
                                : std::to_string(sim["successes"].get<std::size_t>()) + "/" +
                                      std::to_string(sim["trials"].get<std::size_t>()));
  }
  return s;
}

// Cases whose planning or trials hit an internal error (a bug): a warning naming them.
void reportInternalErrors(const std::map<std::size_t, std::string>& lines) {
  std::string cases;
  std::size_t n = 0;
  for (const auto& [index, line] : lines) {
    if (line.find("\"status\":\"internal_error\"") == std::string::npos &&
        line.find("\"error\":\"internal error: ") == std::string::npos)
      continue;
    if (++n > 10) continue;
    if (n > 1) cases += ", ";
    cases += std::to_string(index);
  }
  if (n > 0)
    std::fprintf(stderr,
                 "viscon: warning: %zu case(s) of the shard hit an internal error (a bug in "
                 "viscon; their records say which): case(s) %s%s\n",
                 n, cases.c_str(), n > 10 ? ", ..." : "");
}

// --print-scene: the case's scene as a file, to plan or simulate on its own.
int printScene(const SweepSpec& spec, long long index) {
  if (index >= static_cast<long long>(spec.caseCount()))
    throw InputError("--print-scene: got case " + std::to_string(index) + "; the sweep has " +
                     std::to_string(spec.caseCount()) + " cases (0 to " +
                     std::to_string(spec.caseCount() - 1) + ")");
  std::string source;
  const SweepCase c = spec.caseAt(static_cast<std::size_t>(index));
  std::printf("# case %lld of sweep %s: %s\n%s\n", index, spec.name.c_str(),
              caseLabel(spec, c).c_str(), caseSceneText(spec, c, &source).c_str());
  return 0;
}

}  // namespace

int runSweep(const SweepArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const Shard shard = parseShard(args.shard);
  if (args.threads < 0) throw InputError("--threads: expected an integer >= 0");
  setActivity("reading " + args.spec);
  const SweepSpec spec = readSweepSpec(args.spec);
  if (args.print_scene >= 0) return printScene(spec, args.print_scene);
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec || !std::filesystem::is_directory(args.out))
    throw InputError("--out " + args.out + ": cannot create the folder (" +
                     (ec ? ec.message() : std::string("not a folder")) + ")");
  const std::string path = shardFileName(args.out, shard.index, shard.count);
  std::map<std::size_t, std::string> lines = readShardFile(path, spec, shard.index, shard.count);
  std::vector<std::size_t> todo;
  for (std::size_t i = shard.index; i < spec.caseCount(); i += shard.count)
    if (!lines.count(i)) todo.push_back(i);
  const std::size_t resumed = lines.size();
  if (!args.quiet)
    std::fprintf(stderr, "sweep %s, shard %zu/%zu: %zu case(s) to run, %zu done before (%s)\n",
                 spec.name.c_str(), shard.index, shard.count, todo.size(), resumed, path.c_str());
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const SweepCase c = spec.caseAt(todo[k]);
    setActivity("running case " + std::to_string(c.index) + " of sweep " + spec.name + " (" +
                std::to_string(lines.size()) + " case(s) of the shard are kept in " + path +
                "; run again to resume)");
    const Json record = runCase(spec, c, args.threads);
    lines[c.index] = record.dump();
    writeShardFile(path, lines);
    if (args.quiet) continue;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "  case %zu (%zu/%zu): %s: %s %s\n", c.index, k + 1, todo.size(),
                 caseLabel(spec, c).c_str(), describe(record).c_str(),
                 etaText(elapsed, double(k + 1) / double(todo.size())).c_str());
  }
  reportInternalErrors(lines);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("sweep %s, shard %zu/%zu: %zu case(s) run, %zu done before, in %.1f s; wrote %s\n",
              spec.name.c_str(), shard.index, shard.count, todo.size(), resumed, wall,
              path.c_str());
  return 0;
}

}  // namespace viscon::app
