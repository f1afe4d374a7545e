// Timings of the geometry module on random planar scenes: C-space construction (Minkowski
// sums, union, free space, boundary edges) and ray shooting, for n obstacle edges.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "viscon/geometry/cspace.h"

namespace {

using viscon::Box;
using viscon::CSpace;
using viscon::Polygon;
using viscon::Vec2;

struct Scene {
  Box bounds{Vec2(0, 0), Vec2(1, 1)};
  std::vector<Polygon> obstacles;
  Polygon robot{std::vector<Vec2>{{-0.1, -0.1}, {0.1, -0.1}, {0, 0.1}}};
};

// n obstacle edges in total: polygons of 8 vertices, one star-shaped polygon per cell of a
// jittered grid (so they never overlap), in a box of side sqrt(cells).
Scene randomScene(int edges, unsigned seed) {
  constexpr int kVertices = 8;
  const int count = std::max(1, edges / kVertices);
  const int side = static_cast<int>(std::ceil(std::sqrt(count)));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.12, 0.3), jitter(0.1, 0.9), shift(-0.05, 0.05);
  Scene scene;
  scene.bounds = Box(Vec2(0, 0), Vec2(side, side));
  for (int k = 0; k < count; ++k) {
    const Vec2 centre(k % side + 0.5 + shift(rng), k / side + 0.5 + shift(rng));
    std::vector<Vec2> v;
    for (int i = 0; i < kVertices; ++i) {
      const double a = 2.0 * std::numbers::pi * (i + jitter(rng)) / kVertices;
      v.push_back(centre + radius(rng) * Vec2(std::cos(a), std::sin(a)));
    }
    scene.obstacles.emplace_back(std::move(v));
  }
  return scene;
}

void BM_CSpaceConstruction(benchmark::State& state) {
  const Scene scene = randomScene(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    CSpace cs(scene.bounds, scene.obstacles, scene.robot);
    benchmark::DoNotOptimize(cs.boundaryEdges().data());
  }
  state.counters["obstacle_edges"] = static_cast<double>(scene.obstacles.size() * 8);
}
BENCHMARK(BM_CSpaceConstruction)->Arg(100)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

void BM_CSpacePointRobot(benchmark::State& state) {
  const Scene scene = randomScene(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    CSpace cs(scene.bounds, scene.obstacles, std::nullopt);
    benchmark::DoNotOptimize(cs.boundaryEdges().data());
  }
}
BENCHMARK(BM_CSpacePointRobot)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// Queries from random free configurations in random directions.
template <bool kGrid>
void rayShooting(benchmark::State& state) {
  const Scene scene = randomScene(static_cast<int>(state.range(0)), 2);
  const CSpace cs(scene.bounds, scene.obstacles, scene.robot);
  std::vector<viscon::Segment> segs;
  for (const auto& e : cs.boundaryEdges()) segs.push_back({e.a, e.b});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, scene.bounds.width()), ang(0, 2 * std::numbers::pi);
  std::vector<std::pair<Vec2, Vec2>> queries;
  while (queries.size() < 1024) {
    const Vec2 q(u(rng), u(rng));
    const double a = ang(rng);
    if (cs.isFree(q)) queries.emplace_back(q, Vec2(std::cos(a), std::sin(a)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [q, d] = queries[i++ % queries.size()];
    if constexpr (kGrid)
      benchmark::DoNotOptimize(cs.shoot(q, d));
    else
      benchmark::DoNotOptimize(viscon::firstHit(segs, q, d));
  }
  state.counters["boundary_edges"] = static_cast<double>(segs.size());
}
void BM_RayShootGrid(benchmark::State& state) {
  rayShooting<true>(state);
}
void BM_RayShootLinear(benchmark::State& state) {
  rayShooting<false>(state);
}
BENCHMARK(BM_RayShootGrid)->Arg(100)->Arg(1000)->Arg(4000);
BENCHMARK(BM_RayShootLinear)->Arg(100)->Arg(1000)->Arg(4000);

}  // namespace

BENCHMARK_MAIN();
