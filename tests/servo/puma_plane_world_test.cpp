// The PUMA 560 carrying a planar scene (`simulate --world puma`): the scene's `puma:` block,
// the work cell and its sensors against independent quantities (the DH chain, the table's
// height, the admittance's steady force), the scale argument in the model world, and a few
// rendered trials of a plan on the arm.
#include "viscon/servo/puma_plane_world.h"

#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "common/test_trials.h"
#include "viscon/common/error.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/robot/puma560.h"
#include "viscon/servo/puma_execution.h"
#include "viscon/sim/line_image.h"
#include "viscon/sim/monte_carlo.h"

namespace viscon {
namespace {

std::string data(const std::string& f) {
  return std::string(VISCON_SIM_TEST_DATA) + "/" + f;
}

const char* kScene = R"(version: 1
name: s
world:
  bounds: [-1, -0.2, 1, 1.5]
  obstacles:
    - {name: table, polygon: [[-1, -0.2], [1, -0.2], [1, 0], [-1, 0]]}
uncertainty:
  start: {center: [0.5, 1.0], radius: 0.1}
  control_cone_deg: 5
goal:
  edge: {from: [-0.5, 0], to: [0.5, 0]}
planner:
  sensing: [force]
)";

TEST(ScenePuma, TheBlockIsOptionalAndReadStrictly) {
  EXPECT_FALSE(parseScene(kScene, "s.yaml").scene.puma.has_value());
  const Scene s = parseScene(std::string(kScene) +
                                 "puma: {origin: [0.5, 0.1, -0.1], x_axis: [0, 2, 0], "
                                 "y_axis: [0, 0, 1], scale: 0.25, camera_rate: 60}\n",
                             "s.yaml")
                      .scene;
  ASSERT_TRUE(s.puma.has_value());
  EXPECT_NEAR((s.puma->x_axis - Vec3(0, 1, 0)).norm(), 0, 1e-15);  // normalised
  EXPECT_EQ(s.puma->scale, 0.25);
  EXPECT_EQ(s.puma->camera_rate, 60);
  EXPECT_EQ(s.puma->latency_frames, 1);
  // The map and its inverse: X = origin + s (x X + y Y), and n = X × Y.
  const Vec3 X = s.puma->toWorld(Vec2(2, -4));
  EXPECT_NEAR((X - Vec3(0.5, 0.6, -1.1)).norm(), 0, 1e-15);
  EXPECT_NEAR((s.puma->toScene(X + 0.3 * s.puma->normal()) - Vec2(2, -4)).norm(), 0, 1e-14);
  EXPECT_NEAR(s.puma->offPlane(X + 0.3 * s.puma->normal()), 0.3, 1e-15);
  const auto rejects = [&](const std::string& block, const std::string& key) {
    try {
      parseScene(std::string(kScene) + block + "\n", "s.yaml");
      ADD_FAILURE() << block;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  rejects("puma: {scal: 0.3}", "puma.scal: unknown key; did you mean 'scale'");
  rejects("puma: {scale: 0}", "puma.scale");
  rejects("puma: {scale: 11}", "puma.scale");
  rejects("puma: {x_axis: [0, 0, 0]}", "puma.x_axis: expected a non-zero direction");
  rejects("puma: {x_axis: [1, 0, 0], y_axis: [1, 0, 1]}", "puma.y_axis: expected a direction perpendicular");
  rejects("puma: {origin: [0, 0]}", "puma.origin");
  rejects("puma: {camera_rate: 0.5}", "puma.camera_rate");
  rejects("puma: {latency_frames: 11}", "puma.latency_frames");
  rejects("puma: [1, 2]", "puma: expected a mapping");
}

TEST(PumaPlaneWorld, ReachesTheWholeExampleWorldAwayFromSingularities) {
  const Scene scene = readSceneFile(data("fig3.yaml")).scene;
  const PumaPlaneWorld w(scene);
  const DhChain arm = puma560::model();
  KinematicsWorkspace ws(arm);
  for (double y = -0.2; y <= 1.5 + 1e-9; y += 0.17)
    for (double x = -1; x <= 1 + 1e-9; x += 0.2) {
      double sigma = 0;
      const auto q = w.solve(Vec2(x, y), w.homeJoints(), &sigma);
      ASSERT_TRUE(q.has_value()) << x << " " << y;
      EXPECT_GT(sigma, 0.1) << x << " " << y;
      // Independent: the DH chain's P̂ (0.1 m along the tool's z) is in the plane there.
      const Vec3 p = arm.pointPosition(*q, Vec3(0, 0, 0.1), ws);
      EXPECT_NEAR((w.plane().toScene(p) - Vec2(x, y)).norm(), 0, 1e-6);
      EXPECT_NEAR(w.plane().offPlane(p), 0, 1e-7);
    }
  // Out of reach: a plane 3 m away.
  Scene far = scene;
  far.puma = ScenePuma{};
  far.puma->origin = Vec3(3, 0, 0);
  EXPECT_THROW(PumaPlaneWorld{far}, InputError);
}

TEST(PumaPlaneWorld, TheAdmittanceSettlesOnTheTableAtItsDesignForce) {
  const Scene scene = readSceneFile(data("fig3.yaml")).scene;
  PumaPlaneOptions o;
  PumaPlaneWorld w(scene, o);
  w.beginTrial(0);  // the exact model
  w.place(Vec2(0.7, 0.1));
  EXPECT_NEAR((w.position() - Vec2(0.7, 0.1)).norm(), 0, 1e-6);
  const double speed = 0.1 * std::hypot(2.0, 1.7);
  for (int i = 0; i < 4000; ++i) {
    w.command(Vec2(0, -speed));
    w.step(1);
  }
  const physics::PlanarTouch t = w.touch();
  EXPECT_TRUE(t.obstacle);
  EXPECT_FALSE(t.bounds);
  // v = v* + B⁻¹F = 0 along the normal: F = B |v*| = push_force, along +y (into free space).
  EXPECT_NEAR(t.force.y(), o.push_force, 0.02 * o.push_force);
  EXPECT_NEAR(t.force.x(), 0, 0.01 * o.push_force);
  EXPECT_NEAR(t.force.y(), w.gain() * speed, 1e-9 + 0.02 * o.push_force);
  // The sphere's centre rests one radius above the table top (y = 0), within the contact's
  // softness (about 30 µm at 10 N: a fifth of this 0.17 mm sphere); the sensed velocity is
  // zero.
  const double r = pumaMarkerRadius(scene);
  EXPECT_LT(w.position().y(), r);
  EXPECT_GT(w.position().y(), 0.75 * r);
  EXPECT_LT(w.sensedVelocity().norm(), 2e-3 * speed);
  EXPECT_LT(std::abs(w.drift()), 3e-3);  // metres; out of the camera's view, uncorrected
}

TEST(PumaPlaneWorld, AWrongModelMovesTheSensedPositionNotTheTrueOne) {
  const Scene scene = readSceneFile(data("fig3.yaml")).scene;
  PumaPlaneWorld w(scene);
  w.beginTrial(0);
  w.place(Vec2(0.2, 0.9));
  EXPECT_NEAR((w.sensedPosition() - w.position()).norm(), 0, 1e-9);
  w.beginTrial(12345);  // links 2 %, offsets 1°
  w.place(Vec2(0.2, 0.9));
  EXPECT_NEAR((w.position() - Vec2(0.2, 0.9)).norm(), 0, 1e-6);
  const double error = (w.sensedPosition() - w.position()).norm() * w.plane().scale;
  EXPECT_GT(error, 1e-3);   // metres: the model is wrong by millimetres ...
  EXPECT_LT(error, 0.05);   // ... not by more than 2 % of the reach plus 1° of each joint
  ASSERT_TRUE(w.cameraModel().has_value());
  EXPECT_GT((w.cameraModel()->centre() - sceneCamera(scene).centre()).norm(), 1e-3);
}

// The bound and growth of the model's position error (drawn from the tolerances, not from
// any trial) hold for the models trials draw, measured against the simulator's truth: the
// error at placed configurations across the bounds, and its change between them.
TEST(PumaPlaneWorld, TheModelErrorsBoundsHoldForTheTrialsModels) {
  for (const char* file : {"fig3.yaml", "ledge.yaml"}) {
    const Scene scene = readSceneFile(data(file)).scene;
    PumaPlaneWorld w(scene);
    const double bound = w.positionErrorBound(), growth = w.positionErrorGrowth();
    EXPECT_GT(bound, 1e-3 / w.plane().scale) << file;
    EXPECT_LT(bound, 0.05 / w.plane().scale) << file;  // 2 % of the reach plus 1° per joint
    EXPECT_GT(growth, 0.0) << file;
    EXPECT_LT(growth, 0.2) << file;
    const SceneBounds& b = scene.bounds;
    std::vector<Vec2> points;
    for (int i = 1; i <= 3; ++i)
      for (int j = 1; j <= 3; ++j)
        points.emplace_back(b.xmin + 0.25 * i * b.width(), b.ymin + 0.25 * j * b.height());
    double worst_error = 0, worst_growth = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      w.beginTrial(seed * 7919);
      std::vector<Vec2> e;
      for (const Vec2& q : points) {
        w.place(q);
        e.push_back(w.sensedPosition() - w.position());
        worst_error = std::max(worst_error, e.back().norm());
      }
      for (std::size_t i = 0; i < e.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          worst_growth = std::max(worst_growth, (e[i] - e[j]).norm() / (points[i] - points[j]).norm());
    }
    EXPECT_LE(worst_error, bound) << file;
    EXPECT_LE(worst_growth, growth) << file;
    EXPECT_GT(worst_error, 0.2 * bound) << file;  // a bound, not a blanket
    std::printf("%s: error %.4g of bound %.4g, growth %.4g of %.4g (scene units)\n", file,
                worst_error, bound, worst_growth, growth);
  }
}

// The scale argument (docs/simulation.md): multiplying every length of the scene and plan by
// s (obstacles, bounds, start ball, ε, the camera's position, focal length and sensor width;
// not angles, not pixels, not the focal length in pixels) maps every trajectory of the model
// world onto itself scaled.
Scene scaled(Scene s, double k) {
  const auto sc = [k](Vec2& p) { p *= k; };
  s.bounds = {k * s.bounds.xmin, k * s.bounds.ymin, k * s.bounds.xmax, k * s.bounds.ymax};
  for (SceneObstacle& o : s.obstacles)
    for (Vec2& p : o.polygon) sc(p);
  sc(s.robot.point);
  if (s.camera) {
    // The focal length and the sensor width are lengths too: the surfaces end at the image
    // plane, d_f in front of the centre. Their ratio, the focal length in pixels, is kept.
    sc(s.camera->center);
    s.camera->focal_length *= k;
    s.camera->width *= k;
  }
  for (SceneFeature& f : s.features) sc(f.point);
  sc(s.uncertainty.start_center);
  s.uncertainty.start_radius *= k;
  s.uncertainty.position_sensing *= k;
  sc(s.goal.from);
  sc(s.goal.to);
  for (Vec2& p : s.goal.region) sc(p);
  return s;
}

PolygonSet scaled(const PolygonSet& set, double k) {
  PolygonSet out;
  for (const PolygonWithHoles& p : set.polygons()) {
    const auto poly = [k](const Polygon& q) {
      std::vector<Vec2> v = q.vertices();
      for (Vec2& x : v) x *= k;
      return Polygon(v);
    };
    std::vector<Polygon> holes;
    for (const Polygon& h : p.holes()) holes.push_back(poly(h));
    out = out.unionWith(PolygonSet(PolygonWithHoles(poly(p.outer()), holes)));
  }
  return out;
}

Plan scaled(Plan p, double k) {
  for (PlanStep& s : p.steps) {
    s.stop_region = scaled(s.stop_region, k);
    s.stop_travel *= k;
    for (Segment& g : s.expected_segments) g = {k * g.a, k * g.b};
    s.expected_region = scaled(s.expected_region, k);
    s.preimage = scaled(s.preimage, k);
    for (Segment& g : s.preimage_segments) g = {k * g.a, k * g.b};
  }
  return p;
}

std::string firstDifference(const MonteCarloResults& a, const MonteCarloResults& b) {
  for (std::size_t i = 0; i < std::min(a.failures.size(), b.failures.size()); ++i)
    if (a.failures[i].trial != b.failures[i].trial || a.failures[i].step != b.failures[i].step)
      return a.failures[i].detail + " | " + b.failures[i].detail;
  return "";
}

TEST(PumaScale, TheSamePlanAtScaleOneAndScaleSGivesTheSameOutcomes) {
  for (const auto& [scene_file, plan_file] :
       {std::pair{"fig3.yaml", "fig3_vision.json"}, {"ledge.yaml", "ledge_release.json"},
        {"wide_hole.yaml", "wide_hole_vision.json"}}) {
    const Scene scene = readSceneFile(data(scene_file)).scene;
    const Plan plan = readPlanFile(data(plan_file));
    for (const double inflate : {1.0, 3.0}) {
      ExecutorOptions eo;
      eo.inflate = inflate;
      MonteCarloOptions mo;
      mo.trials = test::modelTrials(200);
      mo.seed = 7;
      mo.keep_paths = 0;
      const MonteCarloResults a = runMonteCarlo(Executor(scene, plan, eo), mo);
      // A power of two: every scaled coordinate is exact, so any difference is the model's.
      const double k = 0.25;
      const MonteCarloResults b = runMonteCarlo(Executor(scaled(scene, k), scaled(plan, k), eo), mo);
      EXPECT_EQ(a.successes, b.successes) << plan_file << " K = " << inflate;
      ASSERT_EQ(a.failures.size(), b.failures.size()) << plan_file << " K = " << inflate
                                                      << ": " << firstDifference(a, b);
      for (std::size_t i = 0; i < a.failures.size(); ++i) {
        EXPECT_EQ(a.failures[i].trial, b.failures[i].trial);
        EXPECT_EQ(a.failures[i].step, b.failures[i].step);
        EXPECT_EQ(a.failures[i].reason, b.failures[i].reason);
        EXPECT_NEAR((k * a.failures[i].point - b.failures[i].point).norm(), 0, 1e-6 * k);
      }
      if (inflate == 3.0) {
        EXPECT_GT(a.failures.size(), 0u) << plan_file;  // the comparison can fail
      }
    }
  }
}

// A trace against its trial's path: from the start (time 0, step 0) to the trial's last
// point, times increasing by at most one period, steps in order, and every step present.
void expectConsistentTrace(const TrialTrace& t, const TrialPath& p, const Plan& plan,
                           double period) {
  EXPECT_EQ(t.trial, p.trial);
  EXPECT_EQ(t.success, p.success);
  ASSERT_FALSE(t.points.empty());
  EXPECT_EQ(t.points.front().step, 0);
  EXPECT_LT(t.points.front().time, 1e-3);
  EXPECT_LT((t.points.front().position - p.points.front()).norm(), 1e-3);
  EXPECT_EQ((t.points.back().position - p.points.back()).norm(), 0.0);  // the same instant
  EXPECT_EQ(t.points.back().step, static_cast<int>(plan.steps.size()));
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    EXPECT_GE(t.points[k].time, t.points[k - 1].time);
    EXPECT_LE(t.points[k].time - t.points[k - 1].time, period + 1e-9);
    EXPECT_GE(t.points[k].step, t.points[k - 1].step);
    EXPECT_LE(t.points[k].step - t.points[k - 1].step, 1);
    // The arm's sensed position is the wrong model's (links 2 %, offsets 1°): close, not equal.
    EXPECT_LT((t.points[k].sensed - t.points[k].position).norm(), 0.2);
  }
}

// Width and height from a PNG file's IHDR chunk; (0, 0) when it is not one.
std::pair<int, int> pngSize(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  unsigned char h[24] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h) || h[1] != 'P' || h[12] != 'I')
    return {0, 0};
  const auto be = [&](int at) { return (h[at] << 24) | (h[at + 1] << 16) | (h[at + 2] << 8) | h[at + 3]; };
  return {be(16), be(20)};
}

