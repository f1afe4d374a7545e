// A small, fast, portable random generator for Monte Carlo trials: the same seed gives the
// same stream with any compiler and standard library (std::*_distribution does not).
#pragma once

#include <cstdint>

#include "viscon/common/types.h"

namespace viscon {

/// SplitMix64 (Steele, Lea, Flood 2014): one 64-bit state, statistically strong enough for
/// Monte Carlo, trivially seeded and copied (a trial's whole stream is its seed).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in the closed disc of radius r, or on its circle with probability `rim`.
  Vec2 inDisc(double r, double rim = 0.0);
  /// Uniform in [−r, r], or one of ±r with probability `extreme`.
  double symmetric(double r, double extreme = 0.0);

 private:
  std::uint64_t state_;
};

/// A well-mixed 64-bit hash of (a, b): trial i of a run seeded s uses mix(s, i).
std::uint64_t mix(std::uint64_t a, std::uint64_t b);

}  // namespace viscon
