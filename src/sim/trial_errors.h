// Internal: the random errors of one Monte Carlo trial — a small counter-based generator,
// the velocity policies drawn inside the control cone, and the noisy force sensor.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "viscon/common/random.h"
#include "viscon/sim/model_world.h"
#include "viscon/sim/velocity_policy.h"

namespace viscon::sim_detail {

// The trial generator (viscon/common/random.h).
using viscon::mix;
using viscon::SplitMix64;

/// The velocity policies a trial draws for one motion (DESIGN §7: random piecewise-constant,
/// cone extremes, a switching adversary), in one allocation-free class so that Monte Carlo
/// does not touch the heap per step.
class TrialPolicy final : public VelocityPolicy {
 public:
  enum Kind {
    kConstant,   ///< one direction s throughout (s = ±1: a cone extreme)
    kSwitching,  ///< between the extremes, starting at `s`, at up to 4 random times
    kRandom,     ///< random piecewise-constant: s uniform, exponential durations
    kPush,       ///< reactive: at every contact the cone direction nearest the inward
                 ///< normal (it sticks wherever sticking is possible), else the extreme s
  };
  /// Draws a policy for a motion in `world` with commanded unit direction `v` and cone θ;
  /// `scale` is the length (= time) over which motions happen (the bounds' diagonal).
  TrialPolicy(SplitMix64& rng, const ModelWorld& world, const Vec2& v, double theta, double scale);

  void reset() override;
  double choose(const PolicyEvent& event) override;
  double nextSwitch(double time) override;
  std::string describe() const override;
  Kind kind() const { return kind_; }

 private:
  void advanceTo(double time);

  const ModelWorld* world_;
  Vec2 v_;
  double theta_;
  Kind kind_ = kConstant;
  double s_ = 0.0;
  std::array<double, 4> times_{};
  int switches_ = 0;
  // kRandom: the piece [.., end_) with value value_, drawn from a generator restarted at
  // reset() from seed_.
  std::uint64_t seed_ = 0;
  double mean_ = 1.0;
  SplitMix64 rng_{0};
  double value_ = 0.0, end_ = 0.0;
};

/// The force sensor with error up to δ: the true normal of a vertex contact is drawn in the
/// cone of its two edge normals (often one of them), then rotated by an angle in [−δ, δ]
/// (often an extreme).
class TrialNormalSensor final : public NormalSensor {
 public:
  TrialNormalSensor(std::uint64_t seed, double delta) : seed_(seed), delta_(delta) {}
  void reset() override { rng_ = SplitMix64(seed_); }
  Vec2 sense(const Vec2& a, const Vec2& b) override;

 private:
  std::uint64_t seed_;
  double delta_;
  SplitMix64 rng_{0};
};

}  // namespace viscon::sim_detail
