// Plans executed in the physics world: 100 % success inside the bounds, every failure
// detected and reported outside them.
#include "viscon/physics/physics_executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <ostream>

#include "common/test_trials.h"
#include "viscon/common/error.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"

namespace viscon::physics {
namespace {

std::string data(const std::string& f) {
  return std::string(VISCON_SIM_TEST_DATA) + "/" + f;
}

// Trials per plan: 200 (the figure); VISCON_PHYSICS_TRIALS lowers it for slow
// (sanitizer) builds.
std::size_t trials() {
  return test::physicsTrials(200);
}

MonteCarloResults run(const std::string& scene_file, const std::string& plan_file, bool rendered,
                      double inflate, std::size_t n, std::uint64_t seed = 5, int threads = 0) {
  const Scene scene = readSceneFile(data(scene_file)).scene;
  const Plan plan = readPlanFile(data(plan_file));
  PhysicsOptions o;
  o.rendered = rendered;
  o.inflate = inflate;
  const PhysicsExecutor ex(scene, plan, o);
  MonteCarloOptions mo;
  mo.trials = n;
  mo.seed = seed;
  mo.threads = threads;
  mo.keep_paths = n;  // every trial's path, so that whole outcomes can be compared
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
// Names the case in ctest's test list (otherwise its bytes, pointers included, would be).
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << " " << c.plan; }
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

void expectAllSucceed(const Case& c, const MonteCarloResults& r, std::size_t n) {
  EXPECT_EQ(r.trials, n);
  EXPECT_EQ(r.successes, r.trials) << c.scene << " " << c.plan;
  EXPECT_TRUE(r.failures.empty());
  // Every trial ran the plan: its recorded path leaves the start ball (inflate 1: radius ρ).
  const Scene scene = readSceneFile(data(c.scene)).scene;
  ASSERT_EQ(r.paths.size(), n);
  for (const TrialPath& p : r.paths) {
    ASSERT_GE(p.points.size(), 2u) << "trial " << p.trial;
    EXPECT_LE((p.points.front() - scene.uncertainty.start_center).norm(),
              scene.uncertainty.start_radius * (1 + 1e-9))
        << "trial " << p.trial;
    EXPECT_TRUE(p.success);
  }
}

TEST_P(EveryPlan, SucceedsInsideTheBoundsWithRenderedImages) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Case& c = GetParam();
  expectAllSucceed(c, run(c.scene, c.plan, true, 1.0, trials()), trials());
}

// The geometric shortcut's trials per plan: the same physics as the rendered case without
// the renderer, 50 per plan (about 2 s each in the normal build).
std::size_t geometricTrials() {
  return std::min<std::size_t>(trials(), 50);
}

// Inside the bounds (K = 1) with the geometric shortcut for the image (eq. 1 of the true P̂
// plus an image error |η| ≤ visual_px): needs no offscreen rendering, so it always runs;
// contact, friction, the force filter and the release predicate are the same as above.
class ClearPlan : public ::testing::TestWithParam<Case> {};

TEST_P(ClearPlan, SucceedsInsideTheBoundsWithGeometricImages) {
  const Case& c = GetParam();
  expectAllSucceed(c, run(c.scene, c.plan, false, 1.0, geometricTrials()), geometricTrials());
}

// Every plan above except the two whose Type II step runs along the ray through a corner
// of the hole's rim (fig3's feature A, wide_hole's A): see GrazingTypeTwoSteps... below.
const Case kClearPlans[] = {{"fig4.yaml", "fig4_vision.json"},
                            {"wide_hole.yaml", "wide_hole_force.json"},
                            {"start_above_hole.yaml", "start_above_hole_force.json"},
                            {"friction.yaml", "friction_vision.json"},
                            {"ledge.yaml", "ledge_release.json"},
                            {"ledge_friction.yaml", "ledge_friction_release.json"}};

INSTANTIATE_TEST_SUITE_P(PhysicsExecutor, ClearPlan, ::testing::ValuesIn(kClearPlans),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string name = param.param.plan;
                           return name.substr(0, name.find('.'));
                         });

