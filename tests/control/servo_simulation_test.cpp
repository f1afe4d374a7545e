// The simulation harness: camera rate, latency, quantisation, noise, integration, joint
// limits and the contact force, each against a direct computation.
#include "viscon/control/servo_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/servo_scene.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace control_test;

// Commands constant joint rates and records what it was shown.
class RecordingLaw final : public ServoLaw {
 public:
  explicit RecordingLaw(const JointVector& rate = JointVector::Zero()) : rate_(rate) {}
  LawCommand command(const ServoInput& input) override {
    inputs.push_back(input);
    LawCommand c;
    c.qdot = rate_;
    return c;
  }
  std::vector<ServoInput> inputs;

 private:
  JointVector rate_;
};

TEST(ServoSimulation, FramesArriveAtCameraRateWithLatency) {
  SimulationOptions o = trackingOptions();
  o.camera_rate = 50;
  o.latency_frames = 2;
  o.duration = 0.2;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  RecordingLaw law;
  const SimulationResult r = sim.run(law, startJoints());
  EXPECT_EQ(r.status, SimulationStatus::kTimeLimit);
  ASSERT_EQ(law.inputs.size(), 200u);
  for (const ServoInput& in : law.inputs) {
    // The newest frame exposed at least 2 frames (40 ms) ago.
    const long expected = static_cast<long>(std::floor(in.time * 50 + 1e-9)) - 2;
    if (expected < 0) {
      EXPECT_FALSE(in.image.valid) << in.time;
      EXPECT_EQ(in.image.frame, -1);
    } else {
      EXPECT_EQ(in.image.frame, expected) << in.time;
      EXPECT_NEAR(in.image.capture_time, expected / 50.0, 1e-12);
      EXPECT_TRUE(in.image.valid);
    }
  }
  EXPECT_EQ(r.frames, 9);  // frames 0..8, the last one at t = 0.2 s
}

TEST(ServoSimulation, ImageIsTheTrueProjectionRounded) {
  SimulationOptions o = trackingOptions();
  o.noise_px = 0;
  o.quantisation_px = 1.0;
  o.latency_frames = 0;
  o.duration = 0.05;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  RecordingLaw law;
  sim.run(law, startJoints());
  const Vec2 uv = *trueCamera().projectToPixel(sim.truePoint(startJoints()));
  ASSERT_TRUE(law.inputs.front().image.valid);
  EXPECT_EQ(law.inputs.front().image.pixel, Vec2(std::round(uv.x()), std::round(uv.y())));
}

TEST(ServoSimulation, NoiseHasTheRequestedSpread) {
  SimulationOptions o = trackingOptions();
  o.noise_px = 0.5;
  o.quantisation_px = 0;
  o.latency_frames = 0;
  o.camera_rate = 1000;
  o.duration = 2.0;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  RecordingLaw law;
  sim.run(law, startJoints());
  const Vec2 uv = *trueCamera().projectToPixel(sim.truePoint(startJoints()));
  double sum2 = 0;
  for (const ServoInput& in : law.inputs) sum2 += (in.image.pixel - uv).squaredNorm();
  const double sigma = std::sqrt(sum2 / (2.0 * law.inputs.size()));
  EXPECT_NEAR(sigma, 0.5, 0.03);
}

TEST(ServoSimulation, ConstantRatesIntegrateExactly) {
  SimulationOptions o = trackingOptions();
  o.duration = 0.5;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  JointVector rate;
  rate << 0.1, -0.05, 0.02, 0.3, -0.1, 0.2;
  RecordingLaw law(rate);
  const SimulationResult r = sim.run(law, startJoints());
  EXPECT_EQ(r.ticks, 500);
  EXPECT_LT((r.q - (startJoints() + 0.5 * rate)).norm(), 1e-12);
  ASSERT_EQ(r.trace.size(), 501u);
  EXPECT_LT((r.trace.back().point - sim.truePoint(r.q)).norm(), 1e-15);
}

TEST(ServoSimulation, JointLimitStopsTheArm) {
  SimulationOptions o = trackingOptions();
  o.duration = 3.0;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  JointVector rate = JointVector::Zero();
  rate[4] = 1.0;  // joint 5 from 45° toward its 100° limit: ~0.96 s
  RecordingLaw law(rate);
  const SimulationResult r = sim.run(law, startJoints());
  EXPECT_EQ(r.status, SimulationStatus::kJointLimit);
  EXPECT_EQ(r.joint, 4);
  EXPECT_NEAR(r.q[4], trueArm().limits().upper()[4], 1e-12);
  EXPECT_NEAR(r.time, (trueArm().limits().upper()[4] - startJoints()[4]), 1.5e-3);
}

TEST(ServoSimulation, TableForceIsStiffnessTimesPenetration) {
  SimulationOptions o = trackingOptions();
  o.duration = 0.01;
  const Vec3 p =
      ServoSimulation(trueArm(), trueCamera(), pointInTool(), o).truePoint(startJoints());
  o.table = ContactPlane{Vec3::UnitZ(), p.z() + 0.001};  // P̂ 1 mm below the top
  o.table_stiffness = 2e4;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), o);
  RecordingLaw law;
  sim.run(law, startJoints());
  EXPECT_TRUE(law.inputs.front().contact.in_contact);
  EXPECT_NEAR(law.inputs.front().contact.normal_force, 20.0, 1e-9);
}

TEST(ServoSimulation, InvalidInputThrows) {
  SimulationOptions o;
  o.camera_rate = 2000;  // faster than the servo
  EXPECT_THROW(ServoSimulation(trueArm(), trueCamera(), pointInTool(), o), InputError);
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool());
  RecordingLaw law;
  JointVector q = startJoints();
  q[4] = 3.0;  // outside joint 5's range
  EXPECT_THROW(sim.run(law, q), InputError);
}

}  // namespace
}  // namespace viscon
