// The servo task file reader (docs/SERVO_TASKS.md), on yaml-cpp.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <set>

#include "../common/yaml_document.h"
#include "viscon/common/error.h"
#include "viscon/common/spelling.h"
#include "viscon/common/text_file.h"
#include "viscon/servo/servo_task.h"

namespace viscon {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A mapping of the task file with the keys it may hold; every access names the key path.
class Map {
 public:
  Map(const YAML::Node& node, std::string path, std::string file, std::set<std::string> keys)
      : node_(node), path_(std::move(path)), file_(std::move(file)), keys_(std::move(keys)) {
    if (!node_.IsMap()) error("", "expected a mapping");
    // yaml::loadDocument has checked that every key is a plain name, given once.
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!keys_.count(k)) {
        std::string list;
        for (const std::string& s : keys_) list += (list.empty() ? "" : ", ") + s;
        const std::vector<std::string> known(keys_.begin(), keys_.end());
        throw InputError(file_ + ": " + this->key(k) + ": unknown key" + didYouMean(k, known) +
                         " (expected one of: " + list + ")" + lineOf(kv.first));
      }
    }
  }
  // "FILE: PATH.KEY: what (line N)", the line of the key's value when it is there.
  [[noreturn]] void error(const std::string& key, const std::string& what) const {
    const std::string name = path_.empty() ? key : key.empty() ? path_ : path_ + "." + key;
    const YAML::Node at = !key.empty() && has(key) ? get(key) : node_;
    throw InputError(file_ + ": " + name + ": " + what + lineOf(at));
  }
  static std::string lineOf(const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    return m.line < 0 ? std::string() : " (line " + std::to_string(m.line + 1) + ")";
  }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node get(const std::string& key) const { return node_[key]; }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& file() const { return file_; }

  double number(const std::string& key, double fallback) const {
    if (!has(key)) return fallback;
    return scalar(get(key), key);
  }
  double scalar(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      error(key, "expected a number");
    }
    if (!std::isfinite(v)) error(key, "expected a finite number");
    return v;
  }
  int integer(const std::string& key, int fallback) const {
    if (!has(key)) return fallback;
    try {
      return get(key).as<int>();
    } catch (const YAML::Exception&) {
      error(key, "expected an integer");
    }
  }
  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    try {
      return get(key).as<bool>();
    } catch (const YAML::Exception&) {
      error(key, "expected true or false");
    }
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!get(key).IsScalar()) error(key, "expected a string");
    return get(key).as<std::string>();
  }
  std::vector<double> list(const std::string& key, std::size_t n) const {
    const YAML::Node l = get(key);
    if (!l.IsSequence() || l.size() != n)
      error(key, "expected a list of " + std::to_string(n) + " numbers");
    std::vector<double> v;
    for (const auto& x : l) v.push_back(scalar(x, key));
    return v;
  }
  Vec3 vec3(const std::string& key, const Vec3& fallback) const {
    if (!has(key)) return fallback;
    const auto v = list(key, 3);
    return Vec3(v[0], v[1], v[2]);
  }
  Vec2 vec2(const std::string& key, const Vec2& fallback) const {
    if (!has(key)) return fallback;
    const auto v = list(key, 2);
    return Vec2(v[0], v[1]);
  }
  JointVector joints(const std::string& key) const {
    const auto v = list(key, kArmJoints);
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = v[static_cast<std::size_t>(i)] * kDeg;
    return q;
  }
  Map child(const std::string& key, std::set<std::string> keys) const {
    return Map(get(key), this->key(key), file_, std::move(keys));
  }

 private:
  YAML::Node node_;
  std::string path_, file_;
  std::set<std::string> keys_;
};

double positive(const Map& m, const std::string& key, double fallback) {
  const double v = m.number(key, fallback);
  if (!(v > 0)) m.error(key, "expected a number > 0");
  return v;
}

