// Type II motion on the PUMA with a wrong model: P̂ slides along one generating line toward
// (or away from) the camera with its image held at X'(τ₁).
#include "viscon/control/type_two_law.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "control/servo_scene.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {
namespace {

using namespace control_test;

struct SlideRun {
  Stats error_px;
  SimulationStatus status;
  double travel = 0;
  double off_line_mm = 0;  // final distance of the true P̂ from the true generating line
};

SlideRun slide(double speed, double gain, std::uint64_t seed) {
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), trackingOptions());
  const Vec3 p0 = sim.truePoint(startJoints());
  const Vec3 ray = rayThrough(p0);
  const Vec3 across = ray.cross(Vec3::UnitZ()).normalized();
  const Vec3 x1 = p0 + 0.25 * ray;  // X(τ₁), τ₁ = 0.5
  const VisualSurface surface(trueCamera(), SegmentFeature(x1 - 0.1 * across, x1 + 0.1 * across));
  TypeTwoOptions opt;
  opt.speed = speed;
  opt.travel = 0.2;
  TypeTwoLaw law(controllerStep(seed, gain), surface, 0.5, opt);
  const SimulationResult r = sim.run(law, startJoints());
  const double pw = trueCamera().sensor().pixel_width;
  std::vector<double> err;
  for (const TraceSample& t : r.trace)
    err.push_back((Vec2(t.image.image.xi, t.image.image.xj) - law.target()).norm() / pw);
  const GeneratingLine line = surface.generatingLine(0.5);
  const Vec3 rel = r.point - line.origin;
  const double off = (rel - rel.dot(line.direction) * line.direction).norm();
  return {stats(err), r.status, (r.point - p0).norm(), 1e3 * off};
}

TEST(TypeTwoLaw, SlidesAlongTheGeneratingLineDespiteAWrongModel) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    for (double speed : {0.05, -0.05}) {
      const SlideRun with = slide(speed, 10.0, seed);
      const SlideRun without = slide(speed, 0.0, seed);
      std::printf(
          "seed %d, %s the camera: with correction max %.3f px, RMS %.3f px, %.2f mm "
          "off the line; without: max %.3f px, %.2f mm off; travel %.3f m\n",
          static_cast<int>(seed), speed > 0 ? "toward" : "away from", with.error_px.max,
          with.error_px.rms, with.off_line_mm, without.error_px.max, without.off_line_mm,
          with.travel);
      const std::string key = "seed" + std::to_string(seed) + (speed > 0 ? "_toward" : "_away");
      ::testing::Test::RecordProperty(key + "_max_px", std::to_string(with.error_px.max));
      ::testing::Test::RecordProperty(key + "_rms_px", std::to_string(with.error_px.rms));
      ::testing::Test::RecordProperty(key + "_drift_px", std::to_string(without.error_px.max));
      EXPECT_EQ(with.status, SimulationStatus::kLawDone);
      EXPECT_GT(with.travel, 0.18);
      EXPECT_LT(with.error_px.max, 1.5);
      EXPECT_LT(with.error_px.rms, 0.75);
      EXPECT_GT(without.error_px.max, 3.0 * with.error_px.max);
    }
  }
}

}  // namespace
}  // namespace viscon
