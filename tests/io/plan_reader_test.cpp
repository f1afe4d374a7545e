#include "viscon/io/plan_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "viscon/common/error.h"
#include "viscon/planning/planner.h"
#include "viscon/io/plan_json.h"

namespace viscon {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

PolygonSet rectangle(double x0, double y0, double x1, double y1) {
  return PolygonSet(Polygon::rectangle(Box({x0, y0}, {x1, y1})));
}

// A plan with every action, predicate and set kind the format has.
Plan everyKind() {
  Plan p;
  p.status = PlanStatus::kFound;
  p.scene = "every_kind";
  p.sensing = {Sensing::kForce, Sensing::kPosition, Sensing::kVision};
  p.planning_ms = 12.5;
  p.backprojections = 42;

  PlanStep visual;
  visual.velocity = Vec2(0.6, -0.8);
  visual.stop = StopOn::kCrossing;
  visual.stop_surface = "A";
  visual.expected_segments = {{{0.1, 0.9}, {0.4, 0.6}}};
  // A preimage with a hole and a second piece.
  visual.preimage = PolygonSet(PolygonWithHoles(Polygon::rectangle(Box({0, 0}, {1, 1})),
                                                {Polygon::rectangle(Box({0.4, 0.4}, {0.6, 0.6}))}))
                        .unionWith(rectangle(2, 0, 3, 1));

  PlanStep along;
  along.action = PlanStep::Action::kAlongSurface;
  along.surface = "A";
  along.toward_camera = false;
  along.velocity = Vec2(0.6, -0.8).normalized();
  along.stop = StopOn::kContact;
  along.expected_segments = {{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}};
  along.preimage_segments = {{{0.1, 0.9}, {0.4, 0.6}}};

  PlanStep normal;
  normal.velocity = Vec2(1, 0);
  normal.stop = StopOn::kContact;
  normal.stop_normal = Vec2(0, 1);
  normal.stop_normal_cone = 5.0 * kPi / 180.0;
  normal.expected_segments = {{{0, 0}, {1, 0}}};
  normal.preimage = rectangle(0, 0, 2, 2);

  PlanStep region;
  region.velocity = Vec2(0, -1);
  region.stop = StopOn::kRegion;
  region.stop_region = rectangle(0.1, 0.1, 0.9, 0.9);
  region.expected_region = rectangle(0.2, 0.2, 0.8, 0.8);
  region.preimage = rectangle(0, 0, 1, 2);

  PlanStep stick;
  stick.velocity = Vec2(0, -1);
  stick.stop = StopOn::kStick;
  stick.expected_segments = {{{0, 0}, {1, 0}}};
  stick.preimage = rectangle(0, 0, 1, 1);

  PlanStep converge;
  converge.action = PlanStep::Action::kVisualCompliant;
  converge.velocity = Vec2::Zero();
  converge.stop = StopOn::kStick;
  converge.expected_segments = {{{0.4, 0}, {0.6, 0}}};
  converge.preimage_segments = {{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}};

  // Slide along an edge until the contact is lost; the lift-off set widened by the travel.
  PlanStep release;
  release.velocity = Vec2(0.8, -0.6);
  release.stop = StopOn::kRelease;
  release.stop_travel = 0.0125;
  release.expected_region = rectangle(1.0, 0.9875, 1.0125, 1.0);
  release.preimage = rectangle(0, 1, 1, 2);

  p.steps = {visual, along, normal, region, stick, converge, release};
  return p;
}

std::string errorOf(const std::string& text) {
  try {
    parsePlanJson(text, "plan.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return "";
}

// The plan as a JSON value, to edit.
json base() {
  return json::parse(planToJson(everyKind()));
}

std::string errorOfJson(const json& j) {
  return errorOf(j.dump());
}

bool sameSet(const PolygonSet& a, const PolygonSet& b) {
  return a.difference(b).empty() && b.difference(a).empty();
}

TEST(PlanReader, RoundTripsEveryField) {
  const Plan original = everyKind();
  const std::string text = planToJson(original);
  const Plan read = parsePlanJson(text, "plan.json");
  EXPECT_EQ(read.status, original.status);
  EXPECT_EQ(read.scene, original.scene);
  EXPECT_EQ(read.sensing, original.sensing);
  EXPECT_DOUBLE_EQ(read.planning_ms, original.planning_ms);
  EXPECT_EQ(read.backprojections, original.backprojections);
  ASSERT_EQ(read.steps.size(), original.steps.size());
  for (std::size_t i = 0; i < read.steps.size(); ++i) {
    SCOPED_TRACE("step " + std::to_string(i));
    const PlanStep& a = read.steps[i];
    const PlanStep& b = original.steps[i];
    EXPECT_EQ(a.action, b.action);
    EXPECT_EQ(a.velocity, b.velocity);  // 17 significant digits: the same doubles
    EXPECT_EQ(a.surface, b.surface);
    EXPECT_EQ(a.toward_camera, b.toward_camera);
    EXPECT_EQ(a.stop, b.stop);
    EXPECT_EQ(a.stop_surface, b.stop_surface);
    EXPECT_TRUE(a.stop_normal.isApprox(b.stop_normal, 1e-15) || a.stop_normal == b.stop_normal);
    EXPECT_NEAR(a.stop_normal_cone, b.stop_normal_cone, 1e-15);
    EXPECT_EQ(a.stop_travel, b.stop_travel);
    ASSERT_EQ(a.expected_segments.size(), b.expected_segments.size());
    for (std::size_t k = 0; k < a.expected_segments.size(); ++k) {
      EXPECT_EQ(a.expected_segments[k].a, b.expected_segments[k].a);
      EXPECT_EQ(a.expected_segments[k].b, b.expected_segments[k].b);
    }
    EXPECT_EQ(a.preimage_segments.size(), b.preimage_segments.size());
    EXPECT_TRUE(sameSet(a.stop_region, b.stop_region));
    EXPECT_TRUE(sameSet(a.expected_region, b.expected_region));
    EXPECT_TRUE(sameSet(a.preimage, b.preimage));
    EXPECT_NEAR(a.preimageSize(), b.preimageSize(), 1e-12);
  }
  // Writing what was read gives the same text.
  EXPECT_EQ(planToJson(read), text);
}

TEST(PlanReader, ReleaseStepsCarryTheirTravelAndARegion) {
  const json j = base();
  const json& step = j["steps"][6];
  EXPECT_EQ(step["terminate"]["on"], "release");
  EXPECT_EQ(step["terminate"]["travel"].get<double>(), 0.0125);
  ASSERT_TRUE(step["expected"].contains("region"));
  EXPECT_FALSE(step["expected"].contains("segments"));
  // The written region is the step's: the 0.0125 × 0.0125 square at the corner (1, 1).
  const Plan read = parsePlanJson(j.dump(), "plan.json");
  EXPECT_NEAR(read.steps[6].expected_region.area(), 0.0125 * 0.0125, 1e-15);
  EXPECT_EQ(read.steps[6].stop, StopOn::kRelease);
  // Travel 0 (the executors then use kReleaseTravelFraction of the bounds' diagonal).
  json zero = base();
  zero["steps"][6]["terminate"]["travel"] = 0;
  EXPECT_EQ(parsePlanJson(zero.dump(), "plan.json").steps[6].stop_travel, 0.0);
}

TEST(PlanReader, RejectsBadReleaseTravel) {
  json j = base();
  j["steps"][6]["terminate"]["travel"] = -0.5;
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps[6].terminate.travel: got -0.5; "
                                        "expected a distance >= 0"));
  j["steps"][6]["terminate"]["travel"] = "far";
  EXPECT_THAT(errorOfJson(j),
              HasSubstr("steps[6].terminate.travel: got string; expected a number"));
  j["steps"][6]["terminate"].erase("travel");
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps[6].terminate.travel: missing"));
  // JSON has no infinity; a number past the double range is malformed, an InputError too.
  const std::string huge = R"({"format": "viscon-plan/1", "scene": "s", "status": "found",
      "sensing": ["force"], "steps": [{"action": "move", "velocity": [1, 0],
      "terminate": {"on": "release", "travel": 1e999}, "expected": null}]})";
  EXPECT_THAT(errorOf(huge),
              HasSubstr("plan.json: malformed JSON: number overflow parsing '1e999'"));
}

