#include "viscon/io/plan_reader.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <functional>
#include <numbers>
#include <set>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/text_file.h"
#include "viscon/planning/planner.h"

namespace viscon {

namespace {

using nlohmann::json;

constexpr PlanStatus kStatuses[] = {PlanStatus::kFound,        PlanStatus::kInfeasible,
                                    PlanStatus::kStepLimit,    PlanStatus::kPruned,
                                    PlanStatus::kTimeout,
                                    PlanStatus::kInvalidStart, PlanStatus::kInvalidGoal};

constexpr const char* kPredicates = "contact, contact_normal, stick, release, visual or position";

const char* typeName(const json& j) {
  return j.type_name();
}

// Validation with messages "SOURCE: KEY: problem; expected FORM".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem,
                         const std::string& expected = "") const {
    std::string m = source_ + ": " + key + ": " + problem;
    if (!expected.empty()) m += "; expected " + expected;
    throw InputError(m);
  }

  const json& member(const json& object, const std::string& name, const std::string& key) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(join(key, name), "missing");
    return *it;
  }
  const json* optional(const json& object, const std::string& name) const {
    const auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }
  static std::string join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }
  static std::string index(const std::string& key, std::size_t i) {
    return key + "[" + std::to_string(i) + "]";
  }

  void object(const json& j, const std::string& key) const {
    if (!j.is_object()) fail(key, std::string("got ") + typeName(j), "an object");
  }
  void array(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, std::string("got ") + typeName(j), "an array");
  }
  std::string string(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, std::string("got ") + typeName(j), "a string");
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, std::string("got ") + typeName(j), "a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "not finite", "a finite number");
    return v;
  }
  Vec2 point(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 2)
      fail(key,
           std::string("got ") + (j.is_array()
                                      ? "an array of " + std::to_string(j.size()) + " values"
                                      : std::string(typeName(j))),
           "[x, y]");
    return Vec2(number(j[0], index(key, 0)), number(j[1], index(key, 1)));
  }
  // A direction, returned as given unless its length over- or underflows (1e300 times a
  // unit vector): then as the unit vector, scaled first by its largest component.
  Vec2 direction(const json& j, const std::string& key) const {
    const Vec2 v = point(j, key);
    const double largest = v.cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) fail(key, "zero vector", "a non-zero direction [x, y]");
    const double n = v.norm();
    if (std::isfinite(n) && n >= 1e-150 && n <= 1e150) return v;
    return (v / largest).normalized();
  }
  std::vector<Segment> segments(const json& j, const std::string& key) const {
    array(j, key);
    std::vector<Segment> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string k = index(key, i);
      if (!j[i].is_array() || j[i].size() != 2) fail(k, "not a segment", "[[x, y], [x, y]]");
      const Segment s{point(j[i][0], index(k, 0)), point(j[i][1], index(k, 1))};
      if (s.a == s.b)
        fail(k, "zero length (both ends " + format(s.a) + ")", "two distinct end points");
      out.push_back(s);
    }
    return out;
  }
  Polygon ring(const json& j, const std::string& key) const {
    array(j, key);
    std::vector<Vec2> v;
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(point(j[i], index(key, i)));
    return Polygon::anyOrientation(std::move(v), source_ + ": " + key);
  }
  PolygonSet region(const json& j, const std::string& key) const {
    array(j, key);
    PolygonSet out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string k = index(key, i);
      object(j[i], k);
      Polygon outer = ring(member(j[i], "outer", k), join(k, "outer"));
      std::vector<Polygon> holes;
      if (const json* h = optional(j[i], "holes")) {
        array(*h, join(k, "holes"));
        for (std::size_t m = 0; m < h->size(); ++m)
          holes.push_back(ring((*h)[m], index(join(k, "holes"), m)));
      }
      const PolygonSet piece(
          PolygonWithHoles(std::move(outer), std::move(holes), source_ + ": " + k));
      out = i == 0 ? piece : out.unionWith(piece);
    }
    return out;
  }

  PlanStep step(const json& j, const std::string& key) const;
  void terminate(const json& j, const std::string& key, PlanStep& s) const;

 private:
  std::string source_;
};

