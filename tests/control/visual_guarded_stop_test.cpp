// Visual guarded stop: the localised crossing lies on the surface within the sensing band,
// compared with the exact crossing of the true path (VisualSurface::intersectSegment).
#include "viscon/control/visual_guarded_stop.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "control/servo_scene.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {
namespace {

using namespace control_test;

struct GuardScene {
  ServoSimulation sim{trueArm(), trueCamera(), pointInTool(), trackingOptions()};
  Vec3 p0 = sim.truePoint(startJoints());
  Vec3 ray = rayThrough(p0);
  Vec3 across = ray.cross(Vec3::UnitZ()).normalized();
  Vec3 normal = across.cross(ray).normalized();  // ⊥ to the surface below
  // The surface of an edge 25 cm beyond P̂, `gap` metres off P̂ along `normal`.
  VisualSurface surface(double gap) const {
    const Vec3 x0 = p0 + gap * normal + 0.25 * ray;
    return VisualSurface(trueCamera(), SegmentFeature(x0 - 0.15 * across, x0 + 0.15 * across));
  }
};

// The exact crossing of the recorded true path (piecewise linear between servo ticks).
std::optional<SurfaceHit> exactCrossing(const VisualSurface& s, const SimulationResult& r) {
  for (std::size_t i = 0; i + 1 < r.trace.size(); ++i) {
    const auto hits = s.intersectSegment(r.trace[i].point, r.trace[i + 1].point);
    if (!hits.empty()) return hits.front();
  }
  return std::nullopt;
}

TEST(VisualGuardedStop, StopPointIsOnTheSurfaceWithinTheSensingBand) {
  const GuardScene su;
  const double visual_px = 1.0;  // the sensing resolution of DESIGN §3
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    for (double gap : {0.03, -0.04}) {
      const VisualSurface surface = su.surface(gap);
      const Vec3 v = (gap > 0 ? 0.04 : -0.04) * su.normal;  // toward the surface
      VisualGuardedStop law(controllerStep(seed), surface, v);
      const SimulationResult r = su.sim.run(law, startJoints());
      ASSERT_EQ(r.status, SimulationStatus::kLawDone) << r.briefReport();
      ASSERT_TRUE(law.crossing().has_value());
      const std::optional<SurfaceHit> exact = exactCrossing(surface, r);
      ASSERT_TRUE(exact.has_value());

      const Vec3 stop = su.sim.truePoint(law.crossing()->q);
      const double band = *surface.bandHalfWidth(stop, visual_px);
      const double to_exact = (stop - exact->point).norm();
      const double to_surface = surface.nearestPoint(stop).distance;
      const double overshoot = (r.point - exact->point).norm();
      std::printf(
          "seed %d gap %+.2f: stop %.3f mm from the exact crossing, %.3f mm from S "
          "(band %.3f mm); the arm halted %.1f mm past it (latency)\n",
          static_cast<int>(seed), gap, 1e3 * to_exact, 1e3 * to_surface, 1e3 * band,
          1e3 * overshoot);
      EXPECT_LT(to_surface, band);
      EXPECT_LT(to_exact, band);
      EXPECT_TRUE(surface.inBand(stop, visual_px));
      // Localisation beats stopping on the late frame: the arm overshot by latency × speed.
      EXPECT_GT(overshoot, 2.0 * to_exact);
    }
  }
}

TEST(VisualGuardedStop, ZeroVelocityIsRejected) {
  EXPECT_THROW(VisualGuardedStop(controllerStep(0), GuardScene().surface(0.03), Vec3::Zero()),
               InputError);
}

}  // namespace
}  // namespace viscon
