#include "viscon/io/scene_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

std::string validText() {
  std::ifstream f(std::string(VISCON_TEST_DATA) + "/peg_in_hole.yaml");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The valid scene with the first match of `pattern` replaced by `replacement`.
std::string mutate(const std::string& pattern, const std::string& replacement) {
  const std::string text = validText();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern not found: " << pattern;
  return out;
}

std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "scene.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(SceneReader, ReadsEveryKey) {
  const SceneReadResult r = readSceneFile(std::string(VISCON_TEST_DATA) + "/peg_in_hole.yaml");
  const Scene& s = r.scene;
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(s.name, "peg_in_hole");
  EXPECT_EQ(s.version, 1);
  EXPECT_DOUBLE_EQ(s.bounds.xmax, 1.0);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].name, "block");
  EXPECT_EQ(s.obstacles[1].polygon.size(), 8u);
  EXPECT_TRUE(s.robot.isPoint());
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->pixels, 1024);
  EXPECT_DOUBLE_EQ(s.camera->look.y(), -1.0);
  ASSERT_EQ(s.features.size(), 2u);
  ASSERT_NE(s.feature("B"), nullptr);
  EXPECT_DOUBLE_EQ(s.feature("B")->point.x(), 0.05);
  EXPECT_EQ(s.feature("C"), nullptr);
  EXPECT_DOUBLE_EQ(s.uncertainty.start_radius, 0.05);
  EXPECT_DOUBLE_EQ(s.uncertainty.control_cone_deg, 10);
  EXPECT_DOUBLE_EQ(s.uncertainty.position_sensing, 0.1);
  EXPECT_EQ(s.goal.kind, SceneGoal::Kind::kEdge);
  EXPECT_DOUBLE_EQ(s.goal.to.x(), 0.05);
  EXPECT_TRUE(s.planner.uses(Sensing::kVision));
  EXPECT_EQ(s.planner.max_steps, 8);
}

TEST(SceneReader, UnknownKeysWarnWithLocation) {
  const SceneReadResult r =
      parseScene(mutate("  friction: 0.0\n", "  friction: 0.0\n  fricton: 0.3\n"), "s.yaml");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("s.yaml:"));
  EXPECT_THAT(r.warnings[0], HasSubstr("uncertainty.fricton"));
  EXPECT_THAT(r.warnings[0], HasSubstr("unknown key"));
  EXPECT_THAT(r.warnings[0], HasSubstr("friction"));  // lists the known keys
}

TEST(SceneReader, RegionGoalAndForceOnlySensing) {
  std::string t = mutate("  edge: \\{from: \\[-0.05, 0.2\\], to: \\[0.05, 0.2\\]\\}",
                         "  region: [[-0.04, 0.2], [0.04, 0.2], [0.04, 0.25], [-0.04, 0.25]]");
  t = std::regex_replace(t, std::regex("sensing: \\[force, position, vision\\]"),
                         "sensing: [force, position]");
  const Scene s = parseScene(t, "s.yaml").scene;
  EXPECT_EQ(s.goal.kind, SceneGoal::Kind::kRegion);
  EXPECT_EQ(s.goal.region.size(), 4u);
  EXPECT_FALSE(s.planner.uses(Sensing::kVision));
}

struct BadCase {
  const char* pattern;
  const char* replacement;
  const char* fragments[3];
};

