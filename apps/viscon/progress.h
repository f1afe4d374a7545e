// Progress of a long command on stderr: a bar redrawn in place when stderr is a terminal,
// one plain line per phase otherwise (logs, CI), nothing when quiet.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace viscon::app {

/// How long the rest of a run takes at its rate so far: "about 3 min 20 s left", or
/// "" while too little is done to tell.
std::string etaText(double elapsed_s, double fraction);

/// Progress of a counted run (e.g. Monte Carlo trials) on stderr: a bar redrawn in place
/// when stderr is a terminal; otherwise (logs, CI) a line with the count, the elapsed time
/// and an estimate of the time left every `every_s` seconds; nothing when quiet.
class CountProgress {
 public:
  CountProgress(std::string label, bool quiet, double every_s = 5.0);
  /// `done` of `total` units finished.
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool quiet_;
  bool terminal_;
  double every_s_;
  std::chrono::steady_clock::time_point start_;
  double last_line_s_ = 0.0;
};

class PhaseProgress {
 public:
  /// `quiet`: print nothing. Whether stderr is a terminal is read once, here.
  explicit PhaseProgress(bool quiet);

  /// Starts a phase called `name` (e.g. "plan fig3, vision + force").
  void begin(const std::string& name);
  /// Redraws the bar at `fraction` in [0, 1] with a short `detail` on a terminal; else
  /// prints a line with the detail and the time left every few seconds.
  void update(double fraction, const std::string& detail = {});
  /// Ends the phase with a one-line `result`; returns its wall time in seconds.
  double end(const std::string& result);

  bool terminal() const { return terminal_; }

 private:
  bool quiet_;
  bool terminal_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
  int last_drawn_ = -1;  // per mille of the last redraw, to limit output
  double last_line_s_ = 0.0;  // not a terminal: when the last progress line was printed
};

}  // namespace viscon::app
