#include "viscon/viz/scale_bar.h"

#include <cmath>
#include <cstdio>

#include "viscon/common/error.h"

namespace viscon {

namespace {

// The round numbers m · 10^k, m in {1, 2, 5}, indexed by n = 3k + (0, 1, 2).
double roundNumber(long n) {
  static constexpr double kMantissa[] = {1, 2, 5};
  const long k = (n >= 0) ? n / 3 : -((-n + 2) / 3);
  return kMantissa[n - 3 * k] * std::pow(10.0, double(k));
}

// Largest n with roundNumber(n) <= x (x > 0).
long floorIndex(double x) {
  long n = 3 * long(std::floor(std::log10(x)));
  // Correct for log10 rounding near powers of ten, then walk up through 2 and 5.
  while (roundNumber(n) > x) --n;
  while (roundNumber(n + 1) <= x) ++n;
  return n;
}

}  // namespace

double roundScaleLength(double width, double min_fraction, double max_fraction) {
  if (!std::isfinite(width) || !(width > 0) || !std::isfinite(min_fraction) ||
      !std::isfinite(max_fraction) || !(min_fraction > 0) || !(min_fraction <= max_fraction))
    throw InputError("scale bar: expected width > 0 and 0 < min_fraction <= max_fraction");
  const double lo = min_fraction * width, hi = max_fraction * width;
  const long n = floorIndex(hi);
  if (roundNumber(n) >= lo) return roundNumber(n);
  // No round number in [lo, hi]: the one nearest the interval's middle in log scale.
  const double mid = std::sqrt(lo * hi);
  const double below = roundNumber(n), above = roundNumber(n + 1);
  return (std::log(mid / below) <= std::log(above / mid)) ? below : above;
}

std::string formatLength(double metres) {
  if (!std::isfinite(metres) || !(metres > 0))
    throw InputError("scale bar: a length must be finite and > 0");
  double value = metres;
  const char* unit = "m";
  if (metres >= 1000) {
    value = metres / 1000;
    unit = "km";
  } else if (metres < 1e-3) {
    value = metres * 1e6;
    unit = "\u00b5m";
  } else if (metres < 0.1) {
    value = metres * 1e3;
    unit = "mm";
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g %s", value, unit);
  return buf;
}

}  // namespace viscon
