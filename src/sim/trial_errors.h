// Internal: the random errors of one Monte Carlo trial — a small counter-based generator
// and the noisy force sensor (the velocity policies drawn inside the control cone are
// viscon/sim/cone_policy.h's, shared with the physics worlds).
#pragma once

#include <cstdint>

#include "viscon/common/random.h"
#include "viscon/sim/model_world.h"

namespace viscon::sim_detail {

// The trial generator (viscon/common/random.h).
using viscon::mix;
using viscon::SplitMix64;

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
