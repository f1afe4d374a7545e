// The MuJoCo PUMA 560 work cell: its MJCF reproduces the DH forward kinematics, the joint
// servo follows commanded rates, the tip's contact force balances the servo torques, and the
// rendered camera agrees with eq. (1).
#include "viscon/physics/puma_world.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "viscon/common/error.h"
#include "viscon/control/perturbed_model.h"
#include "viscon/physics/mujoco_simulation.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/robot/puma560.h"
#include "viscon/vision/edge_extractor.h"
#include "viscon/vision/marker_extractor.h"

namespace viscon::physics {
namespace {

Camera camera() {
  return Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(), 0.008,
                        Sensor::fromSize(0.0064, 0.0048, 640, 480));
}

JointVector startJoints() {
  JointVector q;
  q << 0, std::numbers::pi / 4, -std::numbers::pi, 0, std::numbers::pi / 4, 0;
  return q;
}

JointVector randomJoints(const DhChain& arm, std::mt19937_64& rng) {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i)
    q[i] = std::uniform_real_distribution<double>(arm.limits().lower()[i],
                                                  arm.limits().upper()[i])(rng);
  return q;
}

TEST(PumaWorld, MjcfReproducesTheDhForwardKinematics) {
  // The nominal arm and a perturbed one (offsets and scaled lengths) with a tool transform.
  Pose tool;
  tool.rotation = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  tool.position = Vec3(0.01, -0.02, 0.03);
  const DhChain nominal = puma560::model();
  std::mt19937_64 rng(11);
  const DhChain perturbed = perturbArm(nominal, PerturbationOptions{}, rng).withTool(tool);
  for (const DhChain& arm : {nominal, perturbed}) {
    PumaWorld world(arm, camera());
    KinematicsWorkspace ws(arm);
    for (int i = 0; i < 50; ++i) {
      const JointVector q = randomJoints(arm, rng);
      world.reset(q);
      EXPECT_LT((world.joints() - q).norm(), 1e-15);
      EXPECT_LT(
          (world.truePoint() - arm.pointPosition(q, world.options().point_in_tool, ws)).norm(),
          1e-12);
    }
  }
}

TEST(PumaWorld, JointServoFollowsTheCommandedRates) {
  // τ = kp (q_ref − q) + kv (q̇_ref − q̇) with no gravity. Each step's torque compares the
  // position at the step's start with the target given for its end, so after the transient (0.7 s)
  // the joints lead the moving target by one MuJoCo step, q = q_ref + h q̇, up to the lag that
  // the velocity-dependent (Coriolis, centripetal) torques make, quadratic in q̇.
  const DhChain arm = puma560::model();
  double residual[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    const double scale = run == 0 ? 1.0 : 0.5;
    JointVector qdot;
    qdot << 0.2, -0.1, 0.15, 0.3, -0.2, 0.4;
    qdot *= scale;
    PumaWorld world(arm, camera());
    world.reset(startJoints());
    const double h = world.options().timestep;
    JointVector q_ref = startJoints();
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      q_ref += h * qdot;
      world.command(q_ref, qdot);
      world.step();
      if (k > 1400)
        worst = std::max(worst, (world.joints() - (q_ref + h * qdot)).cwiseAbs().maxCoeff());
    }
    std::printf("rates x%.1f: |q - (q_ref + h qdot)| <= %.2e rad\n", scale, worst);
    residual[run] = worst;
    EXPECT_LT(worst, 0.25 * h * qdot.cwiseAbs().maxCoeff());
    EXPECT_LT((world.jointRates() - qdot).norm(), 1e-2 * qdot.norm());
  }
  EXPECT_LT(residual[1], 0.4 * residual[0]);  // quadratic in q̇: 1/4
}

