#include "viscon/io/scene_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>

#include "../common/yaml_document.h"
#include "viscon/camera/camera2d.h"
#include "viscon/common/error.h"
#include "viscon/common/spelling.h"
#include "viscon/common/text_file.h"
#include "viscon/geometry/polygon.h"

namespace viscon {

namespace {

constexpr double kMaxCoordinate = 1e6;  // metres: 1000 km

// Reads one YAML document into a Scene, naming file, line, column and key in every
// message. Keys are spelled as dotted paths ("uncertainty.control_cone_deg").
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  std::vector<std::string> warnings;

  std::string where(const YAML::Node& node) const { return yaml::where(source_, node.Mark()); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    throw InputError(where(node) + ": " + key + ": " + message);
  }

  void requireMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(node, key, "expected a mapping of keys to values");
  }

  // Warns about keys of `node` not in `allowed`, suggesting the near miss of a typo.
  void checkKeys(const YAML::Node& node, const std::string& key,
                 std::initializer_list<const char*> allowed) {
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto& kv : node) {
      const std::string name = kv.first.Scalar();
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string list;
      for (const std::string& a : names) list += (list.empty() ? "" : ", ") + a;
      warnings.push_back(where(kv.first) + ": " + join(key, name) + ": unknown key, ignored" +
                         didYouMean(name, names) + " (known keys here: " + list + ")");
    }
  }

  static std::string join(const std::string& parent, const std::string& child) {
    return parent.empty() ? child : parent + "." + child;
  }

  YAML::Node required(const YAML::Node& map, const std::string& parent, const char* name) const {
    const YAML::Node n = map[name];
    if (!n || n.IsNull()) fail(map, join(parent, name), "required key is missing");
    return n;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a number");
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(node, key, "expected a finite number, got '" + node.Scalar() + "'");
    return v;
  }

  double numberIn(const YAML::Node& node, const std::string& key, double lo, double hi,
                  bool hi_open, const char* form) const {
    const double v = number(node, key);
    if (v < lo || v > hi || (hi_open && v == hi))
      fail(node, key, "expected " + std::string(form) + ", got " + node.Scalar());
    return v;
  }

  int integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
    if (!node.IsScalar()) fail(node, key, "expected an integer");
    long long v = 0;
    try {
      v = node.as<long long>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected an integer, got '" + node.Scalar() + "'");
    }
    if (v < lo || v > hi)
      fail(node, key, "expected an integer in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + node.Scalar());
    return static_cast<int>(v);
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, key, "expected a non-empty string");
    return node.Scalar();
  }

  // A coordinate or length in metres: finite and at most kMaxCoordinate in magnitude, so
  // that differences, areas and view boxes of the scene never overflow.
  double coordinate(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (!(std::abs(v) <= kMaxCoordinate))
      fail(node, key,
           "got " + node.Scalar() + "; expected a coordinate of magnitude at most 1e6 (metres)");
    return v;
  }

  Vec2 point(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, key, "expected a point [x, y]");
    return Vec2(coordinate(node[0], key + "[0]"), coordinate(node[1], key + "[1]"));
  }

  std::vector<Vec2> points(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(node, key, "expected a list of points [[x, y], ...]");
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back(point(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  // A simple counter-clockwise polygon, validated exactly by viscon::Polygon.
  std::vector<Vec2> polygon(const YAML::Node& node, const std::string& key) const {
    std::vector<Vec2> pts = points(node, key);
    try {
      Polygon check(pts, key);
    } catch (const InputError& e) {
      throw InputError(where(node) + ": " + e.what() +
                       "; expected a simple counter-clockwise polygon [[x, y], ...]");
    }
    return pts;
  }

  Scene read(const YAML::Node& root);

 private:
  void readWorld(const YAML::Node& node, Scene& scene);
  void readRobot(const YAML::Node& node, Scene& scene);
  void readCamera(const YAML::Node& node, Scene& scene);
  void readFeatures(const YAML::Node& node, Scene& scene);
  void readUncertainty(const YAML::Node& node, Scene& scene);
  void readGoal(const YAML::Node& node, Scene& scene);
  void readPlanner(const YAML::Node& node, Scene& scene);
  void readPuma(const YAML::Node& node, Scene& scene);
  Vec3 unitVector(const YAML::Node& node, const std::string& key) const;

  std::string source_;
};

Scene Reader::read(const YAML::Node& root) {
  if (!root || root.IsNull()) throw InputError(source_ + ": the file is empty; expected a scene mapping");
  requireMap(root, "(top level)");
  checkKeys(root, "", {"version", "name", "world", "robot", "camera", "features",
                       "uncertainty", "goal", "planner", "puma"});
  Scene scene;
  scene.source = source_;
  scene.version = integer(required(root, "", "version"), "version", 1, 1000);
  if (scene.version != 1)
    fail(root["version"], "version", "unsupported version " + std::to_string(scene.version) +
                                         "; expected 1");
  scene.name = string(required(root, "", "name"), "name");
  readWorld(required(root, "", "world"), scene);
  if (root["robot"]) readRobot(root["robot"], scene);
  if (root["camera"] && !root["camera"].IsNull()) readCamera(root["camera"], scene);
  if (root["features"] && !root["features"].IsNull()) readFeatures(root["features"], scene);
  readUncertainty(required(root, "", "uncertainty"), scene);
  readGoal(required(root, "", "goal"), scene);
  if (root["planner"]) readPlanner(root["planner"], scene);
  if (root["puma"] && !root["puma"].IsNull()) readPuma(root["puma"], scene);
  if (scene.planner.uses(Sensing::kVision) && !scene.camera)
    fail(root, "planner.sensing", "lists 'vision' but the scene has no camera; add a camera "
                                  "or use [force, position]");
  return scene;
}

void Reader::readWorld(const YAML::Node& node, Scene& scene) {
  requireMap(node, "world");
  checkKeys(node, "world", {"bounds", "obstacles"});
  const YAML::Node b = required(node, "world", "bounds");
  if (!b.IsSequence() || b.size() != 4)
    fail(b, "world.bounds", "expected [xmin, ymin, xmax, ymax]");
  scene.bounds =
      SceneBounds{coordinate(b[0], "world.bounds[0]"), coordinate(b[1], "world.bounds[1]"),
                  coordinate(b[2], "world.bounds[2]"), coordinate(b[3], "world.bounds[3]")};
  if (!(scene.bounds.xmin < scene.bounds.xmax) || !(scene.bounds.ymin < scene.bounds.ymax))
    fail(b, "world.bounds", "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
  const YAML::Node obs = node["obstacles"];
  if (!obs || obs.IsNull()) return;
  if (!obs.IsSequence()) fail(obs, "world.obstacles", "expected a list of {name, polygon}");
  std::set<std::string> names;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const std::string key = "world.obstacles[" + std::to_string(i) + "]";
    const YAML::Node o = obs[i];
    requireMap(o, key);
    checkKeys(o, key, {"name", "polygon"});
    SceneObstacle ob;
    ob.name = o["name"] ? string(o["name"], key + ".name") : "obstacle" + std::to_string(i);
    if (!names.insert(ob.name).second)
      fail(o, key + ".name", "duplicate obstacle name '" + ob.name + "'");
    ob.polygon = polygon(required(o, key, "polygon"), key + ".polygon ('" + ob.name + "')");
    scene.obstacles.push_back(std::move(ob));
  }
}

void Reader::readRobot(const YAML::Node& node, Scene& scene) {
  requireMap(node, "robot");
  checkKeys(node, "robot", {"shape", "point"});
  if (node["shape"] && !node["shape"].IsNull())
    scene.robot.shape = polygon(node["shape"], "robot.shape");
  if (node["point"]) scene.robot.point = point(node["point"], "robot.point");
}

void Reader::readCamera(const YAML::Node& node, Scene& scene) {
  requireMap(node, "camera");
  checkKeys(node, "camera", {"center", "look", "focal_length", "pixels", "width"});
  SceneCamera cam;
  cam.center = point(required(node, "camera", "center"), "camera.center");
  cam.look = point(required(node, "camera", "look"), "camera.look");
  if (!(cam.look.norm() > 0)) fail(node["look"], "camera.look", "expected a non-zero direction");
  const YAML::Node f = required(node, "camera", "focal_length");
  cam.focal_length = coordinate(f, "camera.focal_length");
  // A focal length below a micrometre makes the resolution bands (DESIGN §3) wider than
  // any scene, up to overflow.
  if (!(cam.focal_length >= 1e-6))
    fail(f, "camera.focal_length", "expected a number >= 1e-6 (metres), got " + f.Scalar());
  cam.pixels = integer(required(node, "camera", "pixels"), "camera.pixels", 1, 1 << 24);
  const YAML::Node w = required(node, "camera", "width");
  cam.width = coordinate(w, "camera.width");
  if (!(cam.width > 0)) fail(w, "camera.width", "expected a sensor width > 0 (metres)");
  scene.camera = cam;
}

void Reader::readFeatures(const YAML::Node& node, Scene& scene) {
  if (!node.IsSequence()) fail(node, "features", "expected a list of {name, point}");
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = "features[" + std::to_string(i) + "]";
    const YAML::Node f = node[i];
    requireMap(f, key);
    checkKeys(f, key, {"name", "point"});
    SceneFeature feat;
    feat.name = string(required(f, key, "name"), key + ".name");
    if (!names.insert(feat.name).second)
      fail(f, key + ".name", "duplicate feature name '" + feat.name + "'");
    feat.point = point(required(f, key, "point"), key + ".point");
    if (!scene.camera)
      fail(f, key, "feature '" + feat.name + "' needs a camera; add a 'camera' section");
    const Camera2D cam = Camera2D::fromCentre(
        scene.camera->center, scene.camera->look, scene.camera->focal_length,
        LineSensor::fromSize(scene.camera->width, scene.camera->pixels));
    const Projection p = cam.project(feat.point);
    if (!p.ok())
      fail(f["point"], key + ".point",
           "feature '" + feat.name + "' is " + std::string(toString(p.status)) +
               " of the camera; expected a point in front of it (depth > 0)");
    scene.features.push_back(std::move(feat));
  }
}

void Reader::readUncertainty(const YAML::Node& node, Scene& scene) {
  requireMap(node, "uncertainty");
  checkKeys(node, "uncertainty", {"start", "control_cone_deg", "position_sensing",
                                  "force_normal_deg", "friction", "visual_px"});
  SceneUncertainty& u = scene.uncertainty;
  const YAML::Node start = required(node, "uncertainty", "start");
  requireMap(start, "uncertainty.start");
  checkKeys(start, "uncertainty.start", {"center", "radius"});
  u.start_center = point(required(start, "uncertainty.start", "center"), "uncertainty.start.center");
  u.start_radius = numberIn(required(start, "uncertainty.start", "radius"),
                            "uncertainty.start.radius", 0, kMaxCoordinate, false,
                            "a radius in [0, 1e6] (metres)");
  if (!scene.bounds.contains(u.start_center))
    fail(start["center"], "uncertainty.start.center", "the start lies outside world.bounds");
  u.control_cone_deg = numberIn(required(node, "uncertainty", "control_cone_deg"),
                                "uncertainty.control_cone_deg", 0, 90, true,
                                "an angle in degrees in [0, 90)");
  if (node["position_sensing"])
    u.position_sensing = numberIn(node["position_sensing"], "uncertainty.position_sensing", 0,
                                  kMaxCoordinate, false, "a distance in [0, 1e6] (metres)");
  if (node["force_normal_deg"])
    u.force_normal_deg = numberIn(node["force_normal_deg"], "uncertainty.force_normal_deg", 0,
                                  90, true, "an angle in degrees in [0, 90)");
  if (node["friction"])
    u.friction = numberIn(node["friction"], "uncertainty.friction", 0, 1e9, false,
                          "a Coulomb coefficient in [0, 1e9]");
  if (node["visual_px"])
    u.visual_px = numberIn(node["visual_px"], "uncertainty.visual_px", 0, 1e9, false,
                           "a number of pixels in [0, 1e9]");
}

void Reader::readGoal(const YAML::Node& node, Scene& scene) {
  requireMap(node, "goal");
  checkKeys(node, "goal", {"edge", "region"});
  const bool has_edge = node["edge"] && !node["edge"].IsNull();
  const bool has_region = node["region"] && !node["region"].IsNull();
  if (has_edge == has_region)
    fail(node, "goal", "expected exactly one of 'edge: {from, to}' or 'region: [[x, y], ...]'");
  SceneGoal& g = scene.goal;
  if (has_edge) {
    const YAML::Node e = node["edge"];
    requireMap(e, "goal.edge");
    checkKeys(e, "goal.edge", {"from", "to"});
    g.kind = SceneGoal::Kind::kEdge;
    g.from = point(required(e, "goal.edge", "from"), "goal.edge.from");
    g.to = point(required(e, "goal.edge", "to"), "goal.edge.to");
    if ((g.to - g.from).norm() <= 1e-12 * std::max(1.0, g.from.norm()))
      fail(e, "goal.edge", "zero-length goal edge; expected distinct 'from' and 'to'");
    if (!scene.bounds.contains(g.from) || !scene.bounds.contains(g.to))
      fail(e, "goal.edge", "the goal edge leaves world.bounds");
  } else {
    g.kind = SceneGoal::Kind::kRegion;
    g.region = polygon(node["region"], "goal.region");
    for (const Vec2& p : g.region)
      if (!scene.bounds.contains(p)) fail(node["region"], "goal.region", "the goal region leaves world.bounds");
  }
}

void Reader::readPlanner(const YAML::Node& node, Scene& scene) {
  requireMap(node, "planner");
  checkKeys(node, "planner", {"sensing", "max_steps"});
  if (node["sensing"]) {
    const YAML::Node s = node["sensing"];
    if (!s.IsSequence() || s.size() == 0)
      fail(s, "planner.sensing", "expected a non-empty list drawn from [force, position, vision]");
    scene.planner.sensing.clear();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string key = "planner.sensing[" + std::to_string(i) + "]";
      const std::optional<Sensing> v = parseSensing(string(s[i], key));
      if (!v) fail(s[i], key, "unknown sensing '" + s[i].Scalar() + "'; expected force, position or vision");
      if (scene.planner.uses(*v)) fail(s[i], key, "'" + s[i].Scalar() + "' is listed twice");
      scene.planner.sensing.push_back(*v);
    }
  }
  if (node["max_steps"]) scene.planner.max_steps = integer(node["max_steps"], "planner.max_steps", 1, 64);
}

