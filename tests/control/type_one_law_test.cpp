// Type I motion on the PUMA with a wrong kinematic and camera model: the image of P̂ stays
// on the image curve; without the visual correction it drifts off.
#include "viscon/control/type_one_law.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "control/servo_scene.h"
#include "viscon/surfaces/ellipse_arc_feature.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {
namespace {

using namespace control_test;

// A feature 25 cm beyond P̂ (seen from the camera), crossing the ray through P̂, so that P̂
// starts on its visual constraint surface at tau_start.
struct Scene {
  Vec3 p0;
  Vec3 ray;
  Vec3 across;  // horizontal, ⊥ ray
  Scene() {
    const ServoSimulation sim(trueArm(), trueCamera(), pointInTool());
    p0 = sim.truePoint(startJoints());
    ray = rayThrough(p0);
    across = ray.cross(Vec3::UnitZ()).normalized();
  }
  Vec3 beyond() const { return p0 + 0.25 * ray; }
};

VisualSurface segmentSurface(const Scene& s) {
  const Vec3 x0 = s.beyond();
  return VisualSurface(trueCamera(), SegmentFeature(x0 - 0.1 * s.across, x0 + 0.35 * s.across));
}

// A horizontal circle of radius 0.15 m through the same point, tangent to `across` there.
VisualSurface arcSurface(const Scene& s) {
  const double r = 0.15;
  const Vec3 n = Vec3::UnitZ();
  const Vec3 inward = n.cross(s.across).normalized();
  const Vec3 centre = s.beyond() + r * inward;
  // Angles from e1 = −inward (the start point), counter-clockwise about n.
  return VisualSurface(trueCamera(),
                       EllipseArcFeature::circleArc(centre, n, r, -0.3, 1.2, Vec3(-inward)));
}

struct Tracking {
  Stats error_px;
  SimulationStatus status;
  double travel = 0;
};

Tracking track(const VisualSurface& surface, double tau_start, double tau_end, double gain,
               std::uint64_t seed) {
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), trackingOptions());
  TypeOneOptions opt;
  opt.speed = 0.05;
  opt.tau_end = tau_end;
  TypeOneLaw law(controllerStep(seed, gain), surface, tau_start, opt);
  const SimulationResult r = sim.run(law, startJoints());
  std::vector<double> err;
  const double pw = trueCamera().sensor().pixel_width;
  for (const TraceSample& t : r.trace)
    err.push_back(surface.imageDistance(Vec2(t.image.image.xi, t.image.image.xj)).distance / pw);
  return {stats(err), r.status, (r.trace.back().point - r.trace.front().point).norm()};
}

void report(const char* what, const Tracking& with, const Tracking& without) {
  std::printf(
      "%s: with correction max %.3f px, RMS %.3f px; without: max %.3f px, RMS "
      "%.3f px; travel %.3f m\n",
      what, with.error_px.max, with.error_px.rms, without.error_px.max, without.error_px.rms,
      with.travel);
}

TEST(TypeOneLaw, SegmentTrackingSurvivesAWrongModel) {
  const Scene s;
  const VisualSurface surface = segmentSurface(s);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const Tracking with = track(surface, 0.1 / 0.45, 0.95, 10.0, seed);
    const Tracking without = track(surface, 0.1 / 0.45, 0.95, 0.0, seed);
    report(("segment, seed " + std::to_string(seed)).c_str(), with, without);
    ::testing::Test::RecordProperty("segment_seed" + std::to_string(seed) + "_max_px",
                                    std::to_string(with.error_px.max));
    ::testing::Test::RecordProperty("segment_seed" + std::to_string(seed) + "_rms_px",
                                    std::to_string(with.error_px.rms));
    ::testing::Test::RecordProperty("segment_seed" + std::to_string(seed) + "_drift_px",
                                    std::to_string(without.error_px.max));
    EXPECT_EQ(with.status, SimulationStatus::kLawDone);
    EXPECT_GT(with.travel, 0.1);
    EXPECT_LT(with.error_px.max, 1.5);
    EXPECT_LT(with.error_px.rms, 0.75);
    EXPECT_GT(without.error_px.max, 3.0 * with.error_px.max);
  }
}

TEST(TypeOneLaw, CircularEdgeTrackingSurvivesAWrongModel) {
  const Scene s;
  const VisualSurface surface = arcSurface(s);
  const Tracking with = track(surface, 0.0, 0.9, 10.0, 4);
  const Tracking without = track(surface, 0.0, 0.9, 0.0, 4);
  report("circular arc, seed 4", with, without);
  ::testing::Test::RecordProperty("arc_max_px", std::to_string(with.error_px.max));
  ::testing::Test::RecordProperty("arc_drift_px", std::to_string(without.error_px.max));
  EXPECT_EQ(with.status, SimulationStatus::kLawDone);
  EXPECT_LT(with.error_px.max, 1.5);
  EXPECT_LT(with.error_px.rms, 0.75);
  // No drift assertion here: along a curved edge the nominal is re-aimed at every frame's
  // τ*, which already keeps the uncorrected motion close over this 10 cm arc; the segment
  // test above carries the drift comparison.
}

}  // namespace
}  // namespace viscon
