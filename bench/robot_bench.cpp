// The arm's side of a visual servo step (DESIGN §4): the Jacobian of the distinguished
// point P̂ and one damped least-squares solve q̇ = Jᵀ(JJᵀ + λ²I)⁻¹ẋ. Baselines in the same
// run: KDL's own ChainJntToJacSolver on the same PUMA 560 chain (Jacobian of the flange
// origin only, no forward kinematics), KDL forward kinematics plus that Jacobian (the work
// viscon does), and KDL's ChainIkSolverVel_wdls (constant damping, Jacobian included).
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <random>
#include <vector>

#include "viscon/robot/damped_least_squares.h"
#include "viscon/robot/puma560.h"

namespace {

using namespace viscon;

constexpr int kConfigs = 1024;

struct Fixture {
  DhChain puma = puma560::model();
  Vec3 point{0.0, 0.01, 0.08};  // P̂ in the flange frame
  std::vector<JointVector> q;
  std::vector<Mat6> jacobians;
  std::vector<Mat36> position_jacobians;
  Vec6 xdot;
  KDL::Chain kdl_chain;
  Fixture() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    KinematicsWorkspace ws(puma);
    for (int n = 0; n < kConfigs; ++n) {
      JointVector v;
      for (int i = 0; i < kArmJoints; ++i) v[i] = u(rng);
      q.push_back(v);
      jacobians.push_back(puma.pointJacobian(v, point, ws));
      position_jacobians.push_back(jacobians.back().topRows<3>());
    }
    xdot << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;
    // The same DH table, built directly in KDL for the baselines.
    for (const DhLink& l : puma560::dhTable())
      kdl_chain.addSegment(
          KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(l.a, l.alpha, l.d, 0.0)));
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_VisconPointJacobian(benchmark::State& state) {
  const Fixture& f = fixture();
  KinematicsWorkspace ws(f.puma);
  size_t n = 0;
  for (auto _ : state) {
    const Mat6 j = f.puma.pointJacobian(f.q[n], f.point, ws);
    benchmark::DoNotOptimize(j);
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_VisconPointJacobian);

void BM_VisconDlsSolve6(benchmark::State& state) {
  const Fixture& f = fixture();
  const DampedLeastSquares dls;
  size_t n = 0;
  for (auto _ : state) {
    const DlsResult r = dls.solve(f.jacobians[n], f.xdot);
    benchmark::DoNotOptimize(r);
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_VisconDlsSolve6);

void BM_VisconDlsSolve3(benchmark::State& state) {
  const Fixture& f = fixture();
  const DampedLeastSquares dls;
  const Vec3 pdot = f.xdot.head<3>();
  size_t n = 0;
  for (auto _ : state) {
    const DlsResult r = dls.solve(f.position_jacobians[n], pdot);
    benchmark::DoNotOptimize(r);
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_VisconDlsSolve3);

// Baseline: KDL's Jacobian of the flange origin.
void BM_KdlJntToJac(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainJntToJacSolver solver(f.kdl_chain);
  KDL::JntArray q(kArmJoints);
  KDL::Jacobian jac(kArmJoints);
  size_t n = 0;
  for (auto _ : state) {
    q.data = f.q[n];
    solver.JntToJac(q, jac);
    benchmark::DoNotOptimize(jac.data.data());
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_KdlJntToJac);

// Baseline: KDL forward kinematics + Jacobian + change of reference point to P̂.
void BM_KdlFkJacRefPoint(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainFkSolverPos_recursive fk(f.kdl_chain);
  KDL::ChainJntToJacSolver solver(f.kdl_chain);
  KDL::JntArray q(kArmJoints);
  KDL::Jacobian jac(kArmJoints);
  KDL::Frame tip;
  const KDL::Vector p(f.point.x(), f.point.y(), f.point.z());
  size_t n = 0;
  for (auto _ : state) {
    q.data = f.q[n];
    fk.JntToCart(q, tip);
    solver.JntToJac(q, jac);
    jac.changeRefPoint(tip.M * p);
    benchmark::DoNotOptimize(jac.data.data());
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_KdlFkJacRefPoint);

// Reference: KDL's weighted damped least squares (constant λ, computes its own Jacobian).
void BM_KdlWdlsCartToJnt(benchmark::State& state) {
  const Fixture& f = fixture();
  KDL::ChainIkSolverVel_wdls solver(f.kdl_chain);
  solver.setLambda(0.05);
  KDL::JntArray q(kArmJoints), qdot(kArmJoints);
  const KDL::Twist twist(KDL::Vector(f.xdot[0], f.xdot[1], f.xdot[2]),
                         KDL::Vector(f.xdot[3], f.xdot[4], f.xdot[5]));
  size_t n = 0;
  for (auto _ : state) {
    q.data = f.q[n];
    solver.CartToJnt(q, twist, qdot);
    benchmark::DoNotOptimize(qdot.data.data());
    n = (n + 1) % kConfigs;
  }
}
BENCHMARK(BM_KdlWdlsCartToJnt);

}  // namespace

BENCHMARK_MAIN();