// Runs the plan's trials on the arm (after the pre-trial check, where `check_first`) and
// expects every one to succeed.
void expectEveryTrialSucceeds(const char* scene_file, const char* plan_file, std::size_t trials,
                              std::uint64_t seed, bool check_first) {
  const Scene scene = readSceneFile(data(scene_file)).scene;
  const Plan plan = readPlanFile(data(plan_file));
  const PumaPlaneOptions po = pumaOptionsFor(scene, plan);
  const physics::PhysicsExecutor ex(scene, plan, pumaExecutorOptions(scene, po, 1.0, true));
  if (check_first) {
    PumaPlaneWorld check(scene, po);
    checkPlanOnArm(check, scene, plan, ex.model().startRadius());
  }
  MonteCarloOptions mo;
  mo.trials = trials;
  mo.seed = seed;
  const MonteCarloResults r = runPumaMonteCarlo(ex, mo, po);
  EXPECT_EQ(r.successes, r.trials) << (r.failures.empty() ? "" : r.failures[0].detail);
}

// A plan on the arm, rendered: a few trials here (50 in docs/simulation.md's benchmark).
TEST(PumaExecution, Fig3SucceedsOnTheArmWithAWrongModel) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Scene scene = readSceneFile(data("fig3.yaml")).scene;
  const Plan plan = readPlanFile(data("fig3_vision.json"));
  const PumaPlaneOptions po = pumaOptionsFor(scene, plan);
  const physics::PhysicsExecutor ex(scene, plan, pumaExecutorOptions(scene, po, 1.0, true));
  PumaPlaneWorld check(scene, po);
  checkPlanOnArm(check, scene, plan, ex.model().startRadius());
  MonteCarloOptions mo;
  // Three trials (about 5 s of CPU each); one in the sanitizer build, which sets
  // VISCON_PHYSICS_TRIALS (a rendered PUMA trial is ten times slower there).
  mo.trials = std::getenv("VISCON_PHYSICS_TRIALS") ? 1 : 3;
  mo.seed = 1;
  mo.keep_paths = mo.trials;
  mo.keep_traces = true;
  const std::filesystem::path frames =
      std::filesystem::path(::testing::TempDir()) / "viscon_puma_frames";
  std::filesystem::remove_all(frames);
  std::filesystem::create_directories(frames);
  const MonteCarloResults r = runPumaMonteCarlo(ex, mo, po, pumaFrameWriter(frames.string()));
  EXPECT_EQ(r.world, "puma");
  EXPECT_EQ(r.successes, r.trials) << (r.failures.empty() ? "" : r.failures[0].detail);
  ASSERT_EQ(r.traces.size(), r.paths.size());
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    const TrialPath& p = r.paths[i];
    // Each path starts in the start ball and ends in the goal (the hole's floor corner).
    EXPECT_LE((p.points.front() - scene.uncertainty.start_center).norm(),
              scene.uncertainty.start_radius + 1e-6);
    EXPECT_NEAR(p.points.back().y(), 0.2, 0.01);
    expectConsistentTrace(r.traces[i], p, plan, ex.options().trace_period);
    // The world's figures of the trial: frames at the scene's camera rate over its
    // simulated time (the trace's last sample is the last step's end), out-of-plane drift
    // (the wrong model's, 2–4 mm here) held by the plane correction to under a quarter of
    // the obstacles' 4 cm half-width across the plane, and a regular Jacobian.
    std::map<std::string, double> fig(r.traces[i].figures.begin(), r.traces[i].figures.end());
    ASSERT_EQ(fig.size(), 5u);
    const double rate = scene.puma.value_or(ScenePuma{}).camera_rate;
    const double duration = r.traces[i].points.back().time;
    EXPECT_NEAR(fig["frames"], rate * duration, 2.0);
    EXPECT_LE(fig["frames_without_marker"], fig["frames"]);
    EXPECT_GT(fig["max_out_of_plane_drift_m"], 0.0);
    EXPECT_LT(fig["max_out_of_plane_drift_m"], 1e-2);
    EXPECT_GT(fig["min_jacobian_singular_value"], 0.0);
    EXPECT_GE(fig["max_dls_damping"], 0.0);
    // A frame of the start and of every step's end, 640 × 480 PNG files.
    for (std::size_t k = 0; k <= plan.steps.size(); ++k) {
      const std::filesystem::path f =
          frames / ("trial000" + std::to_string(p.trial) + "_step" + std::to_string(k) + ".png");
      EXPECT_EQ(pngSize(f), std::make_pair(640, 480)) << f;
    }
  }
}