Vec3 Reader::unitVector(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, key, "expected a direction [x, y, z]");
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    v[i] = numberIn(node[i], key + "[" + std::to_string(i) + "]", -100, 100, false,
                    "a number in [-100, 100]");
  if (!(v.norm() >= 1e-6)) fail(node, key, "expected a non-zero direction");
  return v.normalized();
}

// The `puma:` block is read strictly: it configures a robot, so an unknown key (a typo that
// would silently leave a default in place) is an error, not a warning.
void Reader::readPuma(const YAML::Node& node, Scene& scene) {
  requireMap(node, "puma");
  const std::vector<std::string> known{"origin", "x_axis", "y_axis", "scale", "camera_rate",
                                       "latency_frames"};
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), name) == known.end())
      fail(kv.first, join("puma", name),
           "unknown key" + didYouMean(name, known) +
               " (known keys here: origin, x_axis, y_axis, scale, camera_rate, latency_frames)");
  }
  ScenePuma p;
  if (node["origin"]) {
    const YAML::Node o = node["origin"];
    if (!o.IsSequence() || o.size() != 3) fail(o, "puma.origin", "expected a point [x, y, z] (metres)");
    for (int i = 0; i < 3; ++i)
      p.origin[i] = numberIn(o[i], "puma.origin[" + std::to_string(i) + "]", -10, 10, false,
                             "a coordinate in [-10, 10] (metres)");
  }
  if (node["x_axis"]) p.x_axis = unitVector(node["x_axis"], "puma.x_axis");
  if (node["y_axis"]) p.y_axis = unitVector(node["y_axis"], "puma.y_axis");
  if (!(std::abs(p.x_axis.dot(p.y_axis)) <= 1e-6))
    fail(node, "puma.y_axis", "expected a direction perpendicular to puma.x_axis (|x·y| <= 1e-6)");
  p.y_axis = (p.y_axis - p.y_axis.dot(p.x_axis) * p.x_axis).normalized();
  if (node["scale"])
    p.scale = numberIn(node["scale"], "puma.scale", 0, 10, false, "metres per scene unit in (0, 10]");
  if (!(p.scale > 0)) fail(node["scale"], "puma.scale", "expected metres per scene unit in (0, 10]");
  if (node["camera_rate"])
    p.camera_rate = numberIn(node["camera_rate"], "puma.camera_rate", 1, 1000, false,
                             "frames per second in [1, 1000]");
  if (node["latency_frames"])
    p.latency_frames = integer(node["latency_frames"], "puma.latency_frames", 0, 10);
  scene.puma = p;
}

}  // namespace

SceneReadResult parseScene(std::string_view yaml_text, const std::string& source) {
  const YAML::Node root = yaml::loadDocument(std::string(yaml_text), source);
  Reader reader(source);
  SceneReadResult out;
  try {
    out.scene = reader.read(root);
  } catch (const InputError& e) {
    throw SceneReadError(e.what(), std::move(reader.warnings));
  } catch (const YAML::Exception& e) {
    // yaml-cpp reports structural surprises (e.g. a scalar where a map was indexed).
    throw SceneReadError(yaml::where(source, e.mark) + ": malformed scene: " + e.msg,
                         std::move(reader.warnings));
  }
  out.warnings = std::move(reader.warnings);
  return out;
}

SceneReadResult readSceneFile(const std::string& path) {
  return parseScene(readTextFile(path, "scene file"), path);
}

}  // namespace viscon
