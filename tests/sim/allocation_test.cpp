// A run of the model world must not touch the heap when it records no path (Monte Carlo
// runs millions of them). It links tests/common/counting_allocator.cpp, which counts calls
// of the global operator new. The scenes avoid runs through exact vertices: there the exact
// fall-back of the geometry predicates (rational arithmetic) may allocate, which is outside
// the model world.
#include <gtest/gtest.h>

#include "common/counting_allocator.h"
#include "sim/sim_scenes.h"
#include "viscon/sim/cone_policy.h"
#include "viscon/sim/model_world.h"

namespace viscon {
namespace {

using namespace sim_test;
using viscon::testing::countAllocations;

TEST(SimAllocation, RunsWithoutAPathAreAllocationFree) {
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon::rectangle(Box({2, 1}, {8, 3}))});
  const ModelWorld world(cs);
  // Falls onto the block's top and sticks there (|ψ| ≤ 0.5 < atan 0.7) or touches it;
  // flies through free space to a watched line under random switches; lands on the top,
  // slides to its corner (8, 3) and loses the contact there.
  const Goal top = goalSegments({{{2, 3}, {8, 3}}});
  const MotionTask stick(world, motionOf({0.2, -1}, 0.3, 0.7), stopOn(StopOn::kStick), top);
  const MotionTask contact(world, motionOf({0.2, -1}, 0.3), stopOn(StopOn::kContact), top);
  const MotionTask cross(world, motionOf({0.2, -1}, 0.3), stopOn(StopOn::kCrossing),
                         goalSegments({{{0.5, 5}, {9.5, 5}}}));
  Goal corner;
  corner.points = {{8, 3}};
  const MotionTask release(world, motionOf({1, -1}, 0.3), stopOn(StopOn::kRelease), corner);
  ConstantPolicy constant(0.5);
  RandomPolicy random(7, 0.5);
  std::size_t sink = 0;
  const long n = countAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      const Vec2 start(3.0 + 0.03 * k, 8.0 + 0.01 * k);
      sink += stick.run(start, constant).events + stick.run(start, random).events +
              contact.run(start, random).events + cross.run(start, random).switches;
      sink += release.run(Vec2(2.5 + 0.01 * k, 4.0), random).events;
    }
  });
  EXPECT_EQ(n, 0) << "heap allocations in MotionTask::run";
  EXPECT_EQ(stick.run({3, 8}, random).status, RunStatus::kGoal);
  EXPECT_EQ(release.run({2.5, 4.0}, random).status, RunStatus::kGoal);
  EXPECT_GT(sink, 0u);
  // The trial's cone policies, every kind of the mix drawn and run, touch no heap either.
  const long drawn = countAllocations([&] {
    for (std::uint64_t k = 0; k < 200; ++k) {
      SplitMix64 rng(k);
      ConePolicy policy(rng, Vec2(0.2, -1).normalized(), 0.3, 14.0);
      sink += stick.run(Vec2(3.0 + 0.01 * k, 8.0), policy).events +
              release.run(Vec2(2.5 + 0.005 * k, 4.0), policy).events;
    }
  });
  EXPECT_EQ(drawn, 0) << "heap allocations with ConePolicy";
  // Recording the path does allocate (the counter sees it).
  RunOptions record;
  record.record_path = true;
  EXPECT_GT(countAllocations([&] { sink += stick.run({4, 8}, constant, record).path.size(); }), 0);
}

}  // namespace
}  // namespace viscon
