// Timings of the planning module on random scenes of n obstacle edges (random_scene.h):
// the strong backprojection of a contact goal (DESIGN §6 targets O(n log n)), the scene
// generator itself (C-space construction included) and the critical directions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

#include "viscon/io/scene_reader.h"
#include "viscon/planning/backprojection.h"
#include "viscon/planning/critical_directions.h"
#include "viscon/planning/planner.h"
#include "viscon/planning/random_scene.h"

namespace {

using viscon::RandomScene;

constexpr double kTheta = 10.0 * std::numbers::pi / 180.0;
constexpr double kFriction = 0.3;
constexpr std::uint64_t kSeed = 2024;

// One scene per size, built on first use and kept, so only the measured call is timed.
const RandomScene& sceneWith(std::int64_t edges) {
  static std::map<std::int64_t, std::unique_ptr<RandomScene>> cache;
  std::unique_ptr<RandomScene>& slot = cache[edges];
  if (!slot)
    slot = std::make_unique<RandomScene>(
        viscon::generateScene(static_cast<std::size_t>(edges), kSeed));
  return *slot;
}

// reference: the plain exact sweep (BackprojectionOptions::reference_arrangement), the
// baseline of the filtered arrangement in the same run.
void strongBackprojection(benchmark::State& state, bool reference) {
  const RandomScene& scene = sceneWith(state.range(0));
  viscon::MotionModel motion;
  motion.velocity = viscon::RandomSceneOptions{}.velocity;  // the goal faces it
  motion.cone_half_angle = kTheta;
  motion.friction = kFriction;
  viscon::Termination termination;
  termination.on = viscon::StopOn::kContact;
  viscon::BackprojectionOptions options;
  options.weak = false;
  options.reference_arrangement = reference;
  viscon::BackprojectionStats stats;
  for (auto _ : state) {
    const viscon::Backprojection b =
        viscon::backproject(scene.cspace, motion, termination, scene.goal, options);
    benchmark::DoNotOptimize(b.strong.empty());
    stats = b.stats;
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["faces"] = static_cast<double>(stats.faces);
  state.counters["rays"] = static_cast<double>(stats.rays);
  state.counters["inserted"] = stats.rays_inserted ? 1.0 : 0.0;  // 0: a second sweep ran
  state.SetComplexityN(state.range(0));
}
void BM_StrongBackprojection(benchmark::State& state) { strongBackprojection(state, false); }
void BM_StrongBackprojectionReference(benchmark::State& state) {
  strongBackprojection(state, true);
}
BENCHMARK(BM_StrongBackprojection)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(10000)
    ->Arg(16000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);
BENCHMARK(BM_StrongBackprojectionReference)
    ->Arg(1000)
    ->Arg(10000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// The planner's typical call: fig3's C-space (examples/fig3.yaml: a table and a block with a
// hole, point robot, 12 free-space boundary edges), the hole's floor as the goal, θ = 10°,
// frictionless, v* straight down; range(0): 0 first contact, 1 sticking. The planner makes
// about 2,000 such calls for fig3, so their constant dominates its planning time.
void backprojectionSmall(benchmark::State& state, bool reference) {
  static const viscon::CSpace cspace(
      viscon::Box(viscon::Vec2(-1.0, -0.2), viscon::Vec2(1.0, 1.5)),
      {viscon::Polygon({{-1.0, -0.2}, {1.0, -0.2}, {1.0, 0.0}, {-1.0, 0.0}}),
       viscon::Polygon({{-0.5, 0.0}, {0.35, 0.0}, {0.35, 0.4}, {0.05, 0.4}, {0.05, 0.2},
                        {-0.05, 0.2}, {-0.05, 0.4}, {-0.5, 0.4}})},
      std::nullopt);
  viscon::MotionModel motion;
  motion.velocity = viscon::Vec2(0.0, -1.0);
  motion.cone_half_angle = kTheta;
  viscon::Termination termination;
  termination.on = state.range(0) == 0 ? viscon::StopOn::kContact : viscon::StopOn::kStick;
  viscon::Goal goal;
  goal.segments.push_back({viscon::Vec2(-0.05, 0.2), viscon::Vec2(0.05, 0.2)});
  viscon::BackprojectionOptions options;
  options.weak = false;
  options.reference_arrangement = reference;
  viscon::BackprojectionStats stats;
  for (auto _ : state) {
    const viscon::Backprojection b =
        viscon::backproject(cspace, motion, termination, goal, options);
    benchmark::DoNotOptimize(b.strong.empty());
    stats = b.stats;
  }
  state.counters["faces"] = static_cast<double>(stats.faces);
  state.counters["rays"] = static_cast<double>(stats.rays);
  state.counters["inserted"] = stats.rays_inserted ? 1.0 : 0.0;
}
void BM_BackprojectionSmall(benchmark::State& state) { backprojectionSmall(state, false); }
void BM_BackprojectionSmallReference(benchmark::State& state) {
  backprojectionSmall(state, true);
}
BENCHMARK(BM_BackprojectionSmall)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BackprojectionSmallReference)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_GenerateScene(benchmark::State& state) {
  std::uint64_t seed = kSeed;
  for (auto _ : state) {
    const RandomScene scene =
        viscon::generateScene(static_cast<std::size_t>(state.range(0)), seed++);
    benchmark::DoNotOptimize(scene.cspace.boundaryEdges().data());
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_GenerateScene)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(16000)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// The planner end to end on the paper's examples (examples/*.yaml), as `viscon plan` runs
// it: the C-space built once outside the loop, then the whole search with the default
// options. range(0): 0 fig3 vision + force, 1 fig3 force + position (exhaustive), 2 fig4
// vision + force. The counters give the plan's steps and backprojections.
void BM_PlanExample(benchmark::State& state) {
  static const char* const kFiles[] = {"fig3.yaml", "fig3.yaml", "fig4.yaml"};
  const std::int64_t which = state.range(0);
  const viscon::Scene scene =
      viscon::readSceneFile(std::string(VISCON_EXAMPLES_DIR "/") + kFiles[which]).scene;
  const viscon::PlanningProblem problem = viscon::makeProblem(scene);
  viscon::PlannerOptions options;
  if (which == 1) options.sensing = {viscon::Sensing::kForce, viscon::Sensing::kPosition};
  viscon::Plan result;
  for (auto _ : state) {
    result = viscon::plan(problem, scene.name, options);
    benchmark::DoNotOptimize(result.steps.data());
  }
  if (result.status != viscon::PlanStatus::kFound) state.SkipWithError("no plan found");
  state.counters["steps"] = static_cast<double>(result.steps.size());
  state.counters["backprojections"] = static_cast<double>(result.backprojections);
}
BENCHMARK(BM_PlanExample)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Edge events and the vertex pairs within two cells (the pruning a planner would use on a
// cluttered scene; all O(V²) pairs at n = 16000 would be 2·10⁸ of them).
void BM_CriticalDirections(benchmark::State& state) {
  const RandomScene& scene = sceneWith(state.range(0));
  viscon::CriticalDirectionOptions options;
  options.max_pair_distance = 2.0 * viscon::RandomSceneOptions{}.cell;
  std::size_t count = 0;
  for (auto _ : state) {
    const std::vector<double> angles = viscon::criticalDirections(
        scene.cspace.boundaryEdges(), scene.goal.segments, kTheta, kFriction, options);
    count = angles.size();
    benchmark::DoNotOptimize(angles.data());
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["directions"] = static_cast<double>(count);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_CriticalDirections)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(16000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

}  // namespace

BENCHMARK_MAIN();
