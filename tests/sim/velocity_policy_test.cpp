#include "viscon/sim/velocity_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "viscon/common/error.h"

namespace viscon {
namespace {

PolicyEvent at(double time, int decision = 0) {
  PolicyEvent e;
  e.kind = time == 0.0 ? PolicyEvent::kStart : PolicyEvent::kSwitch;
  e.time = time;
  e.decision = decision;
  return e;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(VelocityPolicy, ConstantHoldsForever) {
  ConstantPolicy p(-1.0);
  EXPECT_EQ(p.choose(at(0)), -1.0);
  EXPECT_EQ(p.choose(at(5)), -1.0);
  EXPECT_EQ(p.nextSwitch(0.0), kInf);
  EXPECT_THROW(ConstantPolicy(1.5), InputError);
  EXPECT_THROW(ConstantPolicy(std::nan("")), InputError);
}

TEST(VelocityPolicy, SwitchingAlternatesRightContinuously) {
  SwitchingPolicy p(1.0, -1.0, {1.0, 2.5});
  EXPECT_EQ(p.choose(at(0)), 1.0);
  EXPECT_EQ(p.nextSwitch(0.0), 1.0);
  EXPECT_EQ(p.choose(at(1.0)), -1.0);  // the new direction holds from the switch time on
  EXPECT_EQ(p.nextSwitch(1.0), 2.5);
  EXPECT_EQ(p.choose(at(2.0)), -1.0);
  EXPECT_EQ(p.choose(at(2.5)), 1.0);
  EXPECT_EQ(p.nextSwitch(2.5), kInf);
  EXPECT_THROW(SwitchingPolicy(1.0, -1.0, {2.0, 1.0}), InputError);
  EXPECT_THROW(SwitchingPolicy(1.0, -1.0, {0.0}), InputError);
  EXPECT_THROW(SwitchingPolicy(1.0, -3.0, {1.0}), InputError);
}

TEST(VelocityPolicy, RandomIsSeededUniformAndExponential) {
  RandomPolicy p(42, 0.5);
  p.reset();
  // Walk the pieces: values uniform on [−1, 1], durations exponential with mean 0.5.
  double t = 0.0, sum = 0.0, sum2 = 0.0;
  std::vector<double> first;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double s = p.choose(at(t, k));
    ASSERT_GE(s, -1.0);
    ASSERT_LE(s, 1.0);
    if (k < 10) first.push_back(s);
    sum += s;
    sum2 += s * s;
    const double next = p.nextSwitch(t);
    ASSERT_GT(next, t);
    t = next;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0 / 3.0, 0.02);  // variance of U(−1, 1)
  EXPECT_NEAR(t / n, 0.5, 0.02);
  // reset() replays the same sequence; another seed gives another one.
  p.reset();
  double u = 0.0;
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(p.choose(at(u, k)), first[static_cast<std::size_t>(k)]);
    u = p.nextSwitch(u);
  }
  p.setSeed(43);
  EXPECT_NE(p.choose(at(0)), first[0]);
  EXPECT_THROW(RandomPolicy(1, 0.0), InputError);
}

TEST(VelocityPolicy, ChoiceSequenceUsesOneChoicePerDecisionThenTheLast) {
  ChoiceSequencePolicy p({1.0, -1.0, 0.5}, {3.0});
  p.reset();
  EXPECT_EQ(p.choose(at(0, 0)), 1.0);
  EXPECT_EQ(p.choose(at(1, 1)), -1.0);
  EXPECT_EQ(p.choose(at(2, 2)), 0.5);
  EXPECT_EQ(p.choose(at(3, 3)), 0.5);
  EXPECT_EQ(p.decisions(), 4);
  EXPECT_EQ(p.nextSwitch(1.0), 3.0);
  EXPECT_EQ(p.nextSwitch(3.0), kInf);
  p.reset();
  EXPECT_EQ(p.decisions(), 0);
  EXPECT_THROW(ChoiceSequencePolicy({}), InputError);
  EXPECT_THROW(ChoiceSequencePolicy({2.0}), InputError);
}

TEST(VelocityPolicy, ReactiveCallsItsCallback) {
  ReactivePolicy p([](const PolicyEvent& e) { return e.edge >= 0 ? -1.0 : 1.0; }, {2.0}, "edge");
  PolicyEvent touch = at(1.0);
  touch.kind = PolicyEvent::kTouch;
  touch.edge = 3;
  EXPECT_EQ(p.choose(at(0)), 1.0);
  EXPECT_EQ(p.choose(touch), -1.0);
  EXPECT_EQ(p.nextSwitch(1.0), 2.0);
  EXPECT_EQ(p.describe(), "edge");
  EXPECT_THROW(ReactivePolicy(nullptr), InputError);
}

}  // namespace
}  // namespace viscon
