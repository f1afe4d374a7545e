// `viscon demo`: for now the paper's Fig. 1 situation.
#pragma once

#include <string>

namespace viscon::app {

/// Builds a camera and an object edge, projects the edge (eq. 1), samples its visual
/// constraint surface S(tau, lambda) (eq. 2), checks that every sample projects onto the
/// edge's image, prints the samples and writes `out_dir`/fig1.svg. Returns the exit status.
int runFig1Demo(const std::string& out_dir, bool quiet);

}  // namespace viscon::app
