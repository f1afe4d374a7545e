// Progress of a long command on stderr: a bar redrawn in place when stderr is a terminal,
// one plain line per phase otherwise (logs, CI), nothing when quiet.
#pragma once

#include <chrono>
#include <string>

namespace viscon::app {

class PhaseProgress {
 public:
  /// `quiet`: print nothing. Whether stderr is a terminal is read once, here.
  explicit PhaseProgress(bool quiet);

  /// Starts a phase called `name` (e.g. "plan fig3, vision + force").
  void begin(const std::string& name);
  /// Terminal only: redraws the bar at `fraction` in [0, 1] with a short `detail`.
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
};

}  // namespace viscon::app