void Reader::terminate(const json& j, const std::string& key, PlanStep& s) const {
  object(j, key);
  const std::string on = string(member(j, "on", key), join(key, "on"));
  if (on == "contact") {
    s.stop = StopOn::kContact;
  } else if (on == "contact_normal") {
    s.stop = StopOn::kContact;
    s.stop_normal = direction(member(j, "normal", key), join(key, "normal")).normalized();
    const double cone = number(member(j, "cone_deg", key), join(key, "cone_deg"));
    if (!(cone >= 0.0 && cone < 90.0))
      fail(join(key, "cone_deg"), "got " + format(cone), "degrees in [0, 90)");
    s.stop_normal_cone = cone * std::numbers::pi / 180.0;
  } else if (on == "stick") {
    s.stop = StopOn::kStick;
  } else if (on == "visual") {
    s.stop = StopOn::kCrossing;
    s.stop_surface = string(member(j, "surface", key), join(key, "surface"));
    if (s.stop_surface.empty()) fail(join(key, "surface"), "empty", "a feature name");
    // Only the named surface is watched, so every other one is ignored already.
    if (const json* ignore = optional(j, "ignore")) {
      array(*ignore, join(key, "ignore"));
      for (std::size_t i = 0; i < ignore->size(); ++i)
        string((*ignore)[i], index(join(key, "ignore"), i));
    }
  } else if (on == "position") {
    s.stop = StopOn::kRegion;
    s.stop_region = region(member(j, "region", key), join(key, "region"));
    if (s.stop_region.empty()) fail(join(key, "region"), "empty", "a non-empty region");
  } else if (on == "release") {
    // Contact lost; `travel` bounds the distance between losing contact and the firing.
    s.stop = StopOn::kRelease;
    s.stop_travel = number(member(j, "travel", key), join(key, "travel"));
    if (!(s.stop_travel >= 0.0))
      fail(join(key, "travel"), "got " + format(s.stop_travel), "a distance >= 0");
  } else if (on == "time") {
    fail(join(key, "on"), "'time' is not supported by this version of viscon", kPredicates);
  } else {
    fail(join(key, "on"), "unknown predicate '" + on + "'", kPredicates);
  }
}

PlanStep Reader::step(const json& j, const std::string& key) const {
  object(j, key);
  PlanStep s;
  const std::string action = string(member(j, "action", key), join(key, "action"));
  if (action == "move") {
    s.action = PlanStep::Action::kMove;
    s.velocity = direction(member(j, "velocity", key), join(key, "velocity"));
  } else if (action == "along_surface") {
    s.action = PlanStep::Action::kAlongSurface;
    s.surface = string(member(j, "surface", key), join(key, "surface"));
    if (s.surface.empty()) fail(join(key, "surface"), "empty", "a feature name");
    const std::string d = string(member(j, "direction", key), join(key, "direction"));
    if (d != "toward_camera" && d != "away_from_camera")
      fail(join(key, "direction"), "unknown direction '" + d + "'",
           "toward_camera or away_from_camera");
    s.toward_camera = d == "toward_camera";
    if (const json* v = optional(j, "velocity")) s.velocity = direction(*v, join(key, "velocity"));
  } else if (action == "visual_compliant") {
    s.action = PlanStep::Action::kVisualCompliant;
    s.velocity = Vec2::Zero();
    // The target (the goal's centre, or a feature's name) follows from the expected set:
    // validated, not kept.
    if (const json* t = optional(j, "target"); t && !t->is_string()) point(*t, join(key, "target"));
  } else {
    fail(join(key, "action"), "unknown action '" + action + "'",
         "move, along_surface or visual_compliant");
  }
  terminate(member(j, "terminate", key), join(key, "terminate"), s);
  const json& expected = member(j, "expected", key);
  if (!expected.is_null()) {
    object(expected, join(key, "expected"));
    if (const json* seg = optional(expected, "segments"))
      s.expected_segments = segments(*seg, join(key, "expected.segments"));
    if (const json* reg = optional(expected, "region"))
      s.expected_region = region(*reg, join(key, "expected.region"));
  }
  if (const json* pre = optional(j, "preimage")) s.preimage = region(*pre, join(key, "preimage"));
  if (const json* pre = optional(j, "preimage_segments"))
    s.preimage_segments = segments(*pre, join(key, "preimage_segments"));
  return s;
}

// Finds the first key given twice in one object (nlohmann would keep the last silently),
// as a path such as steps[0].velocity; a parser callback that keeps every value.
class DuplicateKeys {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (!frames_.empty() && frames_.back().array &&
        (event == E::value || event == E::object_start || event == E::array_start))
      ++frames_.back().index;
    if (event == E::object_start || event == E::array_start) {
      frames_.push_back({event == E::array_start, -1, "", {}});
    } else if (event == E::object_end || event == E::array_end) {
      if (!frames_.empty()) frames_.pop_back();
    } else if (event == E::key && !frames_.empty()) {
      Frame& f = frames_.back();
      f.key = parsed.is_string() ? parsed.get<std::string>() : std::string();
      if (!f.keys.insert(f.key).second && first_.empty()) first_ = path();
    }
    return true;
  }
  /// Empty when every key was given once.
  const std::string& first() const { return first_; }

 private:
  struct Frame {
    bool array = false;
    long index = -1;
    std::string key;
    std::set<std::string> keys;
  };
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_)
      out += f.array ? "[" + std::to_string(f.index) + "]" : (out.empty() ? "" : ".") + f.key;
    return out;
  }
  std::vector<Frame> frames_;
  std::string first_;
};

