// The servo loop must not touch the heap: one correction step, and the Type II and
// vision + force laws, after warm-up. It links tests/common/counting_allocator.cpp,
// which counts calls of the global operator new.
#include <gtest/gtest.h>

#include "common/counting_allocator.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "control/servo_scene.h"
#include "viscon/control/type_one_law.h"
#include "viscon/control/type_two_law.h"
#include "viscon/control/vision_force_law.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {
namespace {

using namespace control_test;

using viscon::testing::countAllocations;

TEST(ControlAllocation, CounterSeesAllocations) {
  int* volatile escape = nullptr;  // keeps the probe allocation from being elided
  viscon::testing::startCountingAllocations();
  escape = new int(3);
  EXPECT_EQ(viscon::testing::stopCountingAllocations(), 1);
  delete escape;
}

TEST(ControlAllocation, CorrectionStepIsAllocationFree) {
  const CorrectionStep step = controllerStep(1);
  KinematicsWorkspace ws(step.model());
  double sink = 0;
  const long n = countAllocations([&] {
    for (int k = 0; k < 200; ++k) {
      JointVector q = startJoints();
      q[0] += 1e-3 * k;
      const CorrectionResult a =
          step.computeFromPixels(q, Vec2(300 + k, 200), Vec2(320, 240), Vec3(0.01, 0, 0), ws);
      const CorrectionResult b = step.compute(puma560::qs(), Vec2(1e-4, 0), Vec2::Zero(),
                                              Vec3::Zero(), ws);  // damped branch
      sink += a.qdot.sum() + a.damping + b.qdot.sum() + b.damping;
    }
  });
  EXPECT_EQ(n, 0) << "heap allocations in the correction step";
  EXPECT_TRUE(std::isfinite(sink));
}

ServoInput inputAt(const JointVector& q, long frame) {
  ServoInput in;
  in.q = q;
  in.image.valid = true;
  in.image.pixel = Vec2(330.0 + 0.1 * frame, 250.0);
  in.image.frame = frame;
  in.image.q_at_capture = q;
  in.contact.in_contact = true;
  in.contact.normal_force = 1.5;
  return in;
}

TEST(ControlAllocation, TypeTwoAndVisionForceLawsAreAllocationFree) {
  const Vec3 p0(0.696, -0.15, -0.014);
  const Vec3 ray = rayThrough(p0), across = ray.cross(Vec3::UnitZ()).normalized();
  const Vec3 x1 = p0 + 0.25 * ray;
  const VisualSurface surface(trueCamera(), SegmentFeature(x1 - 0.1 * across, x1 + 0.1 * across));
  TypeTwoLaw two(controllerStep(1), surface, 0.5);
  VisionForceOptions opt;
  opt.nominal = Vec3(0.02, 0.01, 0);
  VisionForceLaw force(controllerStep(2), ContactPlane{Vec3::UnitZ(), -0.15}, Vec2(320, 240), opt);
  long frame = 0;
  double sink = 0;
  const long n = countAllocations([&] {
    for (int k = 0; k < 200; ++k, ++frame) {
      const ServoInput in = inputAt(startJoints(), frame);
      sink += two.command(in).qdot.sum() + force.command(in).qdot.sum();
    }
  });
  EXPECT_EQ(n, 0) << "heap allocations in the Type II / vision + force laws";
  EXPECT_TRUE(std::isfinite(sink));

  // Type I asks the surface for the nearest image-curve point once per frame; that query
  // (surfaces module) allocates. Between frames the law reuses it and does not allocate.
  TypeOneLaw one(controllerStep(1), surface, 0.5);
  const long per_frame = countAllocations([&] { one.command(inputAt(startJoints(), ++frame)); });
  const ServoInput same = inputAt(startJoints(), frame);
  const long between = countAllocations([&] { one.command(same); });
  std::printf("Type I law: %ld allocations on a new frame, %ld between frames\n", per_frame,
              between);
  EXPECT_EQ(between, 0);
}

}  // namespace
}  // namespace viscon
