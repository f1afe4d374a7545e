// The scene of one sweep case: the base scene's YAML with the case's grid values put in,
// read again by the scene reader, so that an override is checked exactly as the same value
// written in a scene file.
#include <algorithm>
#include <sstream>

#include "common/yaml_document.h"
#include "sweep_spec.h"
#include "viscon/common/error.h"

namespace viscon::app {

namespace {

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// Sets the dotted `key` of `root` to `value`, creating mappings on the way.
void setKey(YAML::Node root, const std::string& key, const YAML::Node& value,
            const std::string& where) {
  const std::vector<std::string> parts = split(key);
  YAML::Node n = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!n[parts[i]]) n[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = n[parts[i]];
    if (!next.IsMap())
      throw InputError(where + ": " + key + ": " + parts[i] +
                       " is not a mapping in the scene; expected a dotted scene key");
    n.reset(next);
  }
  n[parts.back()] = value;
}

// camera.distance d: the camera moves along its viewing direction (its look unchanged) so
// that the goal's midpoint lies at depth d in front of it.
void setCameraDistance(YAML::Node root, const Scene& base, const YAML::Node& value,
                       const std::string& where) {
  double d = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, d) || !(d > 0.0 && d < 1e6))
    throw InputError(where + ": camera.distance: expected a distance in (0, 1e6) metres");
  if (!base.camera)
    throw InputError(where + ": camera.distance: scene " + base.source + " has no camera");
  const Vec2 mid =
      base.goal.kind == SceneGoal::Kind::kEdge ? Vec2(0.5 * (base.goal.from + base.goal.to)) : [&] {
        Vec2 m = Vec2::Zero();
        for (const Vec2& p : base.goal.region) m += p;
        return Vec2(m / double(base.goal.region.size()));
      }();
  const Vec2 look = base.camera->look.normalized();
  const Vec2 c = base.camera->center + ((mid - base.camera->center).dot(look) - d) * look;
  YAML::Node centre(YAML::NodeType::Sequence);
  centre.push_back(c.x());
  centre.push_back(c.y());
  centre.SetStyle(YAML::EmitterStyle::Flow);
  root["camera"]["center"] = centre;
}

// uncertainty.position_sensing_goal_fraction f: epsilon = f times the goal's length (its edge,
// or its region's width), e.g. the width of a hole whose floor the goal spans.
void setSensingFraction(YAML::Node root, const Scene& base, const YAML::Node& value,
                        const std::string& where) {
  double f = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, f) || !(f >= 0.0 && f <= 10.0))
    throw InputError(where +
                     ": uncertainty.position_sensing_goal_fraction: expected a "
                     "fraction in [0, 10] of the goal's length");
  double length = (base.goal.to - base.goal.from).norm();
  if (base.goal.kind == SceneGoal::Kind::kRegion) {
    double lo = base.goal.region.front().x(), hi = lo;
    for (const Vec2& p : base.goal.region) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
    length = hi - lo;
  }
  root["uncertainty"]["position_sensing"] = f * length;
}

// Refuses a grid key that the scene reader ignored (it warns about unknown keys).
void refuseIgnoredKeys(const SweepSpec& spec, const SceneReadResult& read) {
  for (const SweepAxis& axis : spec.grid)
    for (const std::string& w : read.warnings)
      if (w.find(": " + axis.key + ": ") != std::string::npos)
        throw InputError(spec.path + ": grid." + axis.key + ": not a key the scene reads (" + w +
                         "); expected a key of docs/SCENE_FORMAT.md or camera.distance");
}

}  // namespace

SceneReadResult caseScene(const SweepSpec& spec, const SweepCase& c) {
  std::string source;
  const std::string text = caseSceneText(spec, c, &source);
  SceneReadResult read = parseScene(text, source);
  refuseIgnoredKeys(spec, read);
  return read;
}

std::string caseSceneText(const SweepSpec& spec, const SweepCase& c, std::string* source) {
  const std::string& file = spec.scene_paths[c.scene];
  const std::string& text = spec.scene_texts[c.scene];
  *source = file;
  if (spec.grid.empty()) return text;
  YAML::Node root = yaml::loadDocument(text, file);
  std::string label;
  for (std::size_t k = 0; k < spec.grid.size(); ++k) {
    const SweepAxis& axis = spec.grid[k];
    const std::string& v = axis.yaml[c.values[k]];
    if (k) label += ", ";
    label += axis.key + "=" + v;
    const std::string where = spec.path + ": grid." + axis.key + " = " + v;
    if (axis.key == "camera.distance")
      setCameraDistance(root, parseScene(text, file).scene, YAML::Load(v), where);
    else if (axis.key == "uncertainty.position_sensing_goal_fraction")
      setSensingFraction(root, parseScene(text, file).scene, YAML::Load(v), where);
    else
      setKey(root, axis.key, YAML::Load(v), where);
  }
  YAML::Emitter out;
  out << root;
  *source = file + " [" + label + "]";
  return out.c_str();
}

}  // namespace viscon::app
