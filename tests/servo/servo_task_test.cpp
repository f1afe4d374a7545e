// Servo tasks in the kinematic world: the example tasks track within 1.5 px with a wrong
// model while the uncorrected motion drifts; bad tasks give statuses or named errors, never
// a NaN joint command.
#include "viscon/servo/servo_task.h"

#include <gtest/gtest.h>

#include <numbers>

#include "viscon/common/error.h"

namespace viscon {
namespace {

std::string example(const std::string& name) {
  return std::string(VISCON_EXAMPLES_DIR) + "/" + name;
}

ServoReport kinematic(const ServoTask& t) {
  ServoRunOptions o;
  o.world = ServoWorld::kKinematic;
  return runServoTask(t, o);
}

TEST(ServoTask, TypeOneTracksWithinOnePixelAndAHalfOverFiveModels) {
  ServoTask t = readServoTask(example("servo_type1.yaml"));
  double worst = 0, worst_drift = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    t.model_seed = seed;
    const ServoReport r = kinematic(t);
    std::printf("type1 seed %d: max %.3f RMS %.3f px; drift max %.3f px\n", int(seed),
                r.image_px.max, r.image_px.rms, r.drift_px->max);
    EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
    EXPECT_GT(r.travel, 0.15);
    EXPECT_GT(r.model_error_mm, 5.0);
    worst = std::max(worst, r.image_px.max);
    worst_drift = std::max(worst_drift, r.drift_px->max);
  }
  EXPECT_LT(worst, 1.5);
  EXPECT_GT(worst_drift, 2.0 * worst);
}

TEST(ServoTask, TypeTwoHoldsTheImageWhileTheModelDrifts) {
  ServoTask t = readServoTask(example("servo_type2.yaml"));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    t.model_seed = seed;
    for (double speed : {0.05, -0.05}) {
      t.speed = speed;
      const ServoReport r = kinematic(t);
      EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
      EXPECT_LT(r.image_px.max, 1.5);
      EXPECT_GT(r.drift_px->max, 2.0 * r.image_px.max) << "seed " << seed << " speed " << speed;
    }
  }
}

TEST(ServoTask, GuardedStopLocalisesTheCrossingInsideTheBand) {
  const ServoReport r = kinematic(readServoTask(example("servo_guarded_stop.yaml")));
  EXPECT_EQ(r.outcome, ServoOutcome::kSuccess) << r.message;
  EXPECT_LT(r.stop_error_mm, 1.1);
}

TEST(ServoTask, VisionForceConvergesFromFiftyStarts) {
  const ServoTask t = readServoTask(example("servo_vision_force.yaml"));
  ASSERT_EQ(t.starts, 50);
  const ServoReport r = kinematic(t);
  EXPECT_EQ(r.converged, 50) << r.message;
  EXPECT_GE(r.away, 10);
  EXPECT_LT(r.worst_miss_mm, 1.5);
}

// --- Bad input: statuses or named errors, never a NaN joint command. ---

TEST(ServoTask, UnreachableStartIsAStatus) {
  ServoTask t = readServoTask(example("servo_type1.yaml"));
  t.start.on_surface = false;
  t.start.point = Vec3(2.0, 0.0, 0.0);  // beyond the arm's ~0.9 m reach
  const ServoReport r = kinematic(t);
  EXPECT_EQ(r.outcome, ServoOutcome::kUnreachable);
  EXPECT_NE(r.message.find("out of the arm's reach"), std::string::npos) << r.message;
}

TEST(ServoTask, SingularStartIsDampedNotNaN) {
  // The stretched arm (elbow and wrist singular: qs), watched by a camera that sees it.
  ServoTask t = readServoTask(example("servo_type2.yaml"));
  t.start.on_surface = false;
  JointVector qs;
  qs << 0, 0, -std::numbers::pi / 2, 0, 0, 0;
  t.start.joints = qs;
  t.camera = Camera::lookAt(Vec3(1.5, -0.9, 0.5), Vec3(0.9, -0.15, 0.0), Vec3::UnitZ(), 0.008,
                            Sensor::fromSize(0.0064, 0.0048, 640, 480));
  t.feature = "block_px";
  t.duration = 1.0;
  const ServoReport r = kinematic(t);
  EXPECT_GT(r.max_damping, 0.0);
  EXPECT_TRUE(std::isfinite(r.image_px.max));
  EXPECT_TRUE(std::isfinite(r.travel));
}

