// End to end in MuJoCo: the PUMA 560 simulated with contact, the camera rendered offscreen at
// 640×480, P̂'s marker and the block edge extracted from the frames by the vision pipeline,
// and a controller whose arm and camera models are wrong (2 % links, 1° offsets, 1 cm / 1°
// camera). One test per law; skipped without offscreen rendering.
#include <gtest/gtest.h>

#include "viscon/physics/offscreen_renderer.h"
#include "viscon/servo/servo_task.h"

namespace viscon {
namespace {

std::string example(const std::string& name) {
  return std::string(VISCON_EXAMPLES_DIR) + "/" + name;
}

ServoReport physicsRun(const ServoTask& t) {
  std::string why;
  if (!physics::offscreenAvailable(&why)) return ServoReport{};
  ServoRunOptions o;
  o.world = ServoWorld::kPhysics;
  const ServoReport r = runServoTask(t, o);
  std::fputs(r.summary().c_str(), stdout);
  return r;
}

#define REQUIRE_OFFSCREEN()                                                         \
  do {                                                                              \
    std::string why;                                                                \
    if (!physics::offscreenAvailable(&why))                                         \
      GTEST_SKIP() << "offscreen rendering unavailable (" << why << "): no frames"; \
  } while (false)

TEST(PhysicsServo, TypeOneTracksTheRenderedEdge) {
  REQUIRE_OFFSCREEN();
  const ServoReport r = physicsRun(readServoTask(example("servo_type1.yaml")));
  EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
  EXPECT_LT(r.image_px.max, 1.5);
  EXPECT_GT(r.travel, 0.15);
  ASSERT_TRUE(r.drift_px.has_value());
  EXPECT_GT(r.drift_px->max, 3.0 * r.image_px.max);
  EXPECT_LT(r.extraction_max_px, 0.5);
  EXPECT_LT(r.edge_error_px, 0.3);
}

TEST(PhysicsServo, TypeTwoHoldsTheImageOnTheGeneratingLine) {
  REQUIRE_OFFSCREEN();
  const ServoReport r = physicsRun(readServoTask(example("servo_type2.yaml")));
  EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
  EXPECT_LT(r.image_px.max, 1.5);
  ASSERT_TRUE(r.drift_px.has_value());
  EXPECT_GT(r.drift_px->max, 3.0 * r.image_px.max);
}

TEST(PhysicsServo, GuardedStopFromRenderedFrames) {
  REQUIRE_OFFSCREEN();
  const ServoReport r = physicsRun(readServoTask(example("servo_guarded_stop.yaml")));
  EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
  // Inside the 1 px sensing band at the crossing (~1.1 mm).
  EXPECT_LT(r.stop_error_mm, 1.1);
}

TEST(PhysicsServo, VisionForceConvergesOnTheTable) {
  REQUIRE_OFFSCREEN();
  ServoTask t = readServoTask(example("servo_vision_force.yaml"));
  t.starts = 12;
  const ServoReport r = physicsRun(t);
  EXPECT_EQ(r.converged, 12) << r.message;
  EXPECT_GE(r.away, 3);
  EXPECT_LT(r.worst_miss_mm, 1.5);
  EXPECT_NEAR(r.final_force, t.desired_force, 0.5 * t.desired_force);
}

}  // namespace
}  // namespace viscon
