// End to end in MuJoCo: the PUMA 560 simulated with contact, the camera rendered offscreen at
// 640×480, P̂'s marker and the block edge extracted from the frames by the vision pipeline,
// and a controller whose arm and camera models are wrong (2 % links, 1° offsets, 1 cm / 1°
// camera). One test per law; skipped without offscreen rendering.
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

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

// The force at the end of a converged vision + force run, from the force balance of the
// law's damper along the table's normal n (VisionForceLaw: v_n = k_f (f_d − f)) and of the
// joint servo's damper (PumaWorldOptions: τ = kp (q_ref − q) + kv (q̇_cmd − q̇)).
// 1. In steady contact the servo target stops moving along n, so the normal command cancels
//    what the tangential command v_t leaks into n through the controller's wrong arm model:
//    k_f (f_d − f) = ε |v_t|, so |f − f_d| ≤ ε |v_t| / k_f. Once the image error is below
//    converged_px = 0.3 px the correction k J_v⁻¹ e is at most 10/s · 0.3 px · 1e-5 m/px ·
//    1.1 m / 0.008 m = 4.1 mm/s, lifted into the table along the viewing ray (÷ sin 36°, the
//    camera 0.6 m above the table at ~1 m) 7.0 mm/s; the nominal, faded to 0.3 / 5 of
//    30 mm/s, adds 1.8 mm/s: |v_t| ≤ 8.8 mm/s. The model's 2 % link and 1° joint errors turn
//    a commanded velocity by at most ε = 0.05 (about 3°): 0.05 · 8.8e-3 / 0.005 = 0.09 N.
// 2. The feed-forward kv q̇_cmd pushes the tip directly with about kv / ℓ² · |v| (ℓ ≈ 0.5 m
//    the lever: 120 N s/m) and the loop of 1. does not cancel it on the last ticks: the
//    run ends when the law is done and stops commanding, within one loop time constant
//    1 / (k_f K) = 25 ms (K ≈ kp / ℓ² = 8000 N/m) of the last correction. The final image
//    error of these runs is ≤ 0.12 px, a correction ≤ 2.8 mm/s (as in 1.), pushing ≤ 0.34 N
//    along it; the arm's mobility couples at most half of a tangential push into n (an
//    assumption of this bound, not derived here): ≤ 0.17 N.
// Allowed: 0.09 + 0.17 ≈ 0.25 N (12.5 % of f_d = 2 N; it was 50 %).
constexpr double kForceBalanceTolerance = 0.25;

TEST(PhysicsServo, VisionForceConvergesOnTheTable) {
  REQUIRE_OFFSCREEN();
  ServoTask t = readServoTask(example("servo_vision_force.yaml"));
  t.starts = 12;
  const ServoReport r = physicsRun(t);
  EXPECT_EQ(r.converged, 12) << r.message;
  EXPECT_GE(r.away, 3);
  EXPECT_LT(r.worst_miss_mm, 1.5);
  EXPECT_NEAR(r.final_force, t.desired_force, kForceBalanceTolerance);
  EXPECT_LE(r.image_px.final, 0.12);  // what the bound's second term assumes
}

// The same balance at the end of single starts from other seeds, at another desired force
// (the bound above depends on k_f, kv and |v_t| only, so it holds for f_d = 3 N too), and
// the final image distance the bound's second term assumes.
TEST(PhysicsServo, VisionForceEndsAtTheDampersForceBalance) {
  REQUIRE_OFFSCREEN();
  ServoTask t = readServoTask(example("servo_vision_force.yaml"));
  t.starts = 1;
  for (const auto& [seed, force] : {std::pair{2, 2.0}, std::pair{3, 3.0}, std::pair{4, 3.0}}) {
    t.start_seed = static_cast<std::uint64_t>(seed);
    t.desired_force = force;
    const ServoReport r = physicsRun(t);
    ASSERT_EQ(r.converged, 1) << "seed " << seed << ": " << r.message;
    EXPECT_NEAR(r.final_force, force, kForceBalanceTolerance) << "seed " << seed;
    EXPECT_LE(r.image_px.final, 0.12) << "seed " << seed;
  }
}

}  // namespace
}  // namespace viscon
