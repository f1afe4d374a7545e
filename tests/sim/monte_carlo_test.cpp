// Monte Carlo execution of planner-made plans (DESIGN §7, issue 5 "Must show"): inside the
// bounds every trial succeeds; with the bounds inflated failures occur and every one is
// reported with its step and reason; results do not depend on the thread count.
#include "viscon/sim/monte_carlo.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "common/test_trials.h"
#include "viscon/common/error.h"
#include "sim_data.h"
#include "viscon/planning/planner.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

// Trials of the "every trial succeeds" runs: 10,000, fewer under VISCON_MODEL_TRIALS (the
// sanitizer build).
std::size_t every() {
  return test::modelTrials(10000);
}

using sim_test::simPlan;
using sim_test::simScene;
Scene fig3() {
  return simScene("fig3");
}

MonteCarloResults monteCarlo(const Scene& scene, const Plan& plan, std::size_t trials,
                             double inflate = 1.0, std::uint64_t seed = 1, int threads = 0) {
  ExecutorOptions eo;
  eo.inflate = inflate;
  const Executor executor(scene, plan, eo);
  MonteCarloOptions mo;
  mo.trials = trials;
  mo.seed = seed;
  mo.threads = threads;
  return runMonteCarlo(executor, mo);
}

void expectAllSucceed(const MonteCarloResults& r) {
  EXPECT_EQ(r.successes, r.trials) << r.briefReport();
  for (std::size_t i = 0; i < std::min<std::size_t>(r.failures.size(), 5); ++i)
    ADD_FAILURE() << "trial " << r.failures[i].trial << ": " << r.failures[i].detail;
}

TEST(MonteCarlo, Fig3VisionPlanSucceedsInEveryTrial) {
  const MonteCarloResults r = monteCarlo(fig3(), simPlan("fig3_vision"), every());
  EXPECT_EQ(r.trials, every());
  expectAllSucceed(r);
  EXPECT_EQ(r.world, "model");
  EXPECT_GT(r.ms_per_trial, 0.0);
}

TEST(MonteCarlo, Fig4VisionForcePlanSucceedsInEveryTrial) {
  expectAllSucceed(monteCarlo(simScene("fig4"), simPlan("fig4_vision"), every()));
}

TEST(MonteCarlo, TypeTwoPlanSucceedsInEveryTrial) {
  expectAllSucceed(monteCarlo(simScene("friction"), simPlan("friction_vision"), every()));
}

TEST(MonteCarlo, ForceOnlyPlansSucceedInEveryTrial) {
  expectAllSucceed(monteCarlo(simScene("wide_hole"), simPlan("wide_hole_force"), every()));
  expectAllSucceed(
      monteCarlo(simScene("start_above_hole"), simPlan("start_above_hole_force"), every()));
  // Contact lost at a corner, then a contact and a stick (the planner's release plan).
  expectAllSucceed(
      monteCarlo(simScene("ledge_friction"), simPlan("ledge_friction_release"), every()));
}

// The planner as it is now: its plans for the example fig3, vision + force and (when it
// finds one) force-only, executed as they come out of the search.
TEST(MonteCarlo, PlansTheSearchFindsOnFig3Succeed) {
  const Scene scene = readSceneFile(std::string(VISCON_EXAMPLES_DIR) + "/fig3.yaml").scene;
  const Plan vision = plan(scene);
  ASSERT_EQ(vision.status, PlanStatus::kFound) << vision.message;
  expectAllSucceed(monteCarlo(scene, vision, every()));
  PlannerOptions force;  // a quick search (the planner's tests search more widely)
  force.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
  force.uniform_directions = 16;
  force.critical_directions = 8;
  force.max_steps = 5;
  const Plan f = plan(scene, force);
  if (f.status == PlanStatus::kFound)
    expectAllSucceed(monteCarlo(scene, f, every()));
  else
    EXPECT_EQ(f.status, PlanStatus::kStepLimit) << f.message;
}