TEST(SceneReader, BadInputNamesFileKeyAndExpectedForm) {
  const BadCase cases[] = {
      {"version: 1", "version: 2", {"version", "unsupported version 2", "expected 1"}},
      {"name: peg_in_hole\n", "", {"name", "required key is missing", ""}},
      {"control_cone_deg: 10", "control_cone_deg: 95", {"uncertainty.control_cone_deg", "[0, 90)", "95"}},
      {"control_cone_deg: 10", "control_cone_deg: ten", {"uncertainty.control_cone_deg", "expected a number", "ten"}},
      {"radius: 0.05", "radius: -1", {"uncertainty.start.radius", "in [0, 1e6]", ""}},
      {"friction: 0.0", "friction: -0.1", {"uncertainty.friction", "in [0, 1e9]", ""}},
      {"focal_length: 0.05", "focal_length: 0", {"camera.focal_length", ">= 1e-6", ""}},
      {"pixels: 1024", "pixels: 0", {"camera.pixels", "integer in [1,", ""}},
      {"width: 0.04", "width: -0.04", {"camera.width", "> 0", ""}},
      {"look: \\[-0.6, -1.0\\]", "look: [0, 0]", {"camera.look", "non-zero", ""}},
      {"bounds: \\[-1.0, -0.2, 1.0, 1.5\\]", "bounds: [1.0, -0.2, -1.0, 1.5]", {"world.bounds", "xmin < xmax", ""}},
      {"bounds: \\[-1.0, -0.2, 1.0, 1.5\\]", "bounds: [-1.0, -0.2, 1.0]", {"world.bounds", "[xmin, ymin, xmax, ymax]", ""}},
      // A self-intersecting (bow-tie) table.
      {"\\[1.0, 0.0\\], \\[-1.0, 0.0\\]\\]", "[-1.0, 0.0], [1.0, 0.0]]", {"world.obstacles[0].polygon", "table", "simple counter-clockwise"}},
      // A clockwise table.
      {"\\[\\[-1.0, -0.2\\], \\[1.0, -0.2\\], \\[1.0, 0.0\\], \\[-1.0, 0.0\\]\\]", "[[-1.0, -0.2], [-1.0, 0.0], [1.0, 0.0], [1.0, -0.2]]", {"table", "clockwise", ""}},
      // Zero area.
      {"\\[\\[-1.0, -0.2\\], \\[1.0, -0.2\\], \\[1.0, 0.0\\], \\[-1.0, 0.0\\]\\]", "[[-1.0, -0.2], [0.0, -0.2], [1.0, -0.2]]", {"table", "area", ""}},
      {"center: \\[-0.6, 1.0\\]", "center: [-0.6, 9.0]", {"uncertainty.start.center", "outside world.bounds", ""}},
      {"point: \\[-0.05, 0.4\\]", "point: [2.0, 2.5]", {"features[0].point", "behind the centre", "in front"}},
      {"\\{name: B,", "{name: A,", {"features[1].name", "duplicate", "'A'"}},
      {"to: \\[0.05, 0.2\\]", "to: [-0.05, 0.2]", {"goal.edge", "zero-length", ""}},
      {"  edge: ", "  region: [[0, 0], [1, 0], [1, 1]]\n  edge: ", {"goal", "exactly one of", ""}},
      {"sensing: \\[force, position, vision\\]", "sensing: [force, sonar]", {"planner.sensing[1]", "sonar", "force, position or vision"}},
      {"max_steps: 8", "max_steps: 0", {"planner.max_steps", "[1, 64]", ""}},
      {"uncertainty:\n", "uncertainty: 3\nunused:\n", {"uncertainty", "mapping", ""}},
  };
  for (const BadCase& c : cases) {
    const std::string message = errorOf(mutate(c.pattern, c.replacement));
    EXPECT_THAT(message, HasSubstr("scene.yaml:")) << c.pattern;
    for (const char* f : c.fragments) {
      if (*f) {
        EXPECT_THAT(message, HasSubstr(f)) << "case " << c.pattern << " -> " << c.replacement;
      }
    }
  }
}

TEST(SceneReader, VisionWithoutCameraIsAnError) {
  std::string t = validText();
  t = std::regex_replace(t, std::regex("camera:\n(  .*\n)+"), "");
  t = std::regex_replace(t, std::regex("features:\n(  .*\n)+"), "");
  EXPECT_THAT(errorOf(t), HasSubstr("planner.sensing"));
  t = std::regex_replace(t, std::regex("sensing: \\[force, position, vision\\]"),
                         "sensing: [force, position]");
  EXPECT_FALSE(parseScene(t, "s.yaml").scene.camera.has_value());
}

TEST(SceneReader, SyntaxErrorsEmptyFilesAndMissingFiles) {
  EXPECT_THAT(errorOf("version: [1\n"), HasSubstr("YAML syntax error"));
  EXPECT_THAT(errorOf(""), HasSubstr("empty"));
  EXPECT_THAT(errorOf("- 1\n- 2\n"), HasSubstr("mapping"));
  EXPECT_THAT(errorOf(mutate("radius: 0.05", "radius: [1, 2]")), HasSubstr("expected a number"));
  EXPECT_THAT(errorOf(mutate("radius: 0.05", "radius: .nan")), HasSubstr("finite"));
  try {
    readSceneFile("/nonexistent/scene.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scene.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("cannot read the scene file"));
  }
  try {
    readSceneFile(VISCON_TEST_DATA);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a directory; expected a scene file"));
  }
}

// The 1-based line of the first occurrence of `needle` in the valid scene.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(SceneReader, DuplicateKeysAreErrorsNamingBothLines) {
  const std::string t = mutate("  control_cone_deg: 10\n",
                               "  control_cone_deg: 10\n  control_cone_deg: 120\n");
  const int first = lineOf(t, "control_cone_deg: 10");
  EXPECT_THAT(errorOf(t),
              AllOf(HasSubstr("scene.yaml:" + std::to_string(first + 1) + ":3: "
                              "uncertainty.control_cone_deg: duplicate key"),
                    HasSubstr("first given at line " + std::to_string(first))));
  // At any depth and in flow mappings; and at the top level.
  EXPECT_THAT(errorOf(mutate("radius: 0.05", "radius: 0.05, radius: 0.07")),
              HasSubstr("uncertainty.start.radius: duplicate key"));
  EXPECT_THAT(errorOf(mutate("name: table,", "name: table, name: desk,")),
              HasSubstr("world.obstacles[0].name: duplicate key"));
  EXPECT_THAT(errorOf(validText() + "name: again\n"), HasSubstr(": name: duplicate key"));
}