// fig4's vision + force on the arm with the camera 1 cm / 1° off: the goal on the floor is
// no feature, and its image is known only to the poses that fit the frame (about 36 of its
// 60 px). With the goal's image taken from the one feature in view plus the model's offset,
// a 0.7 px marker and the servo nulling the error to ¼ px, 23 of 50 succeeded.
TEST(PumaExecution, Fig4SucceedsOnTheArmWithAWrongCamera) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  // About 1 s each.
  expectEveryTrialSucceeds("fig4.yaml", "fig4_vision.json", test::physicsTrials(6), 1, true);
}

// start_above_hole's second step slides along the block's top at 0.87 % of |v*| (the
// planner's 0.5° margin) into the hole: the wrist force reaches the world frame through the
// wrong model's tool orientation, and uncorrected its admittance answer stopped the tool on
// the top (trial 6 of seed 1 among 5 of 50); the force frame calibrated on the first
// contact's known normal lets it slide.
TEST(PumaExecution, AFrictionlessSlideAtThePlannersMarginSucceedsOnTheArm) {
  expectEveryTrialSucceeds("start_above_hole.yaml", "start_above_hole_force.json",
                           test::physicsTrials(8), 1, false);  // ~3 s each
}

// A force-only plan with friction on the arm: it lands on the ledge at |v*|, slides along
// its top (μ = 0.3), loses the contact at its corner (the release predicate), drops on to the
// ledge's side and sticks on the floor. With a 2 N admittance and a 200 N·m/rad servo the tool
// bounced off at every landing and the release fired mid-face (0 of 10).
TEST(PumaExecution, TheLedgeWithFrictionSucceedsOnTheArmWithAWrongModel) {
  // About 0.6 s each (no camera in this scene).
  expectEveryTrialSucceeds("ledge_friction.yaml", "ledge_friction_release.json",
                           test::physicsTrials(8), 3, true);
}

