// The release predicate of the physics world on real MuJoCo runs: where the filtered force
// fires against where MuJoCo's contact actually ended (its contact state), and that against
// the geometry of the corner the robot rounds.
#include "viscon/physics/release_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <numbers>

#include "viscon/io/scene_reader.h"
#include "viscon/physics/planar_world.h"
#include "viscon/planning/motion.h"

namespace viscon::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// tests/sim/data/ledge.yaml: the ledge [-0.6, 0.2] × [0.4, 0.6] above a floor y = 0.
Scene ledge() {
  return readSceneFile(std::string(VISCON_SIM_TEST_DATA) + "/ledge.yaml").scene;
}
const Vec2 kCorner(0.2, 0.6);

Vec2 unit(double degrees) {
  return Vec2(std::cos(degrees * kDeg), std::sin(degrees * kDeg));
}

// One drive: the robot's positions at the last physics step MuJoCo reported an obstacle
// contact (its true lift-off lies between that step and the next) and where the detector
// fired.
struct Drive {
  bool fired = false;
  bool contact = false;  // MuJoCo reported an obstacle contact at some step
  Vec2 last_contact = Vec2::Zero();
  Vec2 at = Vec2::Zero();
  double max_speed = 0.0;  // the fastest the robot moved after its last contact
};

Drive drive(PlanarWorld& w, ReleaseDetector& detector, const std::function<Vec2(double)>& command,
            double seconds) {
  Drive out;
  if (w.touch().obstacle) {  // a start in contact
    out.contact = true;
    out.last_contact = w.position();
  }
  const double t0 = w.time();
  while (w.time() - t0 < seconds) {
    w.command(command(w.time() - t0));
    w.step(1);
    const PlanarTouch touch = w.touch();
    if (touch.obstacle) {
      out.contact = true;
      out.last_contact = w.position();
      out.max_speed = 0.0;
    }
    out.max_speed = std::max(out.max_speed, w.velocity().norm());
    if (detector.update(touch.force)) {
      out.fired = true;
      out.at = w.position();
      return out;
    }
  }
  return out;
}

// The executor's constants (docs/simulation.md): threshold 2 % of a head-on push, the
// window that keeps the travel within half of D, at most 10 ms.
struct Filter {
  double threshold;
  int window;
};
Filter filterFor(const PlanarWorld& w, double travel) {
  const double h = w.options().timestep;
  const int max_window = static_cast<int>(std::lround(0.01 / h));
  return {0.02 * w.gain() * w.options().speed,
          ReleaseDetector::windowFor(travel, w.options().speed, h, max_window)};
}

TEST(ReleaseDetector, WindowKeepsTheDelaysTravelWithinHalfTheBound) {
  // 0.1 m/s, h = 0.5 ms: a sample is 5e-5 m of travel, so D/2 holds ⌊D / 1e-4⌋ samples.
  EXPECT_EQ(ReleaseDetector::windowFor(0.00135, 0.1, 5e-4, 20), 13);
  EXPECT_EQ(ReleaseDetector::windowFor(0.01, 0.1, 5e-4, 20), 20);  // capped at 10 ms
  EXPECT_EQ(ReleaseDetector::windowFor(4e-4, 0.1, 5e-4, 20), 4);   // kMinWindow: 4e-4 = 8 h v
  EXPECT_EQ(ReleaseDetector::windowFor(1e-4, 0.1, 5e-4, 20), 1);
  EXPECT_EQ(ReleaseDetector::windowFor(1e-6, 0.1, 5e-4, 20), 1);  // too short to sense
  for (const double d : {2e-4, 7.7e-4, 0.00135, 0.004})
    EXPECT_LE(ReleaseDetector::windowFor(d, 0.1, 5e-4, 20) * 5e-4 * 0.1, d / 2 + 1e-15);
}

TEST(ReleaseDetector, FiresAtMostWindowSamplesAfterTheLastForce) {
  // A constant force F for 30 samples, then none: the mean of the last W samples is
  // F (W − k) / W k samples later, at or below the threshold F / 4 once k ≥ 3W / 4.
  for (const int window : {1, 4, 20}) {
    ReleaseDetector d(1.0, window);
    for (int i = 0; i < 30; ++i) ASSERT_FALSE(d.update(Vec2(0, 4.0)));
    EXPECT_TRUE(d.touched());
    int k = 0;
    while (!d.update(Vec2::Zero())) ++k;
    EXPECT_EQ(k + 1, (3 * window + 3) / 4) << "window " << window;  // ⌈3W / 4⌉
    EXPECT_LE(k + 1, window);
  }
  // Never above the threshold: never fires. A history above it counts as contact.
  ReleaseDetector never(1.0, 4);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(never.update(Vec2(0.5, 0)));
  EXPECT_FALSE(never.touched());
  ReleaseDetector started(1.0, 4, std::deque<Vec2>(10, Vec2(0, 2.0)));
  EXPECT_TRUE(started.touched());
  EXPECT_FALSE(started.update(Vec2::Zero()));  // mean 1.5
  EXPECT_TRUE(started.update(Vec2::Zero()));   // 1.0: no longer above the threshold
}

