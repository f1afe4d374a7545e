#include "interrupt.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "exit_codes.h"
#include "viscon/common/output_files.h"

namespace viscon::app {

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_checks{0};  // live StopAtChecks scopes
std::mutex g_mutex;            // guards g_activity
std::string g_activity = "starting";

sigset_t signalsWatched() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

const char* signalName(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
}

[[noreturn]] void stopNow(int sig) {
  // A commit in progress finishes first: then the outputs are complete, and we say so.
  const bool written = OutputFiles::discardAll() > 0;
  {
    const std::lock_guard lock(g_mutex);
    std::fprintf(stderr, "\nviscon: interrupted (%s) while %s; %s\n", signalName(sig),
                 g_activity.c_str(),
                 written ? "the outputs had been written" : "no output written");
  }
  std::fflush(stderr);
  std::_Exit(kExitInterrupted);
}

void receive() {
  const sigset_t set = signalsWatched();
  for (;;) {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) continue;
    const bool again = g_interrupted.exchange(true);
    if (again || g_checks.load() == 0) stopNow(sig);
    std::fprintf(stderr,
                 "\nviscon: interrupted (%s): stopping at the next check (again to stop at "
                 "once)\n",
                 signalName(sig));
    std::fflush(stderr);
  }
}

}  // namespace

void watchInterrupts() {
  const sigset_t set = signalsWatched();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  // A closed pipe on stdout (`viscon plan … | head -1`) makes writes fail instead of
  // killing the process between writing its temporaries and committing them.
  std::signal(SIGPIPE, SIG_IGN);
  std::thread(receive).detach();
}

bool interruptRequested() { return g_interrupted.load(); }

void setActivity(const std::string& activity) {
  const std::lock_guard lock(g_mutex);
  g_activity = activity;
}

struct Deadline::State {
  std::mutex mutex;
  std::condition_variable cancelled_cv;
  bool cancelled = false;
};

Deadline::Deadline(std::chrono::steady_clock::time_point deadline, int status, std::string why)
    : state_(std::make_shared<State>()) {
  thread_ = std::thread([state = state_, deadline, status, why = std::move(why)] {
    std::unique_lock lock(state->mutex);
    if (state->cancelled_cv.wait_until(lock, deadline, [&] { return state->cancelled; })) return;
    const bool written = OutputFiles::discardAll() > 0;
    {
      const std::lock_guard activity_lock(g_mutex);
      std::fprintf(stderr, "viscon: %s while %s; %s\n", why.c_str(), g_activity.c_str(),
                   written ? "the outputs had been written" : "no output written");
    }
    std::fflush(stderr);
    std::_Exit(status);
  });
}

Deadline::~Deadline() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->cancelled = true;
  }
  state_->cancelled_cv.notify_all();
  thread_.join();
}

StopAtChecks::StopAtChecks() { ++g_checks; }
StopAtChecks::~StopAtChecks() { --g_checks; }

}  // namespace viscon::app