// The ledge's drop stops on the sensed position (ε = 0) in a square 0.2 wide, and the
// wrong model reads it up to 0.09 off (19 of 50 stopped above the square, the reading below
// the truth): corrected on the ledge's top, the error left is its growth over the drop,
// which the stop keeps inside the square (docs/simulation.md).
TEST(PumaExecution, APositionStopWithEpsilonZeroSucceedsOnAWrongModelCalibratedOnContacts) {
  // About 0.2 s each (no camera in this scene); trial 0 of seed 1 failed before.
  expectEveryTrialSucceeds("ledge.yaml", "ledge_release.json", test::physicsTrials(16), 1, true);
}

TEST(PumaExecution, APlanOutOfReachIsRefusedBeforeAnyTrialNamingTheStep) {
  Scene scene = readSceneFile(data("fig3.yaml")).scene;
  const Plan plan = readPlanFile(data("fig3_vision.json"));
  scene.puma = ScenePuma{};
  scene.puma->origin = Vec3(0.6, 0.0, -0.45);  // the scene's top out of reach, its centre not
  scene.puma->scale = 0.8;
  PumaPlaneWorld w(scene);
  try {
    checkPlanOnArm(w, scene, plan, 0.1);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("out of the PUMA's reach"), std::string::npos) << m;
    EXPECT_TRUE(m.find("the start") != std::string::npos || m.find("plan step") != std::string::npos) << m;
  }
}