// Pushed along the ledge's top, past its convex corner: MuJoCo's contact ends on the arc of
// radius r around the corner, just past where the sphere's normal turns perpendicular to
// the direction (the quasi-static damper leaves when d·n ≥ 0; the 1 kg robot's velocity lags
// its command by the actuator's 2 ms, a few degrees of the arc); the detector fires within
// D / 2 of there.
TEST(ReleaseDetector, FiresWithinTheTravelBoundPastAConvexCorner) {
  const Scene scene = ledge();
  const double diagonal = std::hypot(scene.bounds.width(), scene.bounds.height());
  const double default_travel = kReleaseTravelFraction * diagonal;
  for (const double angle : {-45.0, -35.0, -55.0, -10.0}) {
    for (const double travel : {default_travel, 0.003, 0.0}) {
      SCOPED_TRACE("direction " + std::to_string(angle) + "°, travel " + std::to_string(travel));
      PlanarWorld w(scene);
      const double r = w.options().robot_radius, speed = w.options().speed;
      // 0: the shortest travel the filter can sense, its window kMinWindow samples.
      const double bound =
          travel > 0 ? travel : 2 * ReleaseDetector::kMinWindow * speed * w.options().timestep;
      const Filter f = filterFor(w, bound);
      ReleaseDetector detector(f.threshold, f.window);
      if (travel == 0) {
        EXPECT_EQ(f.window, ReleaseDetector::kMinWindow);
      }
      w.place(Vec2(-0.3, 0.6 + r));
      const Drive d = drive(
          w, detector, [&](double) -> Vec2 { return speed * unit(angle); }, 5.0);
      ASSERT_TRUE(d.fired);
      ASSERT_TRUE(d.contact);
      // The true lift-off: on the arc around the corner (to 0.1 % of r: soft contacts
      // penetrate), past the normal ⟂ d by less than 8°.
      const Vec2 arm = d.last_contact - kCorner;
      EXPECT_NEAR(arm.norm(), r, 1e-3 * r);
      const double past = std::atan2(arm.y(), arm.x()) / kDeg - (angle + 90.0);
      EXPECT_GE(past, 0.0);
      EXPECT_LE(past, 8.0);
      // The bound the planner widened the terminal set by, with the margin of one half.
      EXPECT_LE((d.at - d.last_contact).norm(), bound / 2);
      EXPECT_LE(d.max_speed, speed * (1 + 1e-6));
      // Not before the corner: the sliding contact's chatter never reads as lost.
      EXPECT_GE(d.at.x(), kCorner.x());
      std::printf("  %g°, D = %g: %d samples, lift-off %.2f° past d's normal, fired %g later\n",
                  angle, bound, f.window, past, (d.at - d.last_contact).norm());
    }
  }
}

// The cone straddles the top's tangent: sliding at −10° for 1 s, then +10° lifts off in the
// middle of the edge, where the model world lifts off at the switch.
TEST(ReleaseDetector, FiresWithinTheTravelBoundOfALiftOffMidEdge) {
  const Scene scene = ledge();
  const double travel =
      kReleaseTravelFraction * std::hypot(scene.bounds.width(), scene.bounds.height());
  PlanarWorld w(scene);
  const double r = w.options().robot_radius, speed = w.options().speed;
  const Filter f = filterFor(w, travel);
  ReleaseDetector detector(f.threshold, f.window);
  const Vec2 start(-0.5, 0.6 + r);
  w.place(start);
  const Drive d = drive(
      w, detector, [&](double t) -> Vec2 { return speed * unit(t < 1.0 ? -10.0 : 10.0); }, 3.0);
  ASSERT_TRUE(d.fired);
  // Sliding at speed cos 10° from rest behind a first-order lag τ: x = x0 + v (t − τ).
  const double tau = w.options().actuator_time;
  EXPECT_NEAR(d.last_contact.x(), start.x() + speed * std::cos(10 * kDeg) * (1.0 - tau),
              0.01 * speed);
  EXPECT_NEAR(d.last_contact.y(), 0.6 + r, 0.01 * r);
  EXPECT_LE((d.at - d.last_contact).norm(), travel / 2);
  EXPECT_GT(d.at.y(), d.last_contact.y());  // it fired in the air above the edge
}

// A step that starts in contact (the force sensed before it is the detector's history) and
// moves away at once fires within the bound of where it started.
TEST(ReleaseDetector, AStartInContactFiresRightAfterLiftingOff) {
  const Scene scene = ledge();
  const double travel =
      kReleaseTravelFraction * std::hypot(scene.bounds.width(), scene.bounds.height());
  PlanarWorld w(scene);
  const double r = w.options().robot_radius, speed = w.options().speed;
  const Filter f = filterFor(w, travel);
  w.place(Vec2(-0.2, 0.6 + r));
  std::deque<Vec2> history;
  w.command(Vec2(0, -speed));
  for (int i = 0; i < 200; ++i) {  // 0.1 s pressing down on the top
    w.step(1);
    history.push_back(w.touch().force);
  }
  EXPECT_NEAR(history.back().y(), w.gain() * speed, 0.02 * w.gain() * speed);
  ReleaseDetector detector(f.threshold, f.window, history);
  ASSERT_TRUE(detector.touched());
  const Vec2 pressed = w.position();
  const Drive d = drive(
      w, detector, [&](double) -> Vec2 { return speed * unit(80.0); }, 1.0);
  ASSERT_TRUE(d.fired);
  ASSERT_TRUE(d.contact);
  EXPECT_LT((d.last_contact - pressed).norm(), 1e-3 * r);  // it left where it pressed
  EXPECT_LE((d.at - d.last_contact).norm(), travel / 2);
  // In free flight from the start it never fires: there was no contact to lose.
  ReleaseDetector free_flight(f.threshold, f.window);
  w.place(Vec2(0.5, 1.0));
  EXPECT_FALSE(drive(
                   w, free_flight, [&](double) -> Vec2 { return Vec2(0, -speed); }, 0.5)
                   .fired);
}

}  // namespace
}  // namespace viscon::physics
