// The trial's cone policy: its documented mix, its two interfaces (event-driven and stepped
// in time) agreeing, and the reactive kind against a brute-force nearest direction.
#include "viscon/sim/cone_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace viscon {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Vec2 kDown(0.0, -1.0);

ConePolicy drawn(std::uint64_t seed, double theta = 10 * kDeg, double scale = 2.0) {
  SplitMix64 rng(seed);
  return ConePolicy(rng, kDown, theta, scale);
}

TEST(ConePolicy, DrawsTheDocumentedMix) {
  // 15 % constant interior, 20 % extremes, 25 % switching, 25 % random, 15 % push: each
  // frequency within 5 binomial standard deviations over n draws.
  constexpr int n = 100000;
  int interior = 0, extreme = 0, switching = 0, random = 0, push = 0;
  for (int i = 0; i < n; ++i) {
    ConePolicy p = drawn(mix(42, static_cast<std::uint64_t>(i)));
    p.reset();
    switch (p.kind()) {
      case ConePolicy::kConstant:
        (std::abs(p.coordinateAt(0.0)) == 1.0 ? extreme : interior)++;
        break;
      case ConePolicy::kSwitching:
        ++switching;
        break;
      case ConePolicy::kRandom:
        ++random;
        break;
      case ConePolicy::kPush:
        ++push;
        break;
    }
  }
  const auto near = [&](int count, double p) {
    const double sigma = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(count, n * p, 5 * sigma) << p;
  };
  near(interior, 0.15);
  near(extreme, 0.20);
  near(switching, 0.25);
  near(random, 0.25);
  near(push, 0.15);
}

TEST(ConePolicy, DrawsAFixedNumberOfValuesPerKind) {
  // The kind, the sign and then: an interior constant one more value, the switching kind its
  // count and times, the random kind its seed and mean; so the trial's later draws depend
  // on the policy only through its kind.
  for (std::uint64_t s = 0; s < 500; ++s) {
    SplitMix64 rng(s);
    const ConePolicy p(rng, kDown, 0.2, 1.0);
    const std::uint64_t after = rng.next();
    SplitMix64 probe(s);
    int used = 0;
    while (probe.next() != after) ASSERT_LT(++used, 10);
    ConePolicy q = p;
    q.reset();
    int expected = 2;
    if (p.kind() == ConePolicy::kConstant && std::abs(q.coordinateAt(0.0)) < 1.0) expected = 3;
    if (p.kind() == ConePolicy::kRandom) expected = 4;
    if (p.kind() == ConePolicy::kSwitching) {
      int switches = 0;
      for (double t = 0.0; std::isfinite(t); t = q.nextSwitch(t)) ++switches;
      expected = 3 + (switches - 1);
    }
    EXPECT_EQ(used, expected) << p.describe();
  }
}

TEST(ConePolicy, SteppedInTimeItAnswersAsTheEventDrivenPolicy) {
  int scheduled = 0;
  for (std::uint64_t s = 0; s < 400; ++s) {
    ConePolicy events = drawn(s), stepped = drawn(s);
    if (events.kind() == ConePolicy::kPush) continue;
    events.reset();
    stepped.reset();
    PolicyEvent e;
    double value = events.choose(e), next = events.nextSwitch(0.0), changed = 0.0;
    for (double t = 0.0; t < 4.0; t += 1e-3) {
      while (t >= next) {  // the world decides again at every switch it was asked for
        e.kind = PolicyEvent::kSwitch;
        e.time = next;
        const double v = events.choose(e);
        if (v != value) changed = next;
        value = v;
        next = events.nextSwitch(e.time);
        ++scheduled;
      }
      ASSERT_EQ(stepped.coordinateAt(t), value) << events.describe() << " t=" << t;
      ASSERT_NEAR(stepped.sinceChange(t), t - changed, 1e-12) << events.describe();
      ASSERT_LE(std::abs(value), 1.0);
    }
    if (events.kind() == ConePolicy::kSwitching) {
      EXPECT_EQ(stepped.lastScheduledSwitch(), changed) << events.describe();
    } else if (events.kind() == ConePolicy::kConstant) {
      EXPECT_EQ(stepped.lastScheduledSwitch(), 0.0);
    } else {
      EXPECT_TRUE(std::isinf(stepped.lastScheduledSwitch()));
    }
  }
  EXPECT_GT(scheduled, 100);
}

TEST(ConePolicy, ReactiveKindPushesTowardTheInwardNormal) {
  const double theta = 20 * kDeg;
  int pushes = 0;
  for (std::uint64_t s = 0; s < 300; ++s) {
    ConePolicy p = drawn(s, theta);
    if (p.kind() != ConePolicy::kPush) continue;
    ++pushes;
    p.reset();
    const double free = p.coordinateAt(0.0);
    EXPECT_EQ(std::abs(free), 1.0);  // in free space a cone extreme
    for (int k = 0; k < 72; ++k) {
      const double a = k * 5 * kDeg;
      const Vec2 inward(std::cos(a), std::sin(a));
      if ((inward + kDown).norm() < 1e-9) continue;  // straight against v*: both extremes
      const double c = p.coordinateAt(0.1, inward);
      // Brute force: the coordinate whose direction is nearest to `inward`.
      double best = 0.0, best_angle = 1e9;
      for (int i = 0; i <= 4000; ++i) {
        const double si = -1.0 + i / 2000.0;
        const double angle = std::acos(std::clamp(rotated(kDown, si * theta).dot(inward), -1.0, 1.0));
        if (angle < best_angle) best_angle = angle, best = si;
      }
      EXPECT_NEAR(c, best, 1e-3) << a;
      PolicyEvent e;
      e.kind = PolicyEvent::kTouch;
      e.time = 0.1;
      e.inward = inward;
      EXPECT_EQ(p.choose(e), c);
    }
  }
  EXPECT_GT(pushes, 20);
  EXPECT_EQ(coneCoordinateToward(kDown, 0.0, Vec2(1, 0)), 0.0);
}

}  // namespace
}  // namespace viscon
