#include "scc/launch/RunSignals.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "scc/support/ExitStatus.h"
#include "scc/wire/OffererLauncher.h"

namespace scc::launch {
namespace {

// The next of `signals`, or 0 once `deadline` has passed.
int waitForSignal(const sigset_t& signals,
                  std::optional<std::chrono::steady_clock::time_point> deadline) {
  while (true) {
    if (!deadline) {
      int sig = 0;
      if (sigwait(&signals, &sig) == 0) return sig;
      continue;
    }
    auto left = *deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return 0;
    auto secs = std::chrono::duration_cast<std::chrono::seconds>(left);
    timespec ts{static_cast<time_t>(secs.count()),
                static_cast<long>(
                    std::chrono::duration_cast<std::chrono::nanoseconds>(left - secs).count())};
    int sig = sigtimedwait(&signals, nullptr, &ts);
    if (sig > 0) return sig;
    if (errno == EAGAIN) return 0;
    // EINTR: go on waiting for what is left
  }
}

}  // namespace

std::chrono::steady_clock::time_point deadlineAfter(long ms) {
  constexpr long kMaxMs = 1000L * 3600 * 24 * 365 * 100;
  return std::chrono::steady_clock::now() + std::chrono::milliseconds(std::min(ms, kMaxMs));
}

RunSignals::RunSignals() {
  sigemptyset(&signals_);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1})
    sigaddset(&signals_, s);
  pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
  thread_ = std::thread([this] { loop(); });
}

RunSignals::~RunSignals() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake();
  thread_.join();
}

void RunSignals::phase(std::string what) {
  std::lock_guard lock(mutex_);
  phase_ = std::move(what);
}

void RunSignals::watch(runtime::Statechart& chart,
                       std::optional<std::chrono::steady_clock::time_point> deadline) {
  {
    std::lock_guard lock(mutex_);
    chart_ = &chart;
    deadline_ = deadline;
  }
  wake();  // to wait for the deadline from now on
}

void RunSignals::release() {
  {
    std::lock_guard lock(mutex_);
    chart_ = nullptr;
    deadline_.reset();
    ran_ = true;
    phase_ = "finishing the run";
  }
  wake();
}

void RunSignals::setPausedFor(std::function<std::chrono::steady_clock::duration()> pausedFor) {
  std::lock_guard lock(mutex_);
  pausedFor_ = std::move(pausedFor);
}

// SIGUSR1 is ours: it makes the thread look at the state again.
void RunSignals::wake() {
  pthread_kill(thread_.native_handle(), SIGUSR1);
}

void RunSignals::loop() {
  while (true) {
    std::optional<std::chrono::steady_clock::time_point> deadline;
    {
      std::lock_guard lock(mutex_);
      if (quit_) return;
      deadline = deadline_;
      // Breakpoints' paused time does not count (Breakpoints takes no lock of ours).
      if (deadline && pausedFor_) *deadline += pausedFor_();
    }
    int sig = waitForSignal(signals_, deadline);
    std::lock_guard lock(mutex_);
    if (quit_) return;
    if (sig == SIGUSR1) continue;
    // A pause began while we waited: the deadline has moved on.
    if (sig == 0 && deadline_ && pausedFor_ &&
        std::chrono::steady_clock::now() < *deadline_ + pausedFor_()) {
      continue;
    }
    if (chart_ != nullptr) {
      chart_->stop(sig == 0 ? runtime::RunResult::Outcome::TimedOut
                            : runtime::RunResult::Outcome::Stopped);
      deadline_.reset();  // stopped once; a second signal while it winds down changes nothing
      continue;
    }
    if (sig == 0) {
      deadline_.reset();
      continue;
    }
    // Nothing runs that a stop could break: say where we were and end now. The offerers die
    // with us (PR_SET_PDEATHSIG), and those behind a wrapper with their process groups.
    const char* name = sigabbrev_np(sig);
    std::cerr << "scc run: stopped by SIG" << (name != nullptr ? name : "?") << " while " << phase_
              << (ran_ ? "" : "; no state ran") << '\n';
    std::cerr.flush();
    wire::OffererLauncher::killEveryOfferer();
    _exit(kExitRunFailed);
  }
}

}  // namespace scc::launch
