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
  physics::PlanarWorld w(fig3());
  w.place(Vec2(0.3, 0.9));
  LineImage image;
  for (auto _ : state) {
    w.renderLine(image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_RenderLineFrameMujoco)->Unit(benchmark::kMillisecond);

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

void physicsTrial(benchmark::State& state, const char* scene, const char* plan, bool rendered) {
  std::string why;
  if (rendered && !physics::offscreenAvailable(&why)) {
    state.SkipWithError(("offscreen rendering unavailable: " + why).c_str());
    return;
  }
  const Scene s = readSceneFile(data(scene)).scene;
  const Plan p = readPlanFile(data(plan));
  physics::PhysicsOptions o;
  o.rendered = rendered;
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
void BM_PhysicsTrialFig3Geometric(benchmark::State& s) {
  physicsTrial(s, "fig3.yaml", "fig3_vision.json", false);
}
void BM_PhysicsTrialFig4Rendered(benchmark::State& s) {
  physicsTrial(s, "fig4.yaml", "fig4_vision.json", true);
}
BENCHMARK(BM_PhysicsTrialFig3Rendered)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_PhysicsTrialFig3Geometric)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_PhysicsTrialFig4Rendered)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
