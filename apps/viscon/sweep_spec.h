// The sweep file of `viscon sweep` (docs/SWEEP_FORMAT.md): base scenes, a grid of
// overrides, the sensings to compare, the trials per plan; and the cases it names.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "viscon/io/scene_reader.h"
#include "viscon/planning/planner.h"
#include "viscon/scene/scene.h"

namespace viscon::app {

/// One grid axis: a dotted scene key (uncertainty.control_cone_deg) or camera.distance,
/// and its values, each kept as YAML flow text and as JSON text for the records.
struct SweepAxis {
  std::string key;
  std::vector<std::string> yaml;
  std::vector<std::string> json;
};

/// One case: a base scene, one value per grid axis and one sensing. Cases are numbered
/// scene-major, then the axes in file order, then the sensings.
struct SweepCase {
  std::size_t index = 0;
  std::size_t scene = 0;
  std::vector<std::size_t> values;  ///< per axis
  std::size_t sensing = 0;
};

/// `generate:`: `count` random scenes (planning/random_scene.h) with `edges` obstacle edges,
/// scene k from seed `seed + k`; with a camera above the goal and the goal's end points as
/// features when `camera`.
struct SweepGenerator {
  std::size_t count = 0;
  std::uint64_t seed = 1;
  std::size_t edges = 12;
  bool camera = true;
};

/// The scene file text of generated scene `k` (deterministic in the generator and k).
std::string generatedSceneYaml(const SweepGenerator& g, std::size_t k);

struct SweepSpec {
  static constexpr std::size_t kMaxCases = 10000000;
  static constexpr long long kMaxTrials = 100000000;

  std::string path;  ///< the sweep file
  std::string name;
  std::uint64_t seed = 1;  ///< case c's trials use Executor::trialSeed(caseSeed(c), i)
  /// As written in the file (for the records); "generated:SEED" for a generated scene.
  std::vector<std::string> scenes;
  std::vector<std::string> scene_paths;  ///< resolved against the sweep file's folder
  std::vector<std::string> scene_texts;  ///< their contents, read once
  SweepGenerator generate;               ///< after the listed scenes
  std::vector<SweepAxis> grid;
  std::vector<std::vector<Sensing>> sensings;
  long long trials = 0;  ///< model-world trials per found plan and inflation
  std::vector<double> inflate{1.0};
  PlannerOptions planner;
  /// FNV-1a of the sweep file and every scene file: shard files of another sweep (or of
  /// an edited one) are refused on resume and merge.
  std::string digest;

  std::size_t caseCount() const;
  SweepCase caseAt(std::size_t index) const;
  std::uint64_t caseSeed(std::size_t index) const;
};

/// Reads and validates the sweep file at `path`, and every case's scene: InputError
/// "PATH:LINE:COL: KEY: problem; expected FORM", or the scene reader's message for a grid
/// value the scene does not accept.
SweepSpec readSweepSpec(const std::string& path);

/// The scene of case `c`: its base scene with the case's overrides applied, validated by
/// the scene reader. Its source reads "FILE [key=value, ...]".
SceneReadResult caseScene(const SweepSpec& spec, const SweepCase& c);

/// The scene file text of case `c` (what caseScene reads), and in *source its name.
std::string caseSceneText(const SweepSpec& spec, const SweepCase& c, std::string* source);

}  // namespace viscon::app