TEST(PlanReader, ReadsAPlannerFile) {
  const Plan p = readPlanFile(std::string(VISCON_SIM_TEST_DATA) + "/fig3_vision.json");
  EXPECT_EQ(p.scene, "fig3");
  EXPECT_EQ(p.status, PlanStatus::kFound);
  ASSERT_EQ(p.steps.size(), 3u);
  EXPECT_EQ(p.steps[0].stop, StopOn::kCrossing);
  EXPECT_EQ(p.steps[0].stop_surface, "A");
  EXPECT_EQ(p.steps[1].action, PlanStep::Action::kAlongSurface);
  EXPECT_EQ(p.steps[1].surface, "A");
  EXPECT_FALSE(p.steps[1].toward_camera);
  EXPECT_EQ(p.steps[2].stop, StopOn::kStick);
  EXPECT_GT(p.steps[0].preimage.area(), 0.5);
  EXPECT_GT(p.steps[1].preimageSize(), 0.5);
}

TEST(PlanReader, MalformedJsonNamesTheFileAndLine) {
  const std::string e = errorOf("{\n  \"format\": \"viscon-plan/1\",\n  \"scene\": \n}");
  EXPECT_THAT(e, HasSubstr("plan.json:4:"));
  EXPECT_THAT(e, HasSubstr("malformed JSON"));
  EXPECT_THAT(errorOf("[1, 2]"), HasSubstr("expected a JSON object"));
}

