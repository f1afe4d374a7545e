// SIGINT (Ctrl-C), SIGTERM and SIGHUP for every command (docs/CLI.md, exit status 130);
// SIGPIPE is ignored (a write to a closed pipe fails instead).
//
// A signal never kills viscon mid-write: a thread of its own receives it. By default it
// ends the process at once: the pending output files are removed (OutputFiles), a line
// says what the command was doing, and the exit status is 130. Inside a StopAtChecks
// scope (a command that can stop between pieces of work, such as Monte Carlo trials) it
// only sets interruptRequested(); the command stops at its next check, prints what it
// did and returns 130. A second signal always ends the process at once.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace viscon::app {

/// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread and every thread started after
/// it, and starts the thread that receives them. Call first in main, before any other thread.
void watchInterrupts();

/// Whether SIGINT, SIGTERM or SIGHUP has arrived.
bool interruptRequested();

/// What the command is doing, for the line printed when a signal ends it at once
/// ("planning fig3: level 2, 140 backprojections so far"). Thread-safe.
void setActivity(const std::string& activity);

/// While alive, ends the process once `deadline` passes — the pending output files
/// removed, a line "viscon: <why> while <activity>; no output written", exit status
/// `status` — for work that has no stopping point of its own (reading a scene, building
/// its configuration space). Destroying it first cancels it.
class Deadline {
 public:
  Deadline(std::chrono::steady_clock::time_point deadline, int status, std::string why);
  ~Deadline();
  Deadline(const Deadline&) = delete;
  Deadline& operator=(const Deadline&) = delete;

 private:
  struct State;
  std::shared_ptr<State> state_;
  std::thread thread_;
};

/// While alive, a first signal only sets interruptRequested().
class StopAtChecks {
 public:
  StopAtChecks();
  ~StopAtChecks();
  StopAtChecks(const StopAtChecks&) = delete;
  StopAtChecks& operator=(const StopAtChecks&) = delete;
};

}  // namespace viscon::app