// "SOURCE:LINE:COL" of byte offset `byte` (1-based, as nlohmann reports it) in `text`.
std::string position(std::string_view text, std::size_t byte, const std::string& source) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return source + ":" + std::to_string(line) + ":" + std::to_string(col);
}

}  // namespace

namespace {

Plan readPlan(const json& j, const std::string& source);

}  // namespace

Plan parsePlanJson(std::string_view json_text, const std::string& source) {
  json j;
  DuplicateKeys duplicates;
  try {
    j = json::parse(json_text.begin(), json_text.end(), std::ref(duplicates));
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line …: ".
    if (const auto at = what.find(": "); at != std::string::npos) what = what.substr(at + 2);
    throw InputError(position(json_text, e.byte, source) + ": malformed JSON: " + what);
  } catch (const json::out_of_range& e) {
    // A number beyond the double range ("1e999"): nlohmann reports no position for it.
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    throw InputError(source + ": malformed JSON: " + what);
  } catch (const json::exception& e) {
    throw InputError(source + ": malformed JSON: " + e.what());
  }
  if (!duplicates.first().empty())
    throw InputError(source + ": " + duplicates.first() +
                     ": duplicate key; expected each key once in an object");
  try {
    return readPlan(j, source);
  } catch (const json::exception& e) {
    // The reader checks each value's type before it converts it; this is the last guard.
    throw InputError(source + ": unexpected value: " + e.what());
  }
}

namespace {

Plan readPlan(const json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) r.fail("(top level)", std::string("got ") + typeName(j), "a JSON object");
  const std::string format = r.string(r.member(j, "format", ""), "format");
  if (format != "viscon-plan/1")
    r.fail("format", "unsupported format '" + format + "'", "\"viscon-plan/1\"");
  Plan plan;
  plan.scene = r.string(r.member(j, "scene", ""), "scene");
  if (plan.scene.empty()) r.fail("scene", "empty", "the scene's name");
  const std::string status = r.string(r.member(j, "status", ""), "status");
  bool known = false;
  for (const PlanStatus s : kStatuses)
    if (toString(s) == status) {
      plan.status = s;
      known = true;
    }
  if (!known)
    r.fail("status", "unknown status '" + status + "'",
           "found, infeasible, step_limit, pruned, timeout, invalid_start or invalid_goal");
  const json& sensing = r.member(j, "sensing", "");
  r.array(sensing, "sensing");
  for (std::size_t i = 0; i < sensing.size(); ++i) {
    const std::string name = r.string(sensing[i], Reader::index("sensing", i));
    const auto s = parseSensing(name);
    if (!s)
      r.fail(Reader::index("sensing", i), "unknown sensing '" + name + "'",
             "force, position or vision");
    plan.sensing.push_back(*s);
  }
  if (const json* ms = r.optional(j, "planning_ms")) {
    plan.planning_ms = r.number(*ms, "planning_ms");
    if (plan.planning_ms < 0.0) r.fail("planning_ms", "negative", "milliseconds >= 0");
  }
  if (const json* m = r.optional(j, "message")) plan.message = r.string(*m, "message");
  if (const json* b = r.optional(j, "backprojections")) {
    if (!b->is_number_unsigned())
      r.fail("backprojections", std::string("got ") + typeName(*b), "a count >= 0");
    plan.backprojections = b->get<std::size_t>();
  }
  const json& steps = r.member(j, "steps", "");
  r.array(steps, "steps");
  if (steps.size() > static_cast<std::size_t>(PlannerOptions::kMaxSteps))
    r.fail("steps", std::to_string(steps.size()) + " steps",
           "at most " + std::to_string(PlannerOptions::kMaxSteps) + " (the planner's limit)");
  for (std::size_t i = 0; i < steps.size(); ++i)
    plan.steps.push_back(r.step(steps[i], Reader::index("steps", i)));
  if (plan.status == PlanStatus::kFound && plan.steps.empty())
    r.fail("steps", "empty, but the status is 'found'", "at least one step");
  return plan;
}

}  // namespace

Plan readPlanFile(const std::string& path) {
  return parsePlanJson(readTextFile(path, "plan file"), path);
}

}  // namespace viscon