// The marker: 1.25 px of the 640-pixel camera at fig4's goal (the farthest point, on the
// floor 0.8 below the camera), and in fig3, whose plan runs Type II along A, 0.8 of the
// band offset 0.8 visual_px at A's depth (eq. 1 by hand: depth along the look direction).
TEST(PumaPlaneWorld, TheMarkerIsSeenAndPassesATypeIIStepsCorner) {
  const Scene fig4 = readSceneFile(data("fig4.yaml")).scene;
  const double f_px = 640 * fig4.camera->focal_length / fig4.camera->width;  // 800
  EXPECT_NEAR(2 * pumaMarkerRadius(fig4) * f_px / 0.8, kPumaMarkerPixels, 1e-9);
  EXPECT_EQ(pumaMarkerRadius(fig4, readPlanFile(data("fig4_vision.json"))), pumaMarkerRadius(fig4));
  const Scene fig3 = readSceneFile(data("fig3.yaml")).scene;
  const Vec2 look = fig3.camera->look.normalized();
  const double depth_a = (fig3.features[0].point - fig3.camera->center).dot(look);
  const double offset = 0.8 * fig3.uncertainty.visual_px * fig3.camera->width / fig3.camera->pixels *
                        depth_a / fig3.camera->focal_length;
  const double r = pumaMarkerRadius(fig3, readPlanFile(data("fig3_vision.json")));
  EXPECT_NEAR(r, 0.8 * offset, 1e-12);
  EXPECT_LT(r, pumaMarkerRadius(fig3));
}

