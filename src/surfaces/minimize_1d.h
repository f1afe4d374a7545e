// Private: robust minimisation of a function of one variable over an interval, for
// nearest-point queries on curved surfaces.
#pragma once

#include <cmath>
#include <vector>

namespace viscon::detail {

/// The argument and value of a minimum.
struct Minimum1d {
  double t = 0;
  double f = 0;
};

/// Golden-section search for a minimum of f on [lo, hi]; returns the best point seen.
template <class F>
Minimum1d goldenSection(const F& f, double lo, double hi, int iterations = 90) {
  constexpr double kInvPhi = 0.6180339887498949;
  double a = lo, b = hi;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = f(c), fd = f(d);
  Minimum1d best = fc < fd ? Minimum1d{c, fc} : Minimum1d{d, fd};
  for (int i = 0; i < iterations && b - a > 1e-15 * (std::abs(a) + std::abs(b) + 1e-300); ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = f(c);
      if (fc < best.f) best = {c, fc};
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = f(d);
      if (fd < best.f) best = {d, fd};
    }
  }
  return best;
}

/// Global minimum of f on [lo, hi] for a function with finitely many local minima:
/// `samples` + 1 equally spaced samples, then golden-section refinement around every
/// sampled local minimum. Exact at the interval ends.
template <class F>
Minimum1d minimizeSampled(const F& f, double lo, double hi, int samples) {
  std::vector<double> values(static_cast<std::size_t>(samples) + 1);
  const double step = (hi - lo) / samples;
  auto at = [&](int i) { return i == samples ? hi : lo + i * step; };
  for (int i = 0; i <= samples; ++i) values[i] = f(at(i));
  Minimum1d best{lo, values[0]};
  for (int i = 0; i <= samples; ++i) {
    if (values[i] < best.f) best = {at(i), values[i]};
    const bool left_ok = i == 0 || values[i] <= values[i - 1];
    const bool right_ok = i == samples || values[i] <= values[i + 1];
    if (!left_ok || !right_ok) continue;
    const Minimum1d m = goldenSection(f, at(i > 0 ? i - 1 : 0), at(i < samples ? i + 1 : i));
    if (m.f < best.f) best = m;
  }
  return best;
}

}  // namespace viscon::detail
