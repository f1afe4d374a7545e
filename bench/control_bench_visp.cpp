// ViSP's vpServo for the task of BM_CorrectionStep: one point feature, eye-to-hand
// (EYETOHAND_L_cVe_eJe), current interaction matrix, 6-joint eJe; per call the feature is
// updated (buildFrom), the arm Jacobian set (set_eJe) and computeControlLaw run, i.e.
// q̇ = λ (L cVe eJe)⁺ (s − s*). ViSP's headers build only as C++17, so this file is its own
// translation unit. The arm Jacobians are given (ViSP has no PUMA kinematics here), so
// compare it with BM_CorrectionAfterKinematics as well as with the full step.
#include <benchmark/benchmark.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include <random>
#include <vector>

namespace {

constexpr int kConfigs = 256;

void BM_VispServoEyeToHand(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1), j(-1.0, 1.0);
  std::vector<vpMatrix> eJe;
  std::vector<double> xs, ys;
  for (int n = 0; n < kConfigs; ++n) {
    vpMatrix J(6, 6);
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned c = 0; c < 6; ++c) J[r][c] = j(rng);
    eJe.push_back(J);
    xs.push_back(u(rng));
    ys.push_back(u(rng));
  }
  vpFeaturePoint s, s_star;
  s_star.buildFrom(0.0, 0.0, 1.0);
  s.buildFrom(xs[0], ys[0], 1.0);
  vpServo task;
  task.setServo(vpServo::EYETOHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(10.0);
  task.set_cVe(vpVelocityTwistMatrix(vpHomogeneousMatrix(0.05, -0.02, 1.0, 0.1, 0.2, 0.0)));
  task.set_eJe(eJe[0]);
  task.addFeature(s, s_star);
  std::size_t i = 0;
  for (auto _ : state) {
    s.buildFrom(xs[i], ys[i], 1.0);
    task.set_eJe(eJe[i]);
    vpColVector qdot = task.computeControlLaw();
    benchmark::DoNotOptimize(qdot.data);
    i = (i + 1) % kConfigs;
  }
}
BENCHMARK(BM_VispServoEyeToHand);

}  // namespace
