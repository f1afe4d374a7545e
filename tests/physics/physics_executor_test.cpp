// Plans executed in the physics world: 100 % success inside the bounds, every failure
// detected and reported outside them.
#include "viscon/physics/physics_executor.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "viscon/common/error.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"

namespace viscon::physics {
namespace {

std::string data(const std::string& f) {
  return std::string(VISCON_SIM_TEST_DATA) + "/" + f;
}

// Trials per plan: 200 (the figure); VISCON_PHYSICS_TRIALS overrides it for slow
// (sanitizer) builds.
std::size_t trials() {
  if (const char* t = std::getenv("VISCON_PHYSICS_TRIALS")) return std::strtoul(t, nullptr, 10);
  return 200;
}

MonteCarloResults run(const std::string& scene_file, const std::string& plan_file, bool rendered,
                      double inflate, std::size_t n) {
  const Scene scene = readSceneFile(data(scene_file)).scene;
  const Plan plan = readPlanFile(data(plan_file));
  PhysicsOptions o;
  o.rendered = rendered;
  o.inflate = inflate;
  const PhysicsExecutor ex(scene, plan, o);
  MonteCarloOptions mo;
  mo.trials = n;
  mo.seed = 5;
  mo.keep_paths = 0;
  const MonteCarloResults r = runPhysicsMonteCarlo(ex, mo);
  std::printf("%s / %s (%s, K = %g): %s\n", scene_file.c_str(), plan_file.c_str(),
              rendered ? "rendered images" : "geometric images", inflate,
              r.briefReport().c_str());
  for (std::size_t i = 0; i < std::min<std::size_t>(r.failures.size(), 3); ++i)
    std::printf("  trial %zu: %s\n", r.failures[i].trial, r.failures[i].detail.c_str());
  return r;
}

struct Case {
  const char* scene;
  const char* plan;
};
const Case kPlans[] = {{"fig3.yaml", "fig3_vision.json"},
                       {"fig4.yaml", "fig4_vision.json"},
                       {"wide_hole.yaml", "wide_hole_force.json"},
                       // Bad in the model world when the Type II image error leans toward
                       // the block (tests/sim/data/README.md); the physics world's servo
                       // holds the image on the clear side of the band, so it succeeds.
                       {"wide_hole.yaml", "wide_hole_vision.json"},
                       {"start_above_hole.yaml", "start_above_hole_force.json"},
                       {"friction.yaml", "friction_vision.json"},
                       // Contact lost at a corner (no vision: rendering changes nothing),
                       // by hand and by the planner.
                       {"ledge.yaml", "ledge_release.json"},
                       {"ledge_friction.yaml", "ledge_friction_release.json"}};

// One test per plan, so that ctest runs plans side by side (a process renders one frame at
// a time: MuJoCo's renderer is used under one lock).
class EveryPlan : public ::testing::TestWithParam<Case> {};

TEST_P(EveryPlan, SucceedsInsideTheBoundsWithRenderedImages) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Case& c = GetParam();
  const MonteCarloResults r = run(c.scene, c.plan, true, 1.0, trials());
  EXPECT_EQ(r.trials, trials());
  EXPECT_EQ(r.successes, r.trials) << c.scene << " " << c.plan;
  EXPECT_TRUE(r.failures.empty());
}

INSTANTIATE_TEST_SUITE_P(PhysicsExecutor, EveryPlan, ::testing::ValuesIn(kPlans),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string name = param.param.plan;
                           name = name.substr(0, name.find('.'));
                           return name;
                         });

TEST(PhysicsExecutor, InflatedErrorsFailAndEveryFailureIsReported) {
  const MonteCarloResults r = run("fig3.yaml", "fig3_vision.json", false, 3.0, 100);
  EXPECT_GT(r.failures.size(), 0u);
  EXPECT_EQ(r.trials - r.successes, r.failures.size());
  for (const TrialFailure& f : r.failures) {
    EXPECT_GE(f.step, 1);
    EXPECT_FALSE(f.detail.empty());
  }
}

TEST(PhysicsExecutor, SameSeedSameResults) {
  const MonteCarloResults a = run("fig3.yaml", "fig3_vision.json", false, 3.0, 20);
  const MonteCarloResults b = run("fig3.yaml", "fig3_vision.json", false, 3.0, 20);
  ASSERT_EQ(a.failures.size(), b.failures.size());
  for (std::size_t i = 0; i < a.failures.size(); ++i) {
    EXPECT_EQ(a.failures[i].trial, b.failures[i].trial);
    EXPECT_EQ(a.failures[i].point, b.failures[i].point);
  }
}

// The release predicate (tests/sim/data/ledge_release.json): the robot slides along the
// ledge's top, loses the contact past its corner (0.2, 0.6) and the filtered force fires
// within D / 2 of the sphere's lift-off, which is within its radius r of the corner; the
// drops to a sensed height and to the floor follow.
TEST(PhysicsExecutor, ReleaseFiresJustPastTheLedgesCorner) {
  const Scene scene = readSceneFile(data("ledge.yaml")).scene;
  const Plan plan = readPlanFile(data("ledge_release.json"));
  const double travel = plan.steps[0].stop_travel;
  const PhysicsExecutor ex(scene, plan);
  PlanarWorld w = ex.makeWorld();
  const double r = w.options().robot_radius;
  const Vec2 corner(0.2, 0.6);
  for (std::uint64_t i = 0; i < 40; ++i) {
    const TrialResult t = ex.runTrial(w, 3, i, true);
    ASSERT_TRUE(t.success) << t.detail;
    ASSERT_EQ(t.step_ends.size(), 3u);
    const Vec2 fired = t.step_ends[0];
    EXPECT_GE(fired.x(), corner.x());
    EXPECT_LE((fired - corner).norm(), r * 1.02 + travel / 2) << "trial " << i;
  }
  // With μ = 1.5 the robot sticks where it lands on the ledge (45° ± 5° off the normal,
  // inside the 56° friction cone): the contact is never lost, a failure.
  Scene sticky = scene;
  sticky.uncertainty.friction = 1.5;
  const PhysicsExecutor held(sticky, plan);
  PlanarWorld hw = held.makeWorld();
  for (std::uint64_t i = 0; i < 3; ++i) {
    const TrialResult t = held.runTrial(hw, 3, i);
    ASSERT_FALSE(t.success);
    EXPECT_EQ(t.step, 1);
    EXPECT_EQ(t.reason, FailureReason::kStuck) << t.detail;
    EXPECT_NEAR(t.point.y(), 0.6 + r, 1e-3 * r);
  }
  // A travel bound shorter than the force filter's shortest window cannot be sensed.
  Plan tight = plan;
  tight.steps[0].stop_travel = 1e-5;
  try {
    PhysicsExecutor rejected(scene, tight);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan step 1: the release travel 1e-05 is shorter"),
              std::string::npos)
        << e.what();
  }
}

TEST(PhysicsExecutor, APlanForAnotherSceneIsRejected) {
  const Scene scene = readSceneFile(data("fig4.yaml")).scene;
  const Plan plan = readPlanFile(data("fig3_vision.json"));
  try {
    PhysicsExecutor ex(scene, plan);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fig3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace viscon::physics
