#include "viscon/common/random.h"

#include <cmath>
#include <numbers>

namespace viscon {

Vec2 SplitMix64::inDisc(double r, double rim) {
  const double angle = uniform(0.0, 2.0 * std::numbers::pi);
  const double radius = uniform() < rim ? r : r * std::sqrt(uniform());
  return radius * Vec2(std::cos(angle), std::sin(angle));
}

double SplitMix64::symmetric(double r, double extreme) {
  if (uniform() < extreme) return uniform() < 0.5 ? -r : r;
  return uniform(-r, r);
}

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  SplitMix64 g(a ^ (0x632be59bd9b4e019ULL * (b + 1)));
  g.next();
  return g.next() ^ SplitMix64(b).next();
}

}  // namespace viscon