TEST(PumaWorld, TipContactForceBalancesTheServoTorques) {
  const DhChain arm = puma560::model();
  PumaWorldOptions opt;
  PumaWorld world(arm, camera(), opt);
  KinematicsWorkspace ws(arm);
  // P̂ 5 mm above the table top + marker radius, then the servo target 1 mm into the table.
  const double plane = opt.cell.table_top + opt.marker_radius;
  JointVector q = startJoints();
  auto place = [&](double z) {
    for (int it = 0; it < 50; ++it) {
      const PointKinematics k = arm.pointKinematics(q, opt.point_in_tool, ws);
      const Vec3 target(0.70, -0.20, z);
      const Mat36 j = k.jacobian.topRows<3>();
      q += j.transpose() * (j * j.transpose()).ldlt().solve(target - k.point);
    }
    return q;
  };
  const JointVector q_free = place(plane + 0.005);
  world.reset(q_free);
  EXPECT_FALSE(world.contact().in_contact);
  const JointVector q_ref = place(plane - 0.001);
  world.command(q_ref, JointVector::Zero());
  world.step(4000);  // 2 s: settle
  world.simulation().forward();
  const TipContact c = world.contact();
  ASSERT_TRUE(c.in_contact);
  // Static equilibrium: the servo torque kp (q_ref − q) equals J_cᵀ F, F the table's force on
  // the tip at its contact point.
  const JointVector qs = world.joints();
  Vec3 force = Vec3::Zero(), point = Vec3::Zero();
  const int tip = world.simulation().id(ObjectKind::kGeom, "tip");
  for (const ContactForce& f : world.simulation().contacts()) {
    force += f.geom2 == tip ? f.force : Vec3(-f.force);
    point = f.position;
  }
  const Pose tool = arm.toolPose(qs, ws);
  const Vec3 point_in_tool = tool.inverse() * point;
  const Mat36 jc = arm.positionJacobian(qs, point_in_tool, ws);
  const JointVector servo = opt.kp * (q_ref - qs);
  const JointVector contact = jc.transpose() * force;
  EXPECT_NEAR(c.normal_force, std::abs(force.z()), 1e-6 + 1e-3 * c.normal_force);
  EXPECT_GT(c.normal_force, 1.0);
  EXPECT_LT((servo + contact).norm(), 0.02 * servo.norm())
      << "servo " << servo.transpose() << "\ncontact " << contact.transpose();
}

TEST(PumaWorld, RenderedCameraAgreesWithTheProjection) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Camera cam = camera();
  PumaWorld world(puma560::model(), cam);
  world.reset(startJoints());
  Frame f;
  world.render(f);
  ASSERT_EQ(f.width, 640);
  ASSERT_EQ(f.height, 480);
  const vision::ImageView view{f.width, f.height, f.rgb.data()};
  // P̂'s marker: its centroid against eq. (1) of the true P̂ (the tool shaft hides a sliver).
  const vision::MarkerResult m = vision::extractMarker(view);
  ASSERT_TRUE(m.ok());
  const Vec2 p = *cam.projectToPixel(world.truePoint());
  EXPECT_LT((m.centroid - p).norm(), 0.3) << m.centroid.transpose() << " vs " << p.transpose();
  // The goal mark.
  vision::MarkerOptions go;
  go.colour = vision::MarkColour::kGreen;
  const vision::MarkerResult g = vision::extractMarker(view, go);
  ASSERT_TRUE(g.ok());
  EXPECT_LT((g.centroid - *cam.projectToPixel(world.options().cell.goalMark())).norm(), 0.3);
  // The block's front top edge from a prediction 6 px off.
  const CellEdge e = *world.options().cell.edge("block_px");
  const Vec2 a = *cam.projectToPixel(e.from), b = *cam.projectToPixel(e.to);
  vision::EdgeOptions eo;
  eo.exclude.push_back({m.centroid, 14});
  const vision::EdgeResult r = vision::extractEdge(view, a + Vec2(3, -5), b + Vec2(4, -6), eo);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(std::abs(r.distance(a)), 0.3);
  EXPECT_LT(std::abs(r.distance(b)), 0.3);
}

TEST(PumaWorld, InvalidCellsAndCamerasAreRejected) {
  PumaWorldOptions o;
  o.cell.hole_size = 0.5;
  EXPECT_THROW(PumaWorld(puma560::model(), camera(), o), InputError);
  const Camera wrong =
      Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(), 0.008,
                     Sensor::fromSize(0.0064, 0.0048, 320, 240));
  EXPECT_THROW(PumaWorld(puma560::model(), wrong), InputError);
  EXPECT_FALSE(o.cell.edge("block_up").has_value());
  EXPECT_TRUE(o.cell.edge("hole_ny").has_value());
}

}  // namespace
}  // namespace viscon::physics
