// The servo loop's kinematics (forward kinematics, the Jacobian of P̂, one DLS solve) on a
// built workspace must not touch the heap. It links tests/common/counting_allocator.cpp,
// which counts calls of the global operator new.
#include <gtest/gtest.h>

#include "common/counting_allocator.h"

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "viscon/robot/damped_least_squares.h"
#include "viscon/robot/manipulability.h"
#include "viscon/robot/puma560.h"

namespace viscon {
namespace {

TEST(RobotAllocation, CounterSeesAllocations) {
  int* volatile escape = nullptr;  // keeps the probe allocation from being elided
  viscon::testing::startCountingAllocations();
  escape = new int(3);
  EXPECT_EQ(viscon::testing::stopCountingAllocations(), 1);
  delete escape;
}

TEST(RobotAllocation, HotPathIsAllocationFree) {
  const DhChain puma = puma560::model(Pose::translation(Vec3(0, 0, 0.05)));
  KinematicsWorkspace ws(puma);
  const DampedLeastSquares dls;
  const Vec3 point(0.0, 0.01, 0.03);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<JointVector> qs(64);
  for (JointVector& q : qs)
    for (int i = 0; i < kArmJoints; ++i) q[i] = u(rng);
  qs[0] = puma560::qz();  // singular: the damped branch too
  qs[1] = puma560::qs();
  Vec6 x;
  x << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;

  double sink = 0.0;
  auto loop = [&] {
    for (const JointVector& q : qs) {
      const Pose t = puma.toolPose(q, ws);
      const PointKinematics k = puma.pointKinematics(q, point, ws);
      const Mat6 j = puma.pointJacobian(q, point, ws);
      const Mat36 jp = puma.positionJacobian(q, point, ws);
      const DlsResult r6 = dls.solve(j, x);
      const DlsResult r3 = dls.solve(jp, x.head<3>());
      puma.limits().contains(q);
      sink += t.position.x() + k.point.y() + r6.qdot.sum() + r3.qdot.sum() + r6.damping +
              manipulability(k.jacobian).yoshikawa + puma.pointPosition(q, point, ws).z();
    }
  };
  const long allocations = viscon::testing::countAllocations([&] {
    for (int n = 0; n < 20; ++n) loop();
  });
  EXPECT_EQ(allocations, 0) << "heap allocations in the hot path";
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace viscon
