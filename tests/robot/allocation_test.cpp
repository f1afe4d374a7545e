// The servo loop's kinematics (forward kinematics, the Jacobian of P̂, one DLS solve) on a
// built workspace must not touch the heap. This executable replaces the global allocation
// functions to count calls while a flag is raised.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "viscon/robot/damped_least_squares.h"
#include "viscon/robot/manipulability.h"
#include "viscon/robot/puma560.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
int* volatile g_escape = nullptr;  // keeps the probe allocation from being elided

void* countedAlloc(std::size_t size, std::size_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (size == 0) size = 1;
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (size + align - 1) / align * align)
                : std::malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size, 0); }
void* operator new[](std::size_t size) { return countedAlloc(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) {
  return countedAlloc(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return countedAlloc(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace viscon {
namespace {

TEST(RobotAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  g_escape = new int(3);
  g_counting = false;
  delete g_escape;
  EXPECT_EQ(g_allocations.load(), 1);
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
  loop();  // warm-up
  g_allocations = 0;
  g_counting = true;
  for (int n = 0; n < 20; ++n) loop();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations in the hot path";
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace viscon
