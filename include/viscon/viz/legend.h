// Entries of a picture's legend.
#pragma once

#include <string>

#include "viscon/viz/style.h"

namespace viscon {

/// How a legend entry shows its style.
enum class LegendSymbol {
  kSwatch,  ///< a small filled rectangle (regions)
  kLine,    ///< a short line segment (curves, rays, edges)
  kDot,     ///< a small disc (points)
};

/// One line of the legend: a symbol painted in `style` and a label.
struct LegendEntry {
  std::string label;
  Style style;
  LegendSymbol symbol = LegendSymbol::kSwatch;
};

}  // namespace viscon