TEST(PlanReader, RejectsAnotherFormat) {
  json j = base();
  j["format"] = "viscon-plan/2";
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: format: unsupported format 'viscon-plan/2'"));
  EXPECT_THAT(errorOf("{\"scene\": \"x\"}"), HasSubstr("plan.json: format: missing"));
}

TEST(PlanReader, RejectsUnknownNames) {
  json j = base();
  j["steps"][1]["action"] = "fly";
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps[1].action: unknown action 'fly'"));
  j = base();
  j["steps"][4]["terminate"]["on"] = "wobble";
  EXPECT_THAT(errorOfJson(j),
              HasSubstr("plan.json: steps[4].terminate.on: unknown predicate 'wobble'; expected "
                        "contact, contact_normal, stick, release, visual or position"));
  j = base();
  j["steps"][1]["direction"] = "sideways";
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[1].direction: unknown direction 'sideways'"));
  j = base();
  j["status"] = "great";
  EXPECT_THAT(errorOfJson(j), HasSubstr("status: unknown status 'great'"));
  j = base();
  j["sensing"][2] = "sonar";
  EXPECT_THAT(errorOfJson(j), HasSubstr("sensing[2]: unknown sensing 'sonar'"));
}

TEST(PlanReader, RejectsTimePredicates) {
  json j = base();
  j["steps"][4]["terminate"] = {{"on", "time"}, {"seconds", 2}};
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[4].terminate.on: 'time' is not supported"));
}

TEST(PlanReader, RejectsMissingAndWrongFields) {
  json j = base();
  j["steps"][0].erase("terminate");
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps[0].terminate: missing"));
  j = base();
  j["steps"][1].erase("surface");
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[1].surface: missing"));
  j = base();
  j["steps"][0].erase("expected");
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[0].expected: missing"));
  j = base();
  j.erase("steps");
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps: missing"));
  j = base();
  j["scene"] = 7;
  EXPECT_THAT(errorOfJson(j), HasSubstr("scene: got number; expected a string"));
  j = base();
  j["steps"][2]["terminate"]["cone_deg"] = 95;
  EXPECT_THAT(errorOfJson(j),
              HasSubstr("steps[2].terminate.cone_deg: got 95; expected degrees in [0, 90)"));
  j = base();
  j["steps"][2]["terminate"].erase("normal");
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[2].terminate.normal: missing"));
  j = base();
  j["steps"][0]["terminate"]["surface"] = "";
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[0].terminate.surface: empty"));
  j = base();
  j["steps"][3]["terminate"].erase("region");
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[3].terminate.region: missing"));
}

TEST(PlanReader, RejectsBadGeometry) {
  json j = base();
  j["steps"][0]["velocity"] = {0, 0};
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[0].velocity: zero vector"));
  j["steps"][0]["velocity"] = {1, 0, 0};
  EXPECT_THAT(errorOfJson(j),
              HasSubstr("steps[0].velocity: got an array of 3 values; expected [x, y]"));
  j["steps"][0]["velocity"] = {1, "up"};
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[0].velocity[1]: got string; expected a number"));
  j = base();
  j["steps"][5]["target"] = {0.5};
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[5].target: got an array of 1 values"));
  j = base();
  j["steps"][0]["expected"]["segments"][0] = {{0.5, 0.5}, {0.5, 0.5}};
  EXPECT_THAT(errorOfJson(j), HasSubstr("steps[0].expected.segments[0]: zero length"));
  // A self-crossing region polygon: the message names its key.
  j = base();
  j["steps"][3]["terminate"]["region"][0]["outer"] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps[3].terminate.region[0].outer"));
}