// Exact position sensing (ε = 0) and a wide cone (θ = 20°), force only: the region steps'
// predicates watch the next preimages' interiors. A region step that watched the closed
// preimage itself ended where sliding along the table first met it, at the corner (1, 0)
// on the workspace bounds, and the next step failed there in about a quarter of the trials.
TEST(MonteCarlo, ExactPositionSensingPlansSucceedInEveryTrial) {
  Scene scene = readSceneFile(std::string(VISCON_EXAMPLES_DIR) + "/fig3.yaml").scene;
  scene.uncertainty.control_cone_deg = 20.0;
  scene.uncertainty.position_sensing = 0.0;
  PlannerOptions force;
  force.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
  const Plan f = plan(scene, force);
  ASSERT_EQ(f.status, PlanStatus::kFound) << f.message;
  std::size_t region_steps = 0;
  for (const PlanStep& step : f.steps) region_steps += step.stop == StopOn::kRegion;
  EXPECT_GT(region_steps, 0u);
  expectAllSucceed(monteCarlo(scene, f, every()));
}

TEST(MonteCarlo, InflatedErrorsProduceReportedFailures) {
  const Plan plan = simPlan("fig3_vision");
  const MonteCarloResults r = monteCarlo(fig3(), plan, 10000, 3.0);
  EXPECT_GT(r.failures.size(), 0u);
  EXPECT_GT(r.successes, 0u);
  EXPECT_EQ(r.trials - r.successes, r.failures.size());
  std::set<std::size_t> trials;
  std::set<std::string> reasons;
  for (const TrialFailure& f : r.failures) {
    EXPECT_GE(f.step, 1);
    EXPECT_LE(f.step, static_cast<int>(plan.steps.size()));
    EXPECT_LT(f.trial, r.trials);
    EXPECT_FALSE(f.detail.empty());
    EXPECT_THAT(f.detail, HasSubstr("step " + std::to_string(f.step)));
    EXPECT_TRUE(trials.insert(f.trial).second) << "trial " << f.trial << " reported twice";
    reasons.insert(std::string(toString(f.reason)));
  }
  // Both steps fail somewhere, for more than one reason.
  EXPECT_GE(reasons.size(), 2u);
  EXPECT_FALSE(r.failureSummary().empty());
  // The trajectories kept for pictures: successes and failures, each replayed exactly.
  EXPECT_EQ(r.paths.size(), 100u);
  std::size_t failed_paths = 0;
  for (const TrialPath& p : r.paths) {
    EXPECT_GE(p.points.size(), 2u);
    failed_paths += !p.success;
  }
  EXPECT_EQ(failed_paths, 50u);
}

// A known bad plan (tests/sim/data/README.md): Type II along the ray through the hole's rim
// corner A. The executor detects the landings on the block's top at step 2.
TEST(MonteCarlo, TypeTwoThroughTheFeatureCornerIsCaught) {
  const MonteCarloResults r = monteCarlo(simScene("wide_hole"), simPlan("wide_hole_vision"), 2000);
  EXPECT_GT(r.failures.size(), 0u);
  for (const TrialFailure& f : r.failures) {
    EXPECT_EQ(f.step, 2);
    EXPECT_EQ(f.reason, FailureReason::kOutsideExpected);
    EXPECT_NEAR(f.point.y(), 0.4, 1e-9);    // on the block's top ...
    EXPECT_NEAR(f.point.x(), -0.15, 2e-3);  // ... within the band's width of A
  }
}

