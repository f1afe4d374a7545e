#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace viscon::app {

namespace {
constexpr int kBarWidth = 30;
}

PhaseProgress::PhaseProgress(bool quiet)
    : quiet_(quiet), terminal_(!quiet && isatty(fileno(stderr)) != 0) {}

void PhaseProgress::begin(const std::string& name) {
  name_ = name;
  start_ = std::chrono::steady_clock::now();
  last_drawn_ = -1;
  if (quiet_) return;
  if (terminal_) {
    update(0.0);
  } else {
    std::fprintf(stderr, "viscon demo: %s ...\n", name_.c_str());
    std::fflush(stderr);
  }
}

void PhaseProgress::update(double fraction, const std::string& detail) {
  if (!terminal_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int permille = static_cast<int>(1000 * fraction);
  if (permille == last_drawn_ && detail.empty()) return;
  last_drawn_ = permille;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, ' ');
  // \x1b[K clears what a longer previous line left behind.
  std::fprintf(stderr, "\r  %-38.38s [%s] %3d%% %s\x1b[K", name_.c_str(), bar.c_str(),
               permille / 10, detail.c_str());
  std::fflush(stderr);
}

double PhaseProgress::end(const std::string& result) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (quiet_) return seconds;
  if (terminal_) {
    std::string bar(kBarWidth, '#');
    std::fprintf(stderr, "\r  %-38.38s [%s] %5.1f s  %s\x1b[K\n", name_.c_str(), bar.c_str(),
                 seconds, result.c_str());
  } else {
    std::fprintf(stderr, "viscon demo: %s: %s (%.1f s)\n", name_.c_str(), result.c_str(), seconds);
  }
  std::fflush(stderr);
  return seconds;
}

}  // namespace viscon::app