// The message of checkPlanOnArm's refusal, or "" when it accepts.
std::string refusal(const Scene& scene, const Plan& plan, const PumaPlaneOptions& po) {
  PumaPlaneWorld w(scene, po);
  try {
    checkPlanOnArm(w, scene, plan, scene.uncertainty.start_radius);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string refusal(const Scene& scene, const Plan& plan) {
  return refusal(scene, plan, pumaOptionsFor(scene, plan));
}

// A camera turned away from the feature a plan watches: the crossing of A cannot be seen.
TEST(PumaExecution, AFeatureOutOfViewIsRefusedBeforeAnyTrialNamingTheStep) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  Scene scene = readSceneFile(data("fig3.yaml")).scene;
  const Plan plan = readPlanFile(data("fig3_vision.json"));
  EXPECT_EQ(refusal(scene, plan), "");
  // Turned 30° counter-clockwise: A (the hole's rim corner) leaves the 21.8° half-field.
  const double a = 30.0 * std::numbers::pi / 180.0;
  const Vec2 l = scene.camera->look;
  scene.camera->look = Vec2(std::cos(a) * l.x() - std::sin(a) * l.y(), std::sin(a) * l.x() + std::cos(a) * l.y());
  const Camera2D turned = sceneCamera(scene);
  ASSERT_FALSE(turned.inFieldOfView(scene.features[0].point));  // the oracle: eq. (1)
  const std::string m = refusal(scene, plan);
  EXPECT_NE(m.find("plan step 1 (stopped by crossing A)"), std::string::npos) << m;
  EXPECT_NE(m.find("outside the camera's field of view"), std::string::npos) << m;
}

// fig4's goal on the floor, 0.8 from the camera: a marker 0.7 px wide (the radius before
// kPumaMarkerPixels) covered from 0 to 0.47 px of the image row there and was lost in 16 of
// 50 trials; the check refuses it at the goal, and accepts the default marker.
TEST(PumaExecution, AMarkerTooSmallToSeeAtTheGoalIsRefusedNamingTheStep) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Scene scene = readSceneFile(data("fig4.yaml")).scene;
  const Plan plan = readPlanFile(data("fig4_vision.json"));
  EXPECT_EQ(refusal(scene, plan), "");
  PumaPlaneOptions small;
  small.marker_radius = pumaMarkerRadius(scene) * 0.7 / kPumaMarkerPixels;
  const std::string m = refusal(scene, plan, small);
  EXPECT_NE(m.find("plan step 2 (vision + force) converging on its goal"), std::string::npos) << m;
  EXPECT_NE(m.find("under the quarter pixel"), std::string::npos) << m;
}

}  // namespace
}  // namespace viscon
