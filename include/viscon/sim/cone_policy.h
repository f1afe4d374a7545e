// The control error of one motion in a Monte Carlo trial (DESIGN §7): how the actual
// velocity direction wanders inside the control cone, drawn from the trial's generator —
// one policy and one mix for every world, event-driven (the model world) or stepped in time
// (the physics worlds).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "viscon/common/random.h"
#include "viscon/sim/velocity_policy.h"

namespace viscon {

/// A velocity policy drawn for one motion with commanded unit direction v̂* and cone θ.
/// The mix (each a cone coordinate s ∈ [−1, 1], direction R(s θ) v̂*; `scale` is the time
/// over which motions happen, the bounds' diagonal over the speed):
/// - 15 %: a constant direction, s uniform in [−1, 1];
/// - 20 %: a cone extreme, s = ±1 (each with probability ½);
/// - 25 %: switching between the extremes, starting at ±1, at 1–4 times uniform in
///   (0, scale);
/// - 25 %: random piecewise-constant, s uniform, for durations exponential with a mean
///   log-uniform in [0.5 %, 50 %] of scale (from a generator of its own, restarted by
///   reset(), so every run of the motion repeats);
/// - 15 %: reactive: at every contact the cone direction nearest the inward normal of what
///   is touched (it sticks wherever sticking is possible), in free space the extreme ±1.
/// Allocation-free. Event-driven worlds use it as a VelocityPolicy; worlds stepped in time
/// call reset() and then coordinateAt() at non-decreasing times.
class ConePolicy final : public VelocityPolicy {
 public:
  enum Kind {
    kConstant,   ///< one direction s throughout (s = ±1: a cone extreme)
    kSwitching,  ///< between the extremes, starting at s, at up to 4 random times
    kRandom,     ///< random piecewise-constant
    kPush,       ///< reactive: the cone direction nearest the contact's inward normal
  };
  /// Draws a policy from `rng` (a fixed number of draws per kind, so later draws of the
  /// trial stay in place). `v`: the commanded unit direction; `theta`: the cone half-angle,
  /// radians.
  ConePolicy(SplitMix64& rng, const Vec2& v, double theta, double scale);

  void reset() override;
  /// PolicyEvent::inward gives the reactive kind what is touched.
  double choose(const PolicyEvent& event) override;
  double nextSwitch(double time) override;
  std::string describe() const override;

  /// The cone coordinate s in force at `time` since the motion's start, touching something
  /// whose inward normal (unit, into the obstacle) is `inward` (zero: in free space). Call
  /// after reset(), at non-decreasing times.
  double coordinateAt(double time, const Vec2& inward = Vec2::Zero());
  /// The last scheduled change of direction: the last switch time (kSwitching), +∞
  /// (kRandom: it never ends), 0 (constant and reactive kinds: none scheduled).
  double lastScheduledSwitch() const;
  /// Time since the scheduled direction last changed at `time` (the start counts as a
  /// change; the reactive kind's answers to contacts do not).
  double sinceChange(double time);

  Kind kind() const { return kind_; }
  double theta() const { return theta_; }

 private:
  void advanceTo(double time);

  Vec2 v_;
  double theta_;
  Kind kind_ = kConstant;
  double s_ = 0.0;
  std::array<double, 4> times_{};
  int switches_ = 0;
  // kRandom: the piece [start_, end_) with value value_, drawn from a generator restarted
  // at reset() from seed_.
  std::uint64_t seed_ = 0;
  double mean_ = 1.0;
  SplitMix64 rng_{0};
  double value_ = 0.0, start_ = 0.0, end_ = 0.0;
};

}  // namespace viscon
