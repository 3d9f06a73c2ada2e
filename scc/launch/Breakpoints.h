#pragma once
// scc run --break STATE[,...] and the monitor page's breakpoints: the run pauses before it
// enters a matching state (a path as in the trace, "Top/Sub/Leaf", or its last part "Leaf"),
// says where it is and what inputs the state would get, and goes on (or steps to the next
// entry, whatever its state) when told, from the terminal or the page. While it is paused the
// statechart clock stands still (timeouts, the Wait state, run() deadlines; with a simulated
// robot the simulation itself, whose time that clock is) and so does --timeout-ms's deadline:
// paused time counts against nothing.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "scc/runtime/EntryHook.h"

namespace scc::launch {

class Breakpoints : public runtime::EntryHook {
 public:
  struct Listener {
    // Paused before `path`, whose inputs would be `inputs` (a JSON object); called from the
    // entering thread, which waits after it returns.
    std::function<void(const std::string& path, const std::string& inputs)> paused;
    // The run goes on (every held entry let go).
    std::function<void()> resumed;
    // With Time::External: the time source is to stand still (true) or go on (false). Called
    // once as the first entry is held and once as the last is let go (also when the run is
    // stopped while paused), under the breakpoints' lock: it must not call back into them.
    std::function<void(bool stand)> time;
  };
  enum class Time {
    Wall,      // installs a pausable wall clock as the statechart clock (StatechartClock.h)
    External,  // the statechart clock is another's (a simulated robot's): Listener::time
  };
  // With Time::Wall the destructor restores the plain wall clock.
  explicit Breakpoints(std::vector<std::string> states, Time time = Time::Wall);
  ~Breakpoints() override;
  Breakpoints(const Breakpoints&) = delete;
  Breakpoints& operator=(const Breakpoints&) = delete;

  void setListener(Listener listener);

  void beforeEnter(const runtime::Instance& i) override;
  void release() override;

  void resume();                          // go on
  void step();                            // go on, and pause before the next state entered
  void toggle(const std::string& state);  // a breakpoint set or taken away (the page)
  [[nodiscard]] std::vector<std::string> states() const;
  // How long the run has been paused in all (for --timeout-ms).
  [[nodiscard]] std::chrono::steady_clock::duration pausedFor() const;
  [[nodiscard]] bool isPaused() const;

 private:
  [[nodiscard]] bool matches(const std::string& path) const;
  std::chrono::nanoseconds clockNow() const;

  // Whether any entry may pause (a breakpoint set, or a step asked): read without the lock on
  // every entry, so that a run with none pays one load per state.
  std::atomic<bool> armed_{false};
  Time time_;
  void updateArmed() { armed_.store(!released_ && (stepping_ || !states_.empty())); }
  mutable std::mutex mutex_;
  std::condition_variable go_;
  std::set<std::string> states_;
  Listener listener_;
  bool stepping_ = false;
  bool released_ = false;
  bool paused_ = false;
  int held_ = 0;               // entries held now
  std::uint64_t resumes_ = 0;  // a resume() wakes the pause it was meant for only
  std::chrono::steady_clock::time_point pausedAt_;
  std::chrono::steady_clock::duration pausedTotal_{0};
};

// "A,B" and repeated options into one list; empty parts dropped.
std::vector<std::string> splitBreakStates(const std::vector<std::string>& options);

}  // namespace scc::launch
