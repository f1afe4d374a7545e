// One full visual correction step (paper Fig. 2, DESIGN §4) on the PUMA 560: project the
// model's P̂, image error, J_v⁻¹, J_m(q), 3×6 DLS. Its parts are timed separately (the
// KDL kinematics, the DLS solve) and ViSP's vpServo (point feature, eye-to-hand,
// computeControlLaw, in control_bench_visp.cpp) runs in the same binary for comparison.
// BM_CorrectionStepLatency times each call on its own and reports the median and p99 (ns)
// as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "viscon/control/correction_step.h"
#include "viscon/control/perturbed_model.h"
#include "viscon/robot/puma560.h"

namespace {

using namespace viscon;

constexpr int kConfigs = 256;

struct Fixture {
  Camera camera = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(),
                                 0.008, Sensor::fromSize(0.0064, 0.0048, 640, 480));
  PerturbedModel model = perturbedModel(puma560::model(), camera, {}, 1);
  CorrectionStep step{model.arm, model.camera, Vec3(0, 0, 0.1)};
  KinematicsWorkspace ws{step.model()};
  std::vector<JointVector> q;
  std::vector<Vec2> measured;
  Vec2 desired{320, 240};
  Fixture() {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2), px(-50, 50);
    JointVector q0;
    q0 << 0, 0.785398, -3.14159, 0, 0.785398, 0;
    for (int n = 0; n < kConfigs; ++n) {
      JointVector v = q0;
      for (int i = 0; i < kArmJoints; ++i) v[i] += u(rng);
      q.push_back(v);
      measured.emplace_back(320 + px(rng), 240 + px(rng));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_CorrectionStep(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const CorrectionResult r =
        f.step.computeFromPixels(f.q[i], f.measured[i], f.desired, Vec3(0.02, 0, 0), f.ws);
    benchmark::DoNotOptimize(r.qdot.data());
    i = (i + 1) % kConfigs;
  }
}
BENCHMARK(BM_CorrectionStep);

// Per-call latency: median and p99 of individually timed steps.
void BM_CorrectionStepLatency(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const CorrectionResult r =
        f.step.computeFromPixels(f.q[i], f.measured[i], f.desired, Vec3(0.02, 0, 0), f.ws);
    benchmark::DoNotOptimize(r.qdot.data());
    const auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    i = (i + 1) % kConfigs;
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    state.counters["median_ns"] = ns[ns.size() / 2];
    state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
    state.counters["max_ns"] = ns.back();
  }
}
BENCHMARK(BM_CorrectionStepLatency)->Iterations(200000);

// The parts: model kinematics (KDL forward kinematics + Jacobian of P̂) ...
void BM_ModelKinematics(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const PointEstimate e = f.step.estimate(f.q[i], f.ws);
    benchmark::DoNotOptimize(e.jacobian.data());
    i = (i + 1) % kConfigs;
  }
}
BENCHMARK(BM_ModelKinematics);

// ... and everything after it (image error, J_v⁻¹, DLS) for a given estimate.
void BM_CorrectionAfterKinematics(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<PointEstimate> est;
  for (const JointVector& q : f.q) est.push_back(f.step.estimate(q, f.ws));
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec2 e = f.step.camera().fromPixel(f.desired) - f.step.camera().fromPixel(f.measured[i]);
    const CorrectionResult r = f.step.correct(est[i], e, Vec3(0.02, 0, 0));
    benchmark::DoNotOptimize(r.qdot.data());
    i = (i + 1) % kConfigs;
  }
}
BENCHMARK(BM_CorrectionAfterKinematics);

}  // namespace

BENCHMARK_MAIN();
