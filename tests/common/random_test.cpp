// The trial generator: the published SplitMix64 stream, and distributions checked against
// their closed-form moments.
#include "viscon/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace viscon {
namespace {

TEST(SplitMix64, MatchesTheReferenceStream) {
  // Reference values of SplitMix64 seeded with 1234567 (the generator's published C code).
  SplitMix64 g(1234567);
  EXPECT_EQ(g.next(), 6457827717110365317ULL);
  EXPECT_EQ(g.next(), 3203168211198807973ULL);
  EXPECT_EQ(g.next(), 9817491932198370423ULL);
}

TEST(SplitMix64, UniformAndDiscHaveTheirMoments) {
  SplitMix64 g(7);
  const int n = 200000;
  double sum = 0, sum2 = 0, r2 = 0, rim = 0, sym = 0, ext = 0;
  for (int i = 0; i < n; ++i) {
    const double u = g.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const Vec2 p = g.inDisc(2.0, 0.25);
    ASSERT_LE(p.norm(), 2.0 + 1e-12);
    r2 += p.squaredNorm();
    rim += std::abs(p.norm() - 2.0) < 1e-12;
    const double s = g.symmetric(3.0, 0.5);
    ASSERT_LE(std::abs(s), 3.0);
    sym += s;
    ext += std::abs(std::abs(s) - 3.0) < 1e-12;
  }
  const double se = 4.0 / std::sqrt(double(n));  // a generous bound of 4 standard errors
  EXPECT_NEAR(sum / n, 0.5, se * std::sqrt(1.0 / 12));
  EXPECT_NEAR(sum2 / n, 1.0 / 3, se * 0.3);
  // E|p|² = 0.25·4 + 0.75·(r²/2) = 1 + 1.5 = 2.5; the rim holds 25 %.
  EXPECT_NEAR(r2 / n, 2.5, se * 1.5);
  EXPECT_NEAR(rim / n, 0.25, se * 0.5);
  EXPECT_NEAR(sym / n, 0.0, se * 3.0);
  EXPECT_NEAR(ext / n, 0.5, se * 0.5);
}

TEST(SplitMix64, MixSeparatesTrialsAndSeeds) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 20; ++s)
    for (std::uint64_t t = 0; t < 500; ++t) seen.insert(mix(s, t));
  EXPECT_EQ(seen.size(), 20u * 500u);
  EXPECT_EQ(mix(3, 4), mix(3, 4));
  EXPECT_NE(mix(3, 4), mix(4, 3));
}

}  // namespace
}  // namespace viscon
