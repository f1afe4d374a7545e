#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "interrupt.h"

namespace viscon::app {

namespace {

constexpr int kBarWidth = 30;
constexpr double kLineEvery_s = 5.0;  // progress lines when stderr is not a terminal

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string duration(double s) {
  char buf[64];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", int(s / 60), int(s) % 60);
  else if (s < 360000)
    std::snprintf(buf, sizeof buf, "%d h %02d min", int(s / 3600), int(s / 60) % 60);
  else
    return "more than 100 h";
  return buf;
}

}  // namespace

std::string etaText(double elapsed_s, double fraction) {
  // Any work done after half a second gives an estimate, however early (a run of 10^8
  // trials may be at 0.02 % after its first 5 s).
  if (!(fraction > 0.0) || !(elapsed_s > 0.5) || fraction >= 1.0) return "";
  return "about " + duration(elapsed_s * (1.0 - fraction) / fraction) + " left";
}

CountProgress::CountProgress(std::string label, bool quiet, double every_s)
    : label_(std::move(label)),
      quiet_(quiet),
      terminal_(!quiet && isatty(fileno(stderr)) != 0),
      every_s_(every_s),
      start_(std::chrono::steady_clock::now()) {}

void CountProgress::operator()(std::size_t done, std::size_t total) {
  if (quiet_) return;
  const double f = total ? double(done) / double(total) : 1.0;
  if (terminal_) {
    const int filled = static_cast<int>(f * kBarWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarWidth, ' ');
    std::fprintf(stderr, "\r  [%s] %3d%% %zu/%zu %s %s\x1b[K", bar.c_str(),
                 static_cast<int>(100.0 * f), done, total, label_.c_str(),
                 etaText(secondsSince(start_), f).c_str());
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
    return;
  }
  const double t = secondsSince(start_);
  if (done == total || t - last_line_s_ < every_s_) return;
  last_line_s_ = t;
  std::fprintf(stderr, "viscon: %zu/%zu %s (%.1f %%) in %s, %s\n", done, total, label_.c_str(),
               100.0 * f, duration(t).c_str(), etaText(t, f).c_str());
  std::fflush(stderr);
}

PhaseProgress::PhaseProgress(bool quiet)
    : quiet_(quiet), terminal_(!quiet && isatty(fileno(stderr)) != 0) {}

void PhaseProgress::begin(const std::string& name) {
  name_ = name;
  setActivity("running the demo's phase '" + name + "'");
  start_ = std::chrono::steady_clock::now();
  last_drawn_ = -1;
  last_line_s_ = 0.0;
  if (quiet_) return;
  if (terminal_) {
    update(0.0);
  } else {
    std::fprintf(stderr, "viscon demo: %s ...\n", name_.c_str());
    std::fflush(stderr);
  }
}

void PhaseProgress::update(double fraction, const std::string& detail) {
  if (quiet_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (!terminal_) {
    const double t = secondsSince(start_);
    if (t - last_line_s_ < kLineEvery_s) return;
    last_line_s_ = t;
    std::fprintf(stderr, "viscon demo: %s: %.0f %% %s, %s %s\n", name_.c_str(), 100 * fraction,
                 detail.c_str(), duration(t).c_str(), etaText(t, fraction).c_str());
    std::fflush(stderr);
    return;
  }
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
