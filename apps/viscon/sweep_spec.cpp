#include "sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "common/yaml_document.h"
#include "viscon/common/error.h"
#include "viscon/common/spelling.h"
#include "viscon/common/text_file.h"
#include "viscon/sim/executor.h"

namespace viscon::app {

namespace {

const std::vector<std::string> kTopKeys = {"version", "name",    "seed",   "scenes",  "generate",
                                           "grid",    "sensing", "trials", "inflate", "planner"};
const std::vector<std::string> kGenerateKeys = {"count", "seed", "edges", "camera"};
const std::vector<std::string> kPlannerKeys = {"timeout",         "directions", "beam",
                                               "max_level_nodes", "margin",     "max_steps"};

std::uint64_t fnv1a(const std::string& text, std::uint64_t h) {
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  return h;
}

// Reads one sweep file's nodes, with "FILE:LINE:COL: KEY: problem; expected FORM" messages.
class SpecReader {
 public:
  explicit SpecReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& what) const {
    throw InputError(yaml::where(source_, n.Mark()) + ": " + key + ": " + what);
  }
  void checkKeys(const YAML::Node& map, const std::string& key,
                 const std::vector<std::string>& known) const {
    if (!map.IsMap()) fail(map, key, "expected a mapping");
    for (const auto& kv : map) {
      const std::string name = kv.first.Scalar();
      if (std::find(known.begin(), known.end(), name) == known.end())
        fail(kv.first, key.empty() ? name : key + "." + name,
             "unknown key" + didYouMean(name, known));
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, key, "expected a finite number");
    return v;
  }
  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < lo || v > hi)
      fail(n, key,
           "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], got '" + (n.IsScalar() ? n.Scalar() : std::string("a collection")) + "'");
    return v;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "expected a non-empty string");
    return n.Scalar();
  }
  const YAML::Node list(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, key, "expected a non-empty list");
    return n;
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// A YAML value as JSON text: numbers and booleans as such, other scalars as strings.
std::string jsonOf(const YAML::Node& n) {
  if (n.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (i) out += ",";
      out += jsonOf(n[i]);
    }
    return out + "]";
  }
  double v = 0.0;
  if (n.IsScalar() && YAML::convert<double>::decode(n, v) && std::isfinite(v)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  std::string out = "\"";
  for (char ch : n.IsScalar() ? n.Scalar() : std::string())
    out += (ch == '"' || ch == '\\') ? std::string{'\\', ch} : std::string{ch};
  return out + "\"";
}

void readScenes(const SpecReader& r, const YAML::Node& n, SweepSpec& spec) {
  const std::filesystem::path folder = std::filesystem::path(spec.path).parent_path();
  for (std::size_t i = 0; i < r.list(n, "scenes").size(); ++i) {
    const std::string file = r.text(n[i], "scenes[" + std::to_string(i) + "]");
    const std::filesystem::path p(file);
    spec.scenes.push_back(file);
    spec.scene_paths.push_back((p.is_absolute() ? p : folder / p).lexically_normal().string());
    spec.scene_texts.push_back(readTextFile(spec.scene_paths.back(), "scene file"));
  }
}

void readGenerate(const SpecReader& r, const YAML::Node& n, SweepSpec& spec) {
  r.checkKeys(n, "generate", kGenerateKeys);
  SweepGenerator& g = spec.generate;
  if (!n["count"]) r.fail(n, "generate.count", "missing; expected the number of scenes");
  g.count = std::size_t(r.integer(n["count"], "generate.count", 1, 10000));
  if (n["seed"]) g.seed = std::uint64_t(r.integer(n["seed"], "generate.seed", 0, 1ll << 62));
  if (n["edges"]) g.edges = std::size_t(r.integer(n["edges"], "generate.edges", 3, 1000));
  if (n["camera"]) {
    bool camera = true;
    if (!YAML::convert<bool>::decode(n["camera"], camera))
      r.fail(n["camera"], "generate.camera", "expected true or false");
    g.camera = camera;
  }
  for (std::size_t k = 0; k < g.count; ++k) {
    spec.scenes.push_back("generated:" + std::to_string(g.seed + k));
    spec.scene_paths.push_back(spec.scenes.back());
    spec.scene_texts.push_back(generatedSceneYaml(g, k));
  }
}

void readGrid(const SpecReader& r, const YAML::Node& n, SweepSpec& spec) {
  if (!n.IsMap()) r.fail(n, "grid", "expected a mapping of scene keys to lists of values");
  for (const auto& kv : n) {
    const std::string key = "grid." + kv.first.Scalar();
    SweepAxis axis{kv.first.Scalar(), {}, {}};
    if (axis.key.find("..") != std::string::npos || axis.key.front() == '.' ||
        axis.key.back() == '.')
      r.fail(kv.first, key, "expected a dotted scene key such as uncertainty.friction");
    for (const YAML::Node& v : r.list(kv.second, key)) {
      if (v.IsMap()) r.fail(v, key, "expected a number, a string or a list as a value");
      YAML::Emitter e;
      e << YAML::Flow << v;
      axis.yaml.emplace_back(e.c_str());
      axis.json.push_back(jsonOf(v));
    }
    spec.grid.push_back(std::move(axis));
  }
}

