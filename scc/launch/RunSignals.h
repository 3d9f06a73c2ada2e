#pragma once
// SIGINT, SIGTERM, SIGHUP (the terminal or ssh session closed) and SIGQUIT for `scc run`, in
// every phase of it. One thread waits for them from the start. While the chart runs, a signal
// (or the --timeout-ms deadline) stops it cleanly: onBreak runs, the result is printed. Before
// that (reading the groups, starting offerers, waiting for components, opening a FIFO as the
// trace) and after it (writing the result to a FIFO) nothing is left to break: the process
// says where it was, kills the offerers it started and exits 3, at once.
#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "scc/runtime/Statechart.h"

namespace scc::launch {

class RunSignals {
 public:
  // Blocks the signals in the calling thread, so construct it before any other thread exists:
  // every later thread inherits the mask.
  RunSignals();
  ~RunSignals();
  RunSignals(const RunSignals&) = delete;
  RunSignals& operator=(const RunSignals&) = delete;

  // What the run does now ("starting the offerers"), for the message if a signal ends it.
  void phase(std::string what);
  // From now until release(), a signal or `deadline` stops `chart`.
  void watch(runtime::Statechart& chart,
             std::optional<std::chrono::steady_clock::time_point> deadline);
  void release();
  // How long the run has been paused at breakpoints (Breakpoints::pausedFor): the deadline
  // moves on by it, so that paused time does not count. Set before watch().
  void setPausedFor(std::function<std::chrono::steady_clock::duration()> pausedFor);

 private:
  void loop();
  void wake();

  sigset_t signals_{};
  std::mutex mutex_;
  std::string phase_ = "reading the groups";
  runtime::Statechart* chart_ = nullptr;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  bool ran_ = false;  // the chart ran (and was released)
  std::function<std::chrono::steady_clock::duration()> pausedFor_;
  bool quit_ = false;
  std::thread thread_;
};

// `ms` from now, saturated at a century: steady_clock counts nanoseconds in 64 bits, and
// --timeout-ms 9.2e12 and more would overflow into a deadline in the past.
std::chrono::steady_clock::time_point deadlineAfter(long ms);

}  // namespace scc::launch
