// Choosing the length of a picture's scale bar.
#pragma once

#include <string>

namespace viscon {

/// A round length for a scale bar: the largest number of the form m · 10^k (m in {1, 2, 5},
/// k an integer) in [min_fraction · width, max_fraction · width], metres. When the interval
/// holds none (it is narrower than a factor 2.5), the round number nearest to its geometric
/// middle (in log scale). `width` > 0 metres (e.g. the width of the drawn world) and
/// 0 < min_fraction <= max_fraction; InputError otherwise.
double roundScaleLength(double width, double min_fraction = 0.1, double max_fraction = 0.25);

/// A scale-bar label for `metres` > 0 with at most 3 significant digits: metres from
/// 0.1 m up ("0.5 m", "2 m"), millimetres below ("20 mm"), micrometres below 1 mm
/// ("5 µm"), kilometres from 1000 m ("2 km"). InputError unless finite and > 0.
std::string formatLength(double metres);

}  // namespace viscon
