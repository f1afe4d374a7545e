// Projection (eq. 1) plus the J_v^{-1} Cartesian correction (eq. 3, Fig. 2) for one point:
// the inner step of every visual servo loop. Baseline in the same run: the same correction
// computed the generic way, by building the 2x3 Jacobian and solving its parallel 2x2 block
// with an LU factorisation instead of using the closed form J_v^{-1} = (1/X'_K) I.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "viscon/camera/camera.h"

namespace {

using namespace viscon;

struct Fixture {
  Camera camera = Camera::lookAt(Vec3(0.8, -1.2, 1.0), Vec3(0.1, 0.0, 0.2), Vec3::UnitZ(),
                                 0.008, Sensor::fromSize(0.0064, 0.0048, 640, 480));
  std::vector<Vec3> points;
  std::vector<Vec2> desired;  // desired image positions, metres on the image plane
  Fixture() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int n = 0; n < 1024; ++n) {
      points.emplace_back(0.1 + u(rng), u(rng), 0.2 + u(rng));
      const ImageCoords im = camera.projectOrThrow(points.back());
      desired.emplace_back(im.xi + 1e-5, im.xj - 1e-5);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_ProjectAndCorrect(benchmark::State& state) {
  const Fixture& f = fixture();
  size_t n = 0;
  for (auto _ : state) {
    const Vec3& X = f.points[n];
    const Projection p = f.camera.project(X);
    const Vec2 error = f.desired[n] - Vec2(p.image.xi, p.image.xj);
    const Vec3 v = f.camera.correction(p.image, error, 0.5);
    benchmark::DoNotOptimize(v);
    n = (n + 1) & 1023;
  }
}
BENCHMARK(BM_ProjectAndCorrect);

// Baseline: the same correction through a generic linear solve.
void BM_ProjectAndCorrectGenericSolve(benchmark::State& state) {
  const Fixture& f = fixture();
  size_t n = 0;
  for (auto _ : state) {
    const Vec3& X = f.points[n];
    const Projection p = f.camera.project(X);
    const Vec2 error = f.desired[n] - Vec2(p.image.xi, p.image.xj);
    const Mat23 jac = f.camera.imageJacobianLocal(p.image);
    const Vec2 d = jac.leftCols<2>().partialPivLu().solve(error);
    const Vec3 v = 0.5 * (d.x() * f.camera.axisI() + d.y() * f.camera.axisJ());
    benchmark::DoNotOptimize(v);
    n = (n + 1) & 1023;
  }
}
BENCHMARK(BM_ProjectAndCorrectGenericSolve);

void BM_ProjectOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  size_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.camera.project(f.points[n]));
    n = (n + 1) & 1023;
  }
}
BENCHMARK(BM_ProjectOnly);

}  // namespace

BENCHMARK_MAIN();