TEST(SceneReader, OneDocumentPerFileAndPlainKeysOnly) {
  const std::string t = validText();
  const int second = 1 + static_cast<int>(std::count(t.begin(), t.end(), '\n')) + 1;
  EXPECT_THAT(errorOf(t + "---\nversion: 1\n"),
              HasSubstr("scene.yaml:" + std::to_string(second) + ":1: a second YAML document"));
  // An empty trailing document holds nothing: accepted.
  EXPECT_EQ(parseScene(t + "---\n", "s.yaml").scene.name, "peg_in_hole");
  EXPECT_THAT(errorOf(t + "? [a, b]\n: 1\n"), HasSubstr("a key that is not a plain name"));
  EXPECT_THAT(errorOf(mutate("friction: 0.0", "{friction: 1}: 0.0")),
              HasSubstr("uncertainty: a key that is not a plain name"));
  // A top-level flow collection followed by a comma: yaml-cpp reports empty documents
  // without end after it (found by the fuzzer, fuzz/corpus/scene_reader/); a bounded
  // syntax error, never an allocation without bound.
  for (const char* text : {"[1],", "{a: 1}, [2]", "[0.05, 0.4], [0.05, 0.2],\n robot: 1\n)a"})
    EXPECT_THAT(errorOf(text), HasSubstr("YAML syntax error: text after the document's "
                                         "top-level value"))
        << text;
}

TEST(SceneReader, CoordinatesWhoseDifferencesCouldOverflowAreRejectedByKey) {
  EXPECT_THAT(errorOf(mutate("bounds: \\[-1.0, -0.2, 1.0, 1.5\\]",
                             "bounds: [-1e308, -1e308, 1e308, 1e308]")),
              AllOf(HasSubstr("world.bounds[0]: got -1e308"), HasSubstr("at most 1e6")));
  EXPECT_THAT(errorOf(mutate("\\[1.0, -0.2\\], \\[1.0, 0.0\\]", "[1e300, -0.2], [1e300, 0.0]")),
              HasSubstr("world.obstacles[0].polygon ('table')[1][0]: got 1e300"));
  EXPECT_THAT(errorOf(mutate("radius: 0.05", "radius: 1e300")),
              HasSubstr("uncertainty.start.radius"));
  EXPECT_THAT(errorOf(mutate("focal_length: 0.05", "focal_length: 1e300")),
              HasSubstr("camera.focal_length"));
  EXPECT_THAT(errorOf(mutate("focal_length: 0.05", "focal_length: 1e-100")),
              HasSubstr("camera.focal_length: expected a number >= 1e-6 (metres), got 1e-100"));
  // Large but representable scenes stay valid.
  EXPECT_NO_THROW(parseScene(mutate("bounds: \\[-1.0, -0.2, 1.0, 1.5\\]",
                                    "bounds: [-1e6, -0.2, 1e6, 1.5]"), "s.yaml"));
}

TEST(SceneReader, AReadErrorCarriesTheWarningsBeforeIt) {
  // `camra:` is ignored, so feature A has no camera: the warning says why.
  const std::string t = mutate("\ncamera:", "\ncamra:");
  try {
    parseScene(t, "typo.yaml");
    FAIL() << "no error";
  } catch (const SceneReadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("feature 'A' needs a camera"));
    ASSERT_EQ(e.warnings().size(), 1u);
    EXPECT_THAT(e.warnings()[0], AllOf(HasSubstr("typo.yaml:"), HasSubstr("camra: unknown key"),
                                       HasSubstr("did you mean 'camera'?")));
  }
  // A warning that is not a near miss suggests nothing.
  const SceneReadResult r = parseScene(validText() + "colour: red\n", "s.yaml");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], Not(HasSubstr("did you mean")));
}

}  // namespace
}  // namespace viscon