// A direction whose length overflows (or underflows) is still the direction it names.
TEST(PlanReader, HugeAndTinyVelocitiesAreNormalisedWithoutOverflow) {
  for (const double scale : {1e300, -1e300, 1e-310, 1.0}) {
    json j = base();
    j["steps"][0]["velocity"] = {0.6 * scale, -0.8 * scale};
    const Plan p = parsePlanJson(j.dump(), "plan.json");
    const Vec2 v = p.steps[0].velocity.normalized();
    EXPECT_TRUE(std::isfinite(p.steps[0].velocity.norm())) << scale;
    EXPECT_NEAR(v.x(), scale > 0 ? 0.6 : -0.6, 1e-12) << scale;
    EXPECT_NEAR(v.y(), scale > 0 ? -0.8 : 0.8, 1e-12) << scale;
  }
  json j = base();
  j["steps"][0]["velocity"] = {std::numeric_limits<double>::max(),
                               std::numeric_limits<double>::max()};
  const Vec2 v = parsePlanJson(j.dump(), "plan.json").steps[0].velocity;
  EXPECT_NEAR(v.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(v.y(), std::sqrt(0.5), 1e-12);
}

// Every nlohmann exception is an InputError naming the file: overflowing numbers anywhere,
// invalid UTF-8, truncated text.
TEST(PlanReader, EveryJsonErrorIsAnInputError) {
  std::string text = base().dump();
  const std::string velocity = "\"velocity\":[";
  const auto at = text.find(velocity);
  ASSERT_NE(at, std::string::npos);
  std::string overflow = text;
  overflow.insert(at + velocity.size(), "1e999,");
  EXPECT_THAT(errorOf(overflow), HasSubstr("plan.json: malformed JSON"));
  std::string bad_utf8 = text;
  bad_utf8.replace(bad_utf8.find("\"scene\":\"") + 9, 1, "\xff");
  EXPECT_THAT(errorOf(bad_utf8), HasSubstr("plan.json"));
  EXPECT_THAT(errorOf(text.substr(0, text.size() / 2)), HasSubstr("plan.json:1:"));
  EXPECT_THAT(errorOf(std::string(100000, '[')), HasSubstr("plan.json"));
}

// No planner makes more than PlannerOptions::kMaxSteps steps; a longer plan is refused
// before anything draws or runs it.
TEST(PlanReader, AtMostThePlannersStepLimit) {
  json j = base();
  json steps = json::array();
  for (int i = 0; i < PlannerOptions::kMaxSteps + 1; ++i) steps.push_back(j["steps"][0]);
  j["steps"] = steps;
  EXPECT_THAT(errorOfJson(j), HasSubstr("plan.json: steps: 65 steps; expected at most 64"));
  steps.erase(steps.begin());
  j["steps"] = steps;
  EXPECT_EQ(parsePlanJson(j.dump(), "plan.json").steps.size(), 64u);
}

// JSON keeps the last of two equal keys silently; a plan file refuses them, naming the key.
TEST(PlanReader, DuplicateKeysAreErrorsNamingTheKey) {
  std::string text = base().dump();
  const auto at = text.find("\"velocity\":");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"velocity\":[1,0],");
  EXPECT_THAT(errorOf(text), HasSubstr("plan.json: steps[0].velocity: duplicate key"));
  EXPECT_THAT(errorOf(R"({"format": "viscon-plan/1", "format": "viscon-plan/1"})"),
              HasSubstr("plan.json: format: duplicate key"));
  // Equal keys in different objects are fine: every step has its "action".
  EXPECT_NO_THROW(parsePlanJson(base().dump(), "plan.json"));
}

TEST(PlanReader, FoundNeedsSteps) {
  EXPECT_THAT(errorOf(R"({"format": "viscon-plan/1", "scene": "s", "status": "found",
                          "sensing": ["force"], "steps": []})"),
              HasSubstr("steps: empty, but the status is 'found'"));
  const Plan none = parsePlanJson(R"({"format": "viscon-plan/1", "scene": "s",
      "status": "step_limit", "sensing": ["force"], "message": "pruned", "steps": []})",
                                  "p.json");
  EXPECT_EQ(none.status, PlanStatus::kStepLimit);
  EXPECT_EQ(none.message, "pruned");
}

TEST(PlanReader, MissingFileIsAnInputError) {
  try {
    readPlanFile("/nonexistent/plan.json");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/plan.json: cannot read"));
  }
  try {
    readPlanFile(VISCON_SIM_TEST_DATA);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a directory; expected a plan file"));
  }
}

}  // namespace
}  // namespace viscon