// A Type II step whose ray grazes a rim corner: the servo holds P̂'s image 0.8 visual_px to
// the corner's clear side, which keeps a rendered image (extracted to a small fraction of a
// pixel) clear, but not an image error drawn up to visual_px toward the block: then the
// sphere's centre passes within its radius r of the corner and lands on the block's top.
// Those trials must fail, be reported at the Type II step or the one after it, and end at
// the corner: within r + slack of it, on the block's top (y ≥ the corner's y).
TEST(PhysicsExecutor, GrazingTypeTwoStepsFailOnlyAtTheRimCorner) {
  for (const Case& c : {Case{"fig3.yaml", "fig3_vision.json"},
                        Case{"wide_hole.yaml", "wide_hole_vision.json"}}) {
    const Scene scene = readSceneFile(data(c.scene)).scene;
    const Plan plan = readPlanFile(data(c.plan));
    const PhysicsExecutor ex(scene, plan);
    const double r = ex.makeWorld().options().robot_radius;
    int type_two = 0;
    for (std::size_t k = 0; k < plan.steps.size(); ++k)
      if (plan.steps[k].action == PlanStep::Action::kAlongSurface) type_two = int(k) + 1;
    ASSERT_GT(type_two, 0) << c.plan;
    const std::string& surface = plan.steps[std::size_t(type_two) - 1].surface;
    Vec2 corner = Vec2::Constant(std::nan(""));
    for (const SceneFeature& f : scene.features)
      if (f.name == surface) corner = f.point;
    ASSERT_TRUE(corner.allFinite()) << surface;
    const MonteCarloResults res = run(c.scene, c.plan, false, 1.0, geometricTrials());
    EXPECT_GT(res.successes, 0u) << c.plan;
    for (const TrialFailure& f : res.failures) {
      EXPECT_GE(f.step, type_two) << c.plan << " trial " << f.trial << ": " << f.detail;
      EXPECT_LE(f.step, type_two + 1) << c.plan << " trial " << f.trial;
      EXPECT_EQ(f.reason, FailureReason::kOutsideExpected) << f.detail;
      EXPECT_LE((f.point - corner).norm(), r + ex.slack()) << c.plan << " trial " << f.trial;
      EXPECT_GE(f.point.y(), corner.y()) << c.plan << " trial " << f.trial;
    }
  }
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

// Two outcomes are the same when every trial's verdict, failed step, reason, end point,
// sensed point, sentence and whole recorded path are equal (bit for bit: the run is
// deterministic given (seed, trial), whatever the thread count).
void expectSameOutcomes(const MonteCarloResults& a, const MonteCarloResults& b) {
  EXPECT_EQ(a.successes, b.successes);
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    EXPECT_EQ(a.paths[i].trial, b.paths[i].trial);
    EXPECT_EQ(a.paths[i].success, b.paths[i].success) << "trial " << i;
    EXPECT_EQ(a.paths[i].points, b.paths[i].points) << "trial " << i;
  }
  ASSERT_EQ(a.failures.size(), b.failures.size());
  for (std::size_t i = 0; i < a.failures.size(); ++i) {
    const TrialFailure &x = a.failures[i], &y = b.failures[i];
    EXPECT_EQ(x.trial, y.trial);
    EXPECT_EQ(x.step, y.step);
    EXPECT_EQ(x.reason, y.reason);
    EXPECT_EQ(x.point, y.point);
    EXPECT_EQ(x.sensed, y.sensed);
    EXPECT_EQ(x.detail, y.detail);
  }
}

TEST(PhysicsExecutor, SameSeedSameResults) {
  // At K = 3 some trials fail and some succeed (asserted), so the comparison covers both
  // kinds of outcome; one and two worker threads must not change any of it.
  const MonteCarloResults a = run("fig3.yaml", "fig3_vision.json", false, 3.0, 20, 5, 1);
  const MonteCarloResults b = run("fig3.yaml", "fig3_vision.json", false, 3.0, 20, 5, 2);
  ASSERT_GT(a.successes, 0u);
  ASSERT_FALSE(a.failures.empty());
  expectSameOutcomes(a, b);
  // Another seed draws other errors: the paths differ, so the comparison above can fail.
  const MonteCarloResults c = run("fig3.yaml", "fig3_vision.json", false, 3.0, 20, 6, 1);
  ASSERT_EQ(c.paths.size(), a.paths.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.paths.size(); ++i)
    differ += a.paths[i].points != c.paths[i].points ? 1 : 0;
  EXPECT_EQ(differ, a.paths.size());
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

// The slide-joint world with a position sensor that reads `error` off the truth and says so
// (positionErrorBound): a world error the plan's ε does not cover, as the PUMA's wrong model.
class OffsetSensingWorld final : public ExecutionWorld {
 public:
  OffsetSensingWorld(PlanarWorld w, Vec2 error, double bound)
      : w_(std::move(w)), error_(error), bound_(bound) {}
  void place(const Vec2& q) override { w_.place(q); }
  Vec2 position() const override { return w_.position(); }
  Vec2 sensedPosition() const override { return w_.position() + error_; }
  double positionErrorBound() const override { return bound_; }
  double positionErrorGrowth() const override { return 0.0; }
  Vec2 sensedVelocity() const override { return w_.sensedVelocity(); }
  void command(const Vec2& v) override { w_.command(v); }
  void step(int n) override { w_.step(n); }
  double time() const override { return w_.time(); }
  double timestep() const override { return w_.timestep(); }
  PlanarTouch touch() const override { return w_.touch(); }
  double gain() const override { return w_.gain(); }
  double senseLine(LineImage& image, bool with_robot) override { return w_.senseLine(image, with_robot); }
  int linePixels() const override { return w_.linePixels(); }

 private:
  PlanarWorld w_;
  Vec2 error_;
  double bound_;
};

// The ledge's drop (ε = 0) stops on the sensed position entering [0.1, 0.3]²: with the
// reading 0.03 below the truth it stops 0.03 above the square, unless the executor corrects
// the reading on the ledge's top, where the sphere rests a radius above y = 0.6 (step 1
// slides along it), which it does only where the world declares its sensing off.
TEST(PhysicsExecutor, APositionSensorOffTheTruthIsCalibratedOnAContact) {
  const Scene scene = readSceneFile(data("ledge.yaml")).scene;
  const Plan plan = readPlanFile(data("ledge_release.json"));
  const PhysicsExecutor ex(scene, plan);
  MonteCarloOptions mo;
  mo.trials = 6;
  mo.seed = 2;
  mo.threads = 1;
  const auto runWith = [&](double bound) {
    return runPhysicsMonteCarlo(ex, mo, [&] {
      return std::unique_ptr<ExecutionWorld>(new OffsetSensingWorld(ex.makeWorld(), Vec2(0.01, -0.03), bound));
    }, "physics");
  };
  const MonteCarloResults off = runWith(0.0);
  EXPECT_EQ(off.successes, 0u) << off.briefReport();
  for (const TrialFailure& f : off.failures) EXPECT_EQ(f.step, 2) << f.detail;
  const MonteCarloResults calibrated = runWith(0.1);
  EXPECT_EQ(calibrated.successes, calibrated.trials)
      << (calibrated.failures.empty() ? "" : calibrated.failures[0].detail);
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
