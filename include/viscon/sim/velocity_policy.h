// Velocity policies: how the actual velocity direction wanders inside the control cone
// during one motion in the model world (DESIGN §7).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "viscon/common/types.h"

namespace viscon {

/// Why and where the model world asks a policy for a direction (a decision point).
struct PolicyEvent {
  enum Kind {
    kStart,   ///< t = 0, at the start position
    kSwitch,  ///< a time the policy asked for through nextSwitch()
    kTouch,   ///< the point has just reached the free-space boundary from free space
    kCorner,  ///< the point has just slid into a vertex at the end of an edge
  };
  Kind kind = kStart;
  double time = 0.0;  ///< time of the decision (unit speed: time = free path length)
  Vec2 position = Vec2::Zero();
  /// The edge touched (ModelWorld::edges() index; at a vertex the one ending there), −1 in
  /// free space, and at a vertex the edge starting there (else −1): Contact's fields.
  int edge = -1;
  int next_edge = -1;
  /// The inward normal of what is touched (ModelWorld::inwardNormal of that contact; zero in
  /// free space): the direction a reactive policy pushes toward.
  Vec2 inward = Vec2::Zero();
  int decision = 0;  ///< number of decisions made before this one in the run
};

/// The direction of the actual velocity over one run, piecewise constant in time.
///
/// A policy answers with a cone coordinate s ∈ [−1, 1]: the direction is d = R(s θ) v̂*,
/// so s = +1 is the left extreme d_left = R(+θ) v̂*, s = −1 the right extreme, s = 0 the
/// commanded direction (θ, v̂* from the MotionModel; the policy need not know them). The
/// world calls reset() once before each run, then choose() at every decision point (start,
/// switch times, contact events: PolicyEvent) and nextSwitch() right after every choose().
/// The answer of choose() holds from event.time until the next decision. A policy must be
/// deterministic given the sequence of events since reset(), so that runs repeat.
class VelocityPolicy {
 public:
  virtual ~VelocityPolicy() = default;
  /// Starts a new run (t = 0).
  virtual void reset() {}
  /// The cone coordinate s ∈ [−1, 1] to use from event.time on.
  virtual double choose(const PolicyEvent& event) = 0;
  /// The first time strictly after `time` at which the policy wants to choose again
  /// (a kSwitch decision), or +∞. Called with the time of the last choose().
  virtual double nextSwitch(double time) = 0;
  /// One line naming the policy and its parameters (enough to rebuild it).
  virtual std::string describe() const = 0;
};

/// The same direction throughout: s fixed (−1 and +1 are the cone extremes).
class ConstantPolicy final : public VelocityPolicy {
 public:
  /// Throws InputError unless s ∈ [−1, 1].
  explicit ConstantPolicy(double s);
  double choose(const PolicyEvent&) override { return s_; }
  double nextSwitch(double) override;
  std::string describe() const override;

 private:
  double s_;
};

/// Alternates between two directions at given times: `first` on [0, t_1), `second` on
/// [t_1, t_2), `first` again on [t_2, t_3), … (right-continuous).
class SwitchingPolicy final : public VelocityPolicy {
 public:
  /// Throws InputError unless first, second ∈ [−1, 1] and the switch times are finite,
  /// > 0 and strictly increasing.
  SwitchingPolicy(double first, double second, std::vector<double> switch_times);
  double choose(const PolicyEvent& event) override;
  double nextSwitch(double time) override;
  std::string describe() const override;

 private:
  double first_, second_;
  std::vector<double> times_;
};

/// Random piecewise-constant directions: s uniform in [−1, 1] (α uniform in [−θ, θ]) held
/// for exponentially distributed durations of mean `mean_duration`, drawn from a
/// std::mt19937_64 seeded with `seed`. reset() restarts the generator, so every run with the
/// same seed is the same; setSeed() picks another sequence.
class RandomPolicy final : public VelocityPolicy {
 public:
  /// Throws InputError unless mean_duration is finite and > 0.
  RandomPolicy(std::uint64_t seed, double mean_duration);
  void setSeed(std::uint64_t seed);
  void reset() override;
  double choose(const PolicyEvent& event) override;
  double nextSwitch(double time) override;
  std::string describe() const override;

 private:
  void advanceTo(double time);
  std::uint64_t seed_;
  double mean_;
  std::mt19937_64 rng_;
  double value_ = 0.0;  // s of the current piece, which ends at end_
  double end_ = 0.0;
};

/// Event-reactive: a callback chooses s at every decision point (it sees the event kind,
/// position and edge), and the policy also asks to decide at fixed `switch_times`
/// (finite, > 0, strictly increasing; may be empty). For adversarial search.
class ReactivePolicy final : public VelocityPolicy {
 public:
  using Chooser = std::function<double(const PolicyEvent&)>;
  /// Throws InputError if `chooser` is empty or the switch times are invalid. The callback
  /// must return s ∈ [−1, 1] (the world throws InputError otherwise).
  ReactivePolicy(Chooser chooser, std::vector<double> switch_times = {},
                 std::string name = "reactive");
  double choose(const PolicyEvent& event) override { return chooser_(event); }
  double nextSwitch(double time) override;
  std::string describe() const override { return name_; }

 private:
  Chooser chooser_;
  std::vector<double> times_;
  std::string name_;
};

/// Event-reactive from a list: decision k of a run (k = 0 at the start, then one per
/// switch time and contact event, PolicyEvent::decision) uses choices[k], and the last
/// choice once the list is exhausted. `decisions()` counts the decisions of the last run.
class ChoiceSequencePolicy final : public VelocityPolicy {
 public:
  /// Throws InputError unless `choices` is non-empty with every value in [−1, 1] and the
  /// switch times are finite, > 0 and strictly increasing.
  explicit ChoiceSequencePolicy(std::vector<double> choices, std::vector<double> switch_times = {});
  void reset() override { decisions_ = 0; }
  double choose(const PolicyEvent& event) override;
  double nextSwitch(double time) override;
  std::string describe() const override;
  int decisions() const { return decisions_; }

 private:
  std::vector<double> choices_;
  std::vector<double> times_;
  int decisions_ = 0;
};

/// The cone coordinate s ∈ [−1, 1] of the direction inside the cone θ around the unit
/// direction `v` nearest to `target` (θ = 0: 0): the angle from v to target over θ,
/// clamped. A reactive policy pushing toward an inward normal answers this.
double coneCoordinateToward(const Vec2& v, double theta, const Vec2& target);

/// The first of the strictly increasing `times` that is > time, or +∞.
double nextTimeAfter(const std::vector<double>& times, double time);

}  // namespace viscon