TEST(MonteCarlo, ResultsDependOnTheSeedOnlyNotOnThreads) {
  const Scene scene = fig3();
  const Plan plan = simPlan("fig3_vision");
  const MonteCarloResults one = monteCarlo(scene, plan, 3000, 3.0, 42, 1);
  const MonteCarloResults two = monteCarlo(scene, plan, 3000, 3.0, 42, 2);
  const MonteCarloResults again = monteCarlo(scene, plan, 3000, 3.0, 42, 0);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, std::min(2, monteCarloThreads(0)));
  for (const MonteCarloResults* r : {&two, &again}) {
    EXPECT_EQ(r->successes, one.successes);
    ASSERT_EQ(r->failures.size(), one.failures.size());
    for (std::size_t i = 0; i < one.failures.size(); ++i) {
      EXPECT_EQ(r->failures[i].trial, one.failures[i].trial);
      EXPECT_EQ(r->failures[i].step, one.failures[i].step);
      EXPECT_EQ(r->failures[i].reason, one.failures[i].reason);
      EXPECT_EQ(r->failures[i].point, one.failures[i].point);
      EXPECT_EQ(r->failures[i].detail, one.failures[i].detail);
    }
  }
  const MonteCarloResults other = monteCarlo(scene, plan, 3000, 3.0, 43, 2);
  EXPECT_NE(other.failures.front().point, one.failures.front().point);
}

TEST(MonteCarlo, ReportsProgressAndRejectsBadOptions) {
  const Executor executor(fig3(), simPlan("fig3_vision"));
  MonteCarloOptions o;
  o.trials = 1000;
  std::size_t last = 0, calls = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 1000u);
    EXPECT_GT(done, last);
    last = done;
    ++calls;
  };
  runMonteCarlo(executor, o);
  EXPECT_EQ(last, 1000u);
  EXPECT_GE(calls, 1u);
  o.trials = 0;
  EXPECT_THROW(runMonteCarlo(executor, o), InputError);
  o.trials = 10;
  o.threads = -1;
  EXPECT_THROW(runMonteCarlo(executor, o), InputError);
}

// A stop request ends the run between chunks; what is reported is what ran.
TEST(MonteCarlo, StopEndsTheRunEarlyWithTheTrialsDone) {
  ExecutorOptions inflated;
  inflated.inflate = 3.0;
  const Executor executor(fig3(), simPlan("fig3_vision"), inflated);
  MonteCarloOptions o;
  o.trials = 100000;
  o.seed = 7;
  std::size_t seen = 0;
  o.progress = [&](std::size_t done, std::size_t) { seen = done; };
  o.stop = [&] { return seen >= 1000; };
  const MonteCarloResults r = runMonteCarlo(executor, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.trials, seen);
  EXPECT_GE(r.trials, 1000u);
  EXPECT_LT(r.trials, 100000u);
  EXPECT_EQ(r.trials - r.successes, r.failures.size());
  for (const TrialFailure& f : r.failures) EXPECT_LT(f.trial, r.trials);
  // The trials that ran are the first ones of the full run, with the same outcomes.
  o.trials = r.trials;
  o.stop = nullptr;
  const MonteCarloResults full = runMonteCarlo(executor, o);
  EXPECT_FALSE(full.interrupted);
  EXPECT_EQ(full.successes, r.successes);
  ASSERT_EQ(full.failures.size(), r.failures.size());
  for (std::size_t i = 0; i < r.failures.size(); ++i)
    EXPECT_EQ(full.failures[i].trial, r.failures[i].trial);
}

// More threads than the cores are not reported as more: the count is what ran.
TEST(MonteCarlo, ThreadsBeyondTheCoresAreReportedAsTheyRan) {
  const int cores = monteCarloThreads(0);
  EXPECT_GE(cores, 1);
  EXPECT_EQ(monteCarloThreads(1000), cores);
  EXPECT_EQ(monteCarloThreads(1), 1);
  const MonteCarloResults r = monteCarlo(fig3(), simPlan("fig3_vision"), 300, 1.0, 1, 1000);
  EXPECT_EQ(r.threads, cores);
  EXPECT_THAT(r.briefReport(), HasSubstr("on " + std::to_string(cores) + " thread(s)"));
}

}  // namespace
}  // namespace viscon