TEST(ServoTask, FeatureOutOfViewOrBehindTheCameraIsNoImage) {
  ServoTask t = readServoTask(example("servo_type1.yaml"));
  t.camera = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(2.0, -1.5, 0.45), Vec3::UnitZ(), 0.008,
                            Sensor::fromSize(0.0064, 0.0048, 640, 480));
  ServoReport r = kinematic(t);
  EXPECT_EQ(r.outcome, ServoOutcome::kNoImage);
  EXPECT_NE(r.message.find("behind the camera"), std::string::npos) << r.message;
  t.camera = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.9, -0.9, 0.2), Vec3::UnitZ(), 0.008,
                            Sensor::fromSize(0.0064, 0.0048, 640, 480));
  r = kinematic(t);
  EXPECT_EQ(r.outcome, ServoOutcome::kNoImage);
  EXPECT_NE(r.message.find("out of the camera's view"), std::string::npos) << r.message;
}

TEST(ServoTask, TablePlaneThroughTheCameraCentreIsDegenerate) {
  ServoTask t = readServoTask(example("servo_vision_force.yaml"));
  t.starts = 1;
  // The camera centre on P̂'s plane (table top + marker radius), looking across the table.
  const double z = t.cell.table_top + t.marker_radius;
  t.camera = Camera::lookAt(Vec3(1.4, -0.8, z), Vec3(0.6, -0.15, z), Vec3::UnitZ(), 0.008,
                            Sensor::fromSize(0.0064, 0.0048, 640, 480));
  const ServoReport r = kinematic(t);
  EXPECT_EQ(r.outcome, ServoOutcome::kDegenerate) << r.message;
}

TEST(ServoTaskReader, MalformedTasksNameTheKey) {
  const std::string head = "version: 1\nlaw: type1\nstart: {on_surface: {tau: 0.2}}\n";
  auto message = [](const std::string& yaml) {
    try {
      parseServoTask(yaml, "task.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message(head + "servo: {rate: fast}\n").find("task.yaml: servo.rate: expected a number"),
      std::string::npos);
  EXPECT_NE(message(head + "colour: red\n").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(message("version: 1\nlaw: type3\n").find("law: unknown law 'type3'"),
            std::string::npos);
  EXPECT_NE(message("law: type1\n").find("version: missing"), std::string::npos);
  EXPECT_NE(message("version: 1\nlaw: type1\n").find("start: missing"), std::string::npos);
  EXPECT_NE(message(head + "feature: roof\n").find("feature: unknown edge 'roof'"),
            std::string::npos);
  EXPECT_NE(message(head + "camera: {center: [1, 2]}\n").find("camera.look_at: missing"),
            std::string::npos);
  EXPECT_NE(message(head + "camera: {center: [1, 2], look_at: [0, 0, 0], focal_length: 0.008, "
                           "sensor: [0.0064, 0.0048], pixels: [640, 480]}\n")
                .find("camera.center: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(message(head + "servo: {camera_rate: 2000}\n").find("servo.camera_rate"),
            std::string::npos);
  EXPECT_NE(message(head + "motion: {travel: -1}\n").find("motion.travel: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(message("version: 1\nlaw: [\n").find("task.yaml:"), std::string::npos);
  EXPECT_NE(message(head + "cell: {hole_size: 0.5}\n").find("cell"), std::string::npos);
  EXPECT_THROW(readServoTask("/nonexistent/task.yaml"), InputError);
}

TEST(ServoTaskReader, ExamplesAreValid) {
  for (const char* name : {"servo_type1.yaml", "servo_type2.yaml", "servo_guarded_stop.yaml",
                           "servo_vision_force.yaml"})
    EXPECT_NO_THROW(readServoTask(example(name))) << name;
}

}  // namespace
}  // namespace viscon
