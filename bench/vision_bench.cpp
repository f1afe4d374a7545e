// The camera side of the physics servo loop (DESIGN §5, §7): one 640×480 frame of the PUMA 560
// work cell rendered offscreen by MuJoCo (EGL, Mesa's software rasteriser here), the
// extraction of P̂'s marker (sub-pixel centroid) and of the block's edge from it, and the two
// together. Every benchmark needs a rendered frame: without offscreen rendering each reports
// the reason as an error. Compare medians over repetitions (--benchmark_repetitions=10).
#include <benchmark/benchmark.h>

#include <numbers>
#include <string>

#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/puma_world.h"
#include "viscon/robot/puma560.h"
#include "viscon/vision/edge_extractor.h"
#include "viscon/vision/marker_extractor.h"

namespace {

using namespace viscon;

struct Cell {
  Camera camera = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(),
                                 0.008, Sensor::fromSize(0.0064, 0.0048, 640, 480));
  physics::PumaWorld world{puma560::model(), camera};
  physics::Frame frame;
  Vec2 edge_from, edge_to;
  Cell() {
    JointVector q;
    q << 0, std::numbers::pi / 4, -std::numbers::pi, 0, std::numbers::pi / 4, 0;
    world.reset(q);
    const physics::CellEdge e = *world.options().cell.edge("block_px");
    // A prediction a few pixels off, as from the controller's wrong camera model.
    edge_from = *camera.projectToPixel(e.from) + Vec2(4, -6);
    edge_to = *camera.projectToPixel(e.to) + Vec2(5, -7);
  }
  vision::ImageView view() const { return {frame.width, frame.height, frame.rgb.data()}; }
};

Cell* cell(benchmark::State& state) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) {
    state.SkipWithError(("offscreen rendering unavailable: " + why).c_str());
    return nullptr;
  }
  static Cell c;
  return &c;
}

void extract(Cell& c) {
  const vision::MarkerResult m = vision::extractMarker(c.view());
  vision::EdgeOptions eo;
  eo.exclude.push_back({m.centroid, 14});
  benchmark::DoNotOptimize(vision::extractEdge(c.view(), c.edge_from, c.edge_to, eo));
}

void BM_Render640x480(benchmark::State& state) {
  Cell* c = cell(state);
  if (!c) return;
  for (auto _ : state) {
    c->world.render(c->frame);
    benchmark::DoNotOptimize(c->frame.rgb.data());
  }
}
BENCHMARK(BM_Render640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExtractMarker(benchmark::State& state) {
  Cell* c = cell(state);
  if (!c) return;
  c->world.render(c->frame);
  for (auto _ : state) benchmark::DoNotOptimize(vision::extractMarker(c->view()));
}
BENCHMARK(BM_ExtractMarker)->Unit(benchmark::kMillisecond);

void BM_ExtractMarkerNearPrediction(benchmark::State& state) {
  Cell* c = cell(state);
  if (!c) return;
  c->world.render(c->frame);
  vision::MarkerOptions o;
  o.predicted = vision::extractMarker(c->view()).centroid;
  o.search_radius_px = 40;
  for (auto _ : state) benchmark::DoNotOptimize(vision::extractMarker(c->view(), o));
}
BENCHMARK(BM_ExtractMarkerNearPrediction)->Unit(benchmark::kMillisecond);

void BM_ExtractEdge(benchmark::State& state) {
  Cell* c = cell(state);
  if (!c) return;
  c->world.render(c->frame);
  for (auto _ : state)
    benchmark::DoNotOptimize(vision::extractEdge(c->view(), c->edge_from, c->edge_to));
}
BENCHMARK(BM_ExtractEdge)->Unit(benchmark::kMillisecond);

void BM_RenderAndExtract(benchmark::State& state) {
  Cell* c = cell(state);
  if (!c) return;
  for (auto _ : state) {
    c->world.render(c->frame);
    extract(*c);
  }
}
BENCHMARK(BM_RenderAndExtract)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