ServoTask parse(const YAML::Node& root, const std::string& what) {
  const Map top(root, "", what,
                {"version", "name", "law", "camera", "tool", "cell", "feature", "start", "motion",
                 "model_error", "servo", "compare_without_correction"});
  ServoTask t;
  if (!top.has("version")) top.error("version", "missing (expected 1)");
  if (top.integer("version", 0) != 1) top.error("version", "expected 1");
  t.name = top.text("name", t.name);
  if (!top.has("law"))
    top.error("law", "missing (expected type1, type2, guarded_stop or vision_force)");
  const std::string law = top.text("law", "");
  if (law == "type1")
    t.law = ServoLawKind::kTypeOne;
  else if (law == "type2")
    t.law = ServoLawKind::kTypeTwo;
  else if (law == "guarded_stop")
    t.law = ServoLawKind::kGuardedStop;
  else if (law == "vision_force")
    t.law = ServoLawKind::kVisionForce;
  else
    top.error("law",
              "unknown law '" + law + "' (expected type1, type2, guarded_stop or vision_force)");

  if (top.has("camera")) {
    const Map c =
        top.child("camera", {"center", "look_at", "up", "focal_length", "sensor", "pixels"});
    for (const char* k : {"center", "look_at", "focal_length", "sensor", "pixels"})
      if (!c.has(k)) c.error(k, "missing");
    const Vec2 size = c.vec2("sensor", Vec2::Zero());
    const auto px = c.list("pixels", 2);
    if (!(size.x() > 0 && size.y() > 0))
      c.error("sensor", "expected [width, height] > 0 in metres");
    if (px[0] < 16 || px[1] < 16 || px[0] > 4096 || px[1] > 4096 || px[0] != std::floor(px[0]) ||
        px[1] != std::floor(px[1]))
      c.error("pixels", "expected [columns, rows], whole numbers in 16..4096");
    // The camera's frame is built from differences of these points: keep them in scale.
    for (const char* k : {"center", "look_at"})
      if (!(c.vec3(k, Vec3::Zero()).cwiseAbs().maxCoeff() <= 100.0))
        c.error(k, "expected coordinates of magnitude at most 100 (metres)");
    try {
      t.camera = Camera::lookAt(
          c.vec3("center", Vec3::Zero()), c.vec3("look_at", Vec3::Zero()),
          c.vec3("up", Vec3::UnitZ()), positive(c, "focal_length", 1),
          Sensor::fromSize(size.x(), size.y(), static_cast<int>(px[0]), static_cast<int>(px[1])));
    } catch (const InputError& e) {
      c.error("", e.what());
    }
  }
  if (top.has("tool")) {
    const Map m = top.child("tool", {"point", "marker_radius"});
    t.point_in_tool = m.vec3("point", t.point_in_tool);
    t.marker_radius = positive(m, "marker_radius", t.marker_radius);
  }
  if (top.has("cell")) {
    const Map m = top.child("cell", {"table_top", "table_center", "table_half_size", "block_center",
                                     "block_size", "hole_size", "goal_mark", "friction"});
    physics::WorkCell& c = t.cell;
    c.table_top = m.number("table_top", c.table_top);
    c.table_centre = m.vec2("table_center", c.table_centre);
    c.table_half_size = m.vec2("table_half_size", c.table_half_size);
    c.block_centre = m.vec2("block_center", c.block_centre);
    c.block_size = m.vec3("block_size", c.block_size);
    c.hole_size = positive(m, "hole_size", c.hole_size);
    c.goal_mark = m.vec2("goal_mark", c.goal_mark);
    c.friction = m.number("friction", c.friction);
    try {
      c.validate();
    } catch (const InputError& e) {
      m.error("", e.what());
    }
  }
  t.feature = top.text("feature", t.feature);
  if (t.law != ServoLawKind::kVisionForce && !t.cell.edge(t.feature))
    top.error("feature", "unknown edge '" + t.feature +
                             "' (expected block_px, block_nx, block_py, block_ny, hole_px, "
                             "hole_nx, hole_py or hole_ny)");

  if (top.has("start")) {
    const Map m = top.child("start", {"seed_joints", "joints", "point", "on_surface"});
    t.start.seed_joints = m.has("seed_joints") ? m.joints("seed_joints") : t.start.seed_joints;
    int given = 0;
    if (m.has("joints")) t.start.joints = m.joints("joints"), ++given;
    if (m.has("point")) t.start.point = m.vec3("point", Vec3::Zero()), ++given;
    if (m.has("on_surface")) {
      const Map s = m.child("on_surface", {"tau", "standoff", "shift"});
      t.start.on_surface = true;
      t.start.tau = s.number("tau", t.start.tau);
      t.start.standoff = s.number("standoff", t.start.standoff);
      t.start.shift = s.vec3("shift", t.start.shift);
      ++given;
    }
    if (given > 1) m.error("", "give one of joints, point and on_surface");
    if (given == 0 && t.law != ServoLawKind::kVisionForce)
      m.error("", "missing: give one of joints, point and on_surface");
  } else if (t.law != ServoLawKind::kVisionForce) {
    top.error("start", "missing");
  }
  if (!top.has("start") || !top.get("start")["seed_joints"]) {
    JointVector q;
    q << 0, std::numbers::pi / 4, -std::numbers::pi, 0, std::numbers::pi / 4, 0;
    t.start.seed_joints = q;
  }

  if (top.has("motion")) {
    const Map m =
        top.child("motion", {"speed", "tau_end", "travel", "velocity", "nominal_speed", "starts",
                             "start_radius", "seed", "desired_force", "converged_px", "tolerance"});
    t.speed = m.number("speed", t.speed);
    t.tau_end = m.number("tau_end", t.tau_end);
    t.travel = positive(m, "travel", t.travel);
    t.velocity = m.vec3("velocity", t.velocity);
    if (t.law == ServoLawKind::kGuardedStop && !(t.velocity.norm() > 0))
      m.error("velocity", "expected a non-zero velocity (m/s)");
    t.nominal_speed = positive(m, "nominal_speed", t.nominal_speed);
    t.starts = m.integer("starts", t.starts);
    if (t.starts < 1 || t.starts > 10000) m.error("starts", "expected 1..10000");
    if (m.has("start_radius")) {
      const auto r = m.list("start_radius", 2);
      if (!(r[0] > 0 && r[1] >= r[0]))
        m.error("start_radius", "expected [min, max] with 0 < min <= max");
      t.start_radius_min = r[0], t.start_radius_max = r[1];
    }
    const int seed = m.integer("seed", 1);
    if (seed < 0) m.error("seed", "expected an integer >= 0");
    t.start_seed = static_cast<std::uint64_t>(seed);
    t.desired_force = positive(m, "desired_force", t.desired_force);
    t.converged_px = positive(m, "converged_px", t.converged_px);
    t.tolerance = positive(m, "tolerance", t.tolerance);
  }
  if (top.has("model_error")) {
    const Map m = top.child("model_error", {"seed", "link_length_fraction", "joint_offset_deg",
                                            "camera_position", "camera_angle_deg"});
    const int seed = m.integer("seed", 1);
    if (seed < 0) m.error("seed", "expected an integer >= 0 (0: exact model)");
    t.model_seed = static_cast<std::uint64_t>(seed);
    PerturbationOptions& p = t.model_error;
    p.link_length_fraction = m.number("link_length_fraction", p.link_length_fraction);
    p.joint_offset = m.number("joint_offset_deg", p.joint_offset / kDeg) * kDeg;
    p.camera_position = m.number("camera_position", p.camera_position);
    p.camera_angle = m.number("camera_angle_deg", p.camera_angle / kDeg) * kDeg;
    std::string why;
    if (!p.isValid(&why)) m.error("", why);
  }
  if (top.has("servo")) {
    const Map m = top.child("servo", {"rate", "camera_rate", "latency_frames", "gain", "duration",
                                      "noise_px", "quantisation_px"});
    t.servo_rate = positive(m, "rate", t.servo_rate);
    t.camera_rate = positive(m, "camera_rate", t.camera_rate);
    if (t.camera_rate > t.servo_rate) m.error("camera_rate", "must not exceed servo.rate");
    t.latency_frames = m.integer("latency_frames", t.latency_frames);
    if (t.latency_frames < 0 || t.latency_frames > 16) m.error("latency_frames", "expected 0..16");
    t.gain = m.number("gain", t.gain);
    if (t.gain < 0) m.error("gain", "expected a number >= 0");
    t.duration = positive(m, "duration", t.duration);
    t.noise_px = m.number("noise_px", t.noise_px);
    if (t.noise_px < 0) m.error("noise_px", "expected a number >= 0");
    t.quantisation_px = m.number("quantisation_px", t.quantisation_px);
    if (t.quantisation_px < 0) m.error("quantisation_px", "expected a number >= 0");
  }
  t.compare_without_correction =
      top.boolean("compare_without_correction", t.compare_without_correction);
  try {
    t.validate();
  } catch (const InputError& e) {
    throw InputError(what + ": " + e.what());
  }
  return t;
}

}  // namespace

ServoTask parseServoTask(const std::string& yaml, const std::string& what) {
  const YAML::Node root = yaml::loadDocument(yaml, what);
  if (!root.IsMap()) throw InputError(what + ": expected a mapping of task keys");
  try {
    return parse(root, what);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own surprises (a conversion it refuses) still name the line.
    throw InputError(yaml::where(what, e.mark) + ": malformed task: " + e.msg);
  }
}

ServoTask readServoTask(const std::string& path) {
  return parseServoTask(readTextFile(path, "task file"), path);
}

}  // namespace viscon
