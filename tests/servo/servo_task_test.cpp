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

// What each example file says (read from the files by hand), against what the reader made of
// it; and the camera built from center / look_at / up: look_at projects onto the principal
// point, a point above it (+z, the "up" given) onto a smaller row, and d_f is the file's.
TEST(ServoTaskReader, ExamplesReadAsWritten) {
  struct Expected {
    const char* file;
    ServoLawKind law;
    double tau, standoff, duration, gain;
    std::uint64_t model_seed;
  };
  const Expected examples[] = {
      {"servo_type1.yaml", ServoLawKind::kTypeOne, 0.1, 0.25, 6, 10, 5},
      {"servo_type2.yaml", ServoLawKind::kTypeTwo, 0.5, 0.2, 4, 10, 2},
      {"servo_guarded_stop.yaml", ServoLawKind::kGuardedStop, 0.5, 0.25, 3, 10, 3},
      {"servo_vision_force.yaml", ServoLawKind::kVisionForce, 0.5, 0.25, 4, 10, 1}};
  for (const Expected& e : examples) {
    const ServoTask t = readServoTask(example(e.file));
    SCOPED_TRACE(e.file);
    EXPECT_NO_THROW(t.validate());
    EXPECT_EQ(t.name + ".yaml", e.file);
    EXPECT_EQ(t.law, e.law);
    EXPECT_DOUBLE_EQ(t.duration, e.duration);
    EXPECT_DOUBLE_EQ(t.gain, e.gain);
    EXPECT_DOUBLE_EQ(t.servo_rate, 1000);
    EXPECT_DOUBLE_EQ(t.camera_rate, 30);
    EXPECT_EQ(t.latency_frames, 1);
    EXPECT_EQ(t.model_seed, e.model_seed);
    if (e.law != ServoLawKind::kVisionForce) {
      EXPECT_TRUE(t.start.on_surface);
      EXPECT_DOUBLE_EQ(t.start.tau, e.tau);
      EXPECT_DOUBLE_EQ(t.start.standoff, e.standoff);
      EXPECT_EQ(t.feature, "block_px");
    }
    const Camera& cam = t.camera;
    EXPECT_LT((cam.centre() - Vec3(1.3, -0.7, 0.45)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(cam.focalLength(), 0.008);
    EXPECT_EQ(cam.sensor().pixels_u, 640);
    EXPECT_EQ(cam.sensor().pixels_v, 480);
    EXPECT_NEAR(cam.sensor().pixel_width, 0.0064 / 640, 1e-15);
    const auto look = cam.projectToPixel(Vec3(0.65, -0.15, -0.05));
    ASSERT_TRUE(look.has_value());
    EXPECT_LT((*look - Vec2(cam.sensor().cx, cam.sensor().cy)).norm(), 1e-6);
    const auto above = cam.projectToPixel(Vec3(0.65, -0.15, 0.05));
    ASSERT_TRUE(above.has_value());
    EXPECT_LT(above->y(), look->y() - 10);
    EXPECT_NEAR(above->x(), look->x(), 0.5 * std::abs(above->y() - look->y()));
  }
  const ServoTask type1 = readServoTask(example("servo_type1.yaml"));
  EXPECT_DOUBLE_EQ(type1.speed, 0.05);
  EXPECT_DOUBLE_EQ(type1.tau_end, 0.9);
  EXPECT_DOUBLE_EQ(type1.marker_radius, 0.008);
  const ServoTask stop = readServoTask(example("servo_guarded_stop.yaml"));
  EXPECT_LT((stop.velocity - Vec3(0, 0, -0.04)).norm(), 1e-15);
  EXPECT_LT((stop.start.shift - Vec3(0, 0, 0.03)).norm(), 1e-15);
  const ServoTask vf = readServoTask(example("servo_vision_force.yaml"));
  EXPECT_EQ(vf.starts, 50);
  EXPECT_DOUBLE_EQ(vf.start_radius_min, 0.03);
  EXPECT_DOUBLE_EQ(vf.start_radius_max, 0.12);
  EXPECT_DOUBLE_EQ(vf.desired_force, 2.0);
  EXPECT_DOUBLE_EQ(vf.tolerance, 0.0015);
}

// Every key of the servo and motion sections reaches its field: a task that changes one
// value reads back with that value and every other one as before.
TEST(ServoTaskReader, EachKeyReachesItsField) {
  const std::string head = "version: 1\nlaw: type1\nstart: {on_surface: {tau: 0.2}}\n";
  const ServoTask base = parseServoTask(head, "base.yaml");
  struct Key {
    const char* yaml;
    double ServoTask::*field;
    double value;
  };
  const Key keys[] = {{"servo: {rate: 500}", &ServoTask::servo_rate, 500},
                      {"servo: {camera_rate: 25}", &ServoTask::camera_rate, 25},
                      {"servo: {gain: 7.5}", &ServoTask::gain, 7.5},
                      {"servo: {duration: 2.5}", &ServoTask::duration, 2.5},
                      {"motion: {speed: 0.02}", &ServoTask::speed, 0.02},
                      {"motion: {tau_end: 0.7}", &ServoTask::tau_end, 0.7}};
  for (const Key& k : keys) {
    const ServoTask t = parseServoTask(head + k.yaml + "\n", "task.yaml");
    EXPECT_DOUBLE_EQ(t.*k.field, k.value) << k.yaml;
    for (const Key& other : keys)
      if (other.field != k.field) EXPECT_DOUBLE_EQ(t.*other.field, base.*other.field) << k.yaml;
  }
  EXPECT_DOUBLE_EQ(base.start.tau, 0.2);
}

}  // namespace
}  // namespace viscon