void readSensings(const SpecReader& r, const YAML::Node& n, SweepSpec& spec) {
  for (std::size_t i = 0; i < r.list(n, "sensing").size(); ++i) {
    const std::string key = "sensing[" + std::to_string(i) + "]";
    std::vector<Sensing> s;
    for (const YAML::Node& item : r.list(n[i], key)) {
      const auto parsed = parseSensing(item.IsScalar() ? item.Scalar() : "");
      if (!parsed) r.fail(item, key, "expected a list of force, position, vision");
      s.push_back(*parsed);
    }
    spec.sensings.push_back(std::move(s));
  }
}

void readPlanner(const SpecReader& r, const YAML::Node& n, SweepSpec& spec) {
  r.checkKeys(n, "planner", kPlannerKeys);
  PlannerOptions& o = spec.planner;
  if (n["timeout"]) o.timeout_s = r.number(n["timeout"], "planner.timeout");
  if (n["margin"]) o.robust_margin_deg = r.number(n["margin"], "planner.margin");
  if (n["directions"])
    o.uniform_directions =
        int(r.integer(n["directions"], "planner.directions", 4, PlannerOptions::kMaxDirections));
  if (n["beam"])
    o.beam = int(r.integer(n["beam"], "planner.beam", 0, PlannerOptions::kMaxLevelNodes));
  if (n["max_level_nodes"])
    o.max_level_nodes = int(r.integer(n["max_level_nodes"], "planner.max_level_nodes", 1,
                                      PlannerOptions::kMaxLevelNodes));
  if (n["max_steps"])
    o.max_steps = int(r.integer(n["max_steps"], "planner.max_steps", 1, PlannerOptions::kMaxSteps));
  if (const std::string why = o.invalidReason(); !why.empty()) r.fail(n, "planner", why);
}

void readRuns(const SpecReader& r, const YAML::Node& root, SweepSpec& spec) {
  spec.trials = r.integer(root["trials"], "trials", 0, SweepSpec::kMaxTrials);
  if (const YAML::Node k = root["inflate"]) {
    spec.inflate.clear();
    const YAML::Node list = k.IsSequence() ? k : YAML::Node(std::vector<YAML::Node>{k});
    for (const YAML::Node& v : r.list(list, "inflate")) {
      const double x = r.number(v, "inflate");
      if (!(x > 0.0 && x <= 100.0)) r.fail(v, "inflate", "expected factors in (0, 100]");
      spec.inflate.push_back(x);
    }
  }
  if (root["seed"]) spec.seed = std::uint64_t(r.integer(root["seed"], "seed", 0, (1ll << 62)));
}

// Reads the base scenes and every case's scene once, so that a bad grid value fails
// before any planning.
void checkCaseScenes(const SweepSpec& spec) {
  for (std::size_t index = 0; index < spec.caseCount(); index += spec.sensings.size())
    caseScene(spec, spec.caseAt(index));
}

}  // namespace

std::size_t SweepSpec::caseCount() const {
  std::size_t n = scenes.size() * sensings.size();
  for (const SweepAxis& a : grid) n *= a.yaml.size();
  return n;
}

SweepCase SweepSpec::caseAt(std::size_t index) const {
  SweepCase c;
  c.index = index;
  c.sensing = index % sensings.size();
  index /= sensings.size();
  c.values.resize(grid.size());
  for (std::size_t k = grid.size(); k-- > 0;) {
    c.values[k] = index % grid[k].yaml.size();
    index /= grid[k].yaml.size();
  }
  c.scene = index;
  return c;
}

std::uint64_t SweepSpec::caseSeed(std::size_t index) const {
  return Executor::trialSeed(seed, index);
}

SweepSpec readSweepSpec(const std::string& path) {
  SweepSpec spec;
  spec.path = path;
  const std::string text = readTextFile(path, "sweep file");
  const YAML::Node root = yaml::loadDocument(text, path);
  const SpecReader r(path);
  if (!root) throw InputError(path + ": the file is empty; expected a sweep mapping");
  r.checkKeys(root, "", kTopKeys);
  for (const char* key : {"version", "name", "sensing", "trials"})
    if (!root[key]) r.fail(root, key, "missing; expected it (docs/SWEEP_FORMAT.md)");
  if (!root["scenes"] && !root["generate"])
    r.fail(root, "scenes", "missing; expected scene files, generated scenes or both");
  r.integer(root["version"], "version", 1, 1);
  spec.name = r.text(root["name"], "name");
  if (root["scenes"]) readScenes(r, root["scenes"], spec);
  if (root["generate"]) readGenerate(r, root["generate"], spec);
  if (root["grid"]) readGrid(r, root["grid"], spec);
  readSensings(r, root["sensing"], spec);
  readRuns(r, root, spec);
  if (root["planner"]) readPlanner(r, root["planner"], spec);
  if (spec.caseCount() > SweepSpec::kMaxCases)
    r.fail(root, "grid",
           "names " + std::to_string(spec.caseCount()) + " cases; expected at most 10000000");
  std::uint64_t h = fnv1a(text, 14695981039346656037ull);
  for (const std::string& t : spec.scene_texts) h = fnv1a(t, h ^ 0xff);
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  spec.digest = buf;
  checkCaseScenes(spec);
  return spec;
}

}  // namespace viscon::app
