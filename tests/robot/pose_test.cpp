#include "viscon/robot/pose.h"

#include <gtest/gtest.h>

#include "viscon/common/error.h"

namespace viscon {
namespace {

Pose somePose() {
  return Pose{Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(),
              Vec3(0.1, -0.2, 0.3)};
}

TEST(Pose, MatrixActsLikeTheTransform) {
  const Pose p = somePose();
  const Vec3 x(0.4, 0.5, -0.6);
  const Eigen::Vector4d h = p.matrix() * x.homogeneous();
  EXPECT_NEAR((h.head<3>() - p * x).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(h[3], 1.0);
}

TEST(Pose, InverseAndComposition) {
  const Pose p = somePose();
  const Pose i = p * p.inverse();
  EXPECT_NEAR((i.rotation - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(i.position.norm(), 0.0, 1e-15);
  const Pose q = Pose::translation(Vec3(1, 0, 0));
  EXPECT_NEAR(((p * q).matrix() - p.matrix() * q.matrix()).norm(), 0.0, 1e-15);
}

TEST(Pose, ValidationNamesTheInput) {
  EXPECT_NO_THROW(requireValidPose(somePose(), "tool"));
  Pose bad = somePose();
  bad.rotation(0, 0) += 1e-3;
  try {
    requireValidPose(bad, "tool offset");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tool offset"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos);
  }
  Pose reflected = Pose::identity();
  reflected.rotation(2, 2) = -1.0;
  EXPECT_THROW(requireValidPose(reflected, "tool"), InputError);
  Pose nan = Pose::identity();
  nan.position.x() = std::nan("");
  EXPECT_THROW(requireValidPose(nan, "tool"), InputError);
}

}  // namespace
}  // namespace viscon
