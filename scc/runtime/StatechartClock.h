#pragma once
// The clock that statechart timeouts run on: the TimerService (ext Timeout, setTimeoutEvent, the
// Wait state) and user code's run() loops (Deadline). Wall time (steady_clock) unless a program
// installs another source: `scc run` on the simulator installs the simulated time, so that a
// timeout of 300 ms means 300 ms of robot time at any --sim-speed (with `--sim-speed max` a
// wall-time timeout would say nothing about the robot).
//
// One clock per process, set before the charts start and reset after they end; timers scheduled
// before a change keep the deadline they got on the old clock.
#include <chrono>
#include <functional>

namespace scc::runtime {

using StatechartDuration = std::chrono::nanoseconds;

// Now on the statechart clock (any epoch; only differences mean something). Thread-safe.
StatechartDuration statechartNow();
// True while no source is installed (wall time).
bool statechartClockIsWall();
// Installs `source` (it must be thread-safe and never go backwards); an empty function restores
// wall time.
void setStatechartClock(std::function<StatechartDuration()> source);

// A deadline on the statechart clock for run() loops:
//   for (Deadline d(std::chrono::milliseconds(in.gettimeoutMs())); !d.passed();) { ... }
class Deadline {
 public:
  explicit Deadline(StatechartDuration after) : at_(statechartNow() + after) {}
  [[nodiscard]] bool passed() const { return statechartNow() >= at_; }

 private:
  StatechartDuration at_;
};

}  // namespace scc::runtime
