// The planar physics world: one rendered 1-D frame (MuJoCo offscreen, EGL, software), the
// vision pipeline's extraction, the model world's ray-cast frame, and whole physics trials of
// the fig3 and fig4 plans (rendered vision and the geometric shortcut).
#include <benchmark/benchmark.h>

#include <string>

#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/physics_executor.h"
#include "viscon/physics/planar_world.h"
#include "viscon/sim/line_image.h"

namespace {

using namespace viscon;

std::string data(const std::string& f) {
  return std::string(VISCON_SIM_TEST_DATA) + "/" + f;
}

const Scene& fig3() {
  static const Scene s = readSceneFile(data("fig3.yaml")).scene;
  return s;
}

void BM_RenderLineFrameMujoco(benchmark::State& state) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) {
    state.SkipWithError(("offscreen rendering unavailable: " + why).c_str());
    return;
  }
  // Arguments: rendered rows (the middle one is read), multisamples, sub-pixels per pixel.
  physics::PlanarWorldOptions o;
  o.image_rows = static_cast<int>(state.range(0));
  o.samples = static_cast<int>(state.range(1));
  o.supersample = static_cast<int>(state.range(2));
  o.render_window = state.range(3) != 0;
  physics::PlanarWorld w(fig3(), o);
  w.place(Vec2(0.3, 0.9));
  LineImage image;
  for (auto _ : state) {
    w.renderLine(image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_RenderLineFrameMujoco)
    ->ArgNames({"rows", "samples", "supersample", "window"})
    ->Args({9, 8, 1, 0})  // the earlier default: 9 whole rows, 8× multisampling
    ->Args({1, 8, 1, 0})
    ->Args({1, 4, 1, 0})
    ->Args({1, 0, 1, 0})
    ->Args({1, 0, 3, 0})
    ->Args({1, 0, 5, 0})
    ->Args({1, 0, 9, 0})
    ->Args({1, 8, 1, 1})  // the default: one row, 8× MSAA, the robot's columns only
    ->Args({1, 0, 5, 1})
    ->Args({9, 8, 1, 1})
    ->Unit(benchmark::kMillisecond);

void BM_RenderLineFrameModel(benchmark::State& state) {
  const LineRenderer r(fig3(), physics::defaultRobotRadius(fig3()));
  LineImage image;
  for (auto _ : state) {
    r.render(Vec2(0.3, 0.9), image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_RenderLineFrameModel)->Unit(benchmark::kMillisecond);

void BM_ReadLineImage(benchmark::State& state) {
  const LineRenderer r(fig3(), physics::defaultRobotRadius(fig3()));
  const Camera2D cam = sceneCamera(fig3());
  LineImage image;
  r.render(Vec2(0.3, 0.9), image);
  for (auto _ : state) benchmark::DoNotOptimize(readLineImage(cam, image));
}
BENCHMARK(BM_ReadLineImage)->Unit(benchmark::kMicrosecond);

void physicsTrial(benchmark::State& state, const char* scene, const char* plan, bool rendered,
                  const physics::PlanarWorldOptions& world = {}) {
  std::string why;
  if (rendered && !physics::offscreenAvailable(&why)) {
    state.SkipWithError(("offscreen rendering unavailable: " + why).c_str());
    return;
  }
  const Scene s = readSceneFile(data(scene)).scene;
  const Plan p = readPlanFile(data(plan));
  physics::PhysicsOptions o;
  o.rendered = rendered;
  o.world = world;
  const physics::PhysicsExecutor ex(s, p, o);
  physics::PlanarWorld w = ex.makeWorld();
  std::uint64_t trial = 0;
  std::size_t ok = 0;
  for (auto _ : state) ok += ex.runTrial(w, 1, trial++).success ? 1 : 0;
  state.counters["success"] = benchmark::Counter(double(ok) / double(std::max<std::uint64_t>(trial, 1)));
}

void BM_PhysicsTrialFig3Rendered(benchmark::State& s) {
  physicsTrial(s, "fig3.yaml", "fig3_vision.json", true);
}
// The earlier rendering, as the baseline: 9 whole rows, 8× multisampling, every frame.
void BM_PhysicsTrialFig3RenderedWholeFrames(benchmark::State& s) {
  physics::PlanarWorldOptions w;
  w.image_rows = 9;
  w.samples = 8;
  w.supersample = 1;
  w.render_window = false;
  physicsTrial(s, "fig3.yaml", "fig3_vision.json", true, w);
}
void BM_PhysicsTrialFig3Geometric(benchmark::State& s) {
  physicsTrial(s, "fig3.yaml", "fig3_vision.json", false);
}
void BM_PhysicsTrialFig4Rendered(benchmark::State& s) {
  physicsTrial(s, "fig4.yaml", "fig4_vision.json", true);
}
BENCHMARK(BM_PhysicsTrialFig3Rendered)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_PhysicsTrialFig3RenderedWholeFrames)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_PhysicsTrialFig3Geometric)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_PhysicsTrialFig4Rendered)->Unit(benchmark::kMillisecond)->Iterations(20);

// Monte Carlo throughput of rendered fig3 trials (runPhysicsMonteCarlo: one world and EGL
// context per TBB thread, made in the run: about a second of set-up), `trials` per
// iteration on `threads` threads, trials/s counted. `window` 1: the default rendering, 0:
// the earlier one (9 whole rows, 8× MSAA).
void BM_PhysicsMonteCarloFig3Rendered(benchmark::State& state) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) {
    state.SkipWithError(("offscreen rendering unavailable: " + why).c_str());
    return;
  }
  const Scene s = readSceneFile(data("fig3.yaml")).scene;
  const Plan p = readPlanFile(data("fig3_vision.json"));
  physics::PhysicsOptions o;
  if (state.range(1) == 0) {
    o.world.image_rows = 9;
    o.world.render_window = false;
  }
  const physics::PhysicsExecutor ex(s, p, o);
  MonteCarloOptions mc;
  mc.trials = static_cast<std::size_t>(state.range(2));
  mc.threads = static_cast<int>(state.range(0));
  mc.keep_paths = 0;
  std::size_t trials = 0, ok = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    mc.seed = seed++;
    const MonteCarloResults r = physics::runPhysicsMonteCarlo(ex, mc);
    trials += r.trials;
    ok += r.successes;
  }
  state.counters["trials_per_s"] = benchmark::Counter(double(trials), benchmark::Counter::kIsRate);
  state.counters["success"] = benchmark::Counter(double(ok) / double(std::max<std::size_t>(trials, 1)));
}
BENCHMARK(BM_PhysicsMonteCarloFig3Rendered)
    ->ArgNames({"threads", "window", "trials"})
    ->Args({1, 1, 200})
    ->Args({2, 1, 200})
    ->Args({2, 0, 20})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
