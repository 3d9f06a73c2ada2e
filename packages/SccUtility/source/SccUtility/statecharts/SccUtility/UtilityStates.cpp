// The behaviour of the SccUtility group (FORMAT.md "The utility group"): states with behaviour
// for charts built only from XML. Written against the plain runtime API, like any user plugin.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>
#include <unistd.h>

#include "scc/runtime/Plugin.h"
#include "scc/runtime/UserState.h"

namespace SccUtility {

using scc::runtime::UserState;

// Success after durationMs milliseconds; a timer, not a thread.
class Wait : public UserState {
public:
  void onEnter() override {
    int ms = getInput<int>("durationMs");
    if (ms < 0) throw std::invalid_argument("durationMs must not be negative, got " + std::to_string(ms));
    setTimeoutEvent(ms, "Success");
  }
};

// value + 1 to the output; Continue while it is below max, then MaxReached.
class Counter : public UserState {
public:
  void onEnter() override {
    int next = getInput<int>("value") + 1;
    setOutput("value", next);
    sendEvent(next < getInput<int>("max") ? "Continue" : "MaxReached");
  }
};

class Compare : public UserState {
public:
  void onEnter() override {
    double a = getInput<double>("a");
    double b = getInput<double>("b");
    sendEvent(a < b ? "Less" : (a > b ? "Greater" : "Equal"));
  }
};

class Fail : public UserState {
public:
  void onEnter() override { fail(getInput<std::string>("reason")); }
};

// Ends the process after afterMs: for testing crash recovery of remote states.
class Crash : public UserState {
public:
  void onEnter() override {
    mode_ = getInput<std::string>("mode");
    if (mode_ != "segfault" && mode_ != "abort" && mode_ != "exit") {
      throw std::invalid_argument("mode must be segfault, abort or exit, got '" + mode_ + "'");
    }
    afterMs_ = getInput<int>("afterMs");
  }
  void run() override {
    auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(afterMs_);
    while (std::chrono::steady_clock::now() < until) {
      if (isRunningTaskStopped()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (mode_ == "segfault") std::raise(SIGSEGV);
    if (mode_ == "abort") std::abort();
    _exit(3);
  }

private:
  std::string mode_;
  int afterMs_ = 0;
};

}  // namespace SccUtility

SCC_STATECHART_PLUGIN(registry) {
  registry.add<SccUtility::Wait>("SccUtility", "Wait");
  registry.add<SccUtility::Counter>("SccUtility", "Counter");
  registry.add<SccUtility::Compare>("SccUtility", "Compare");
  registry.add<SccUtility::Fail>("SccUtility", "Fail");
  registry.add<SccUtility::Crash>("SccUtility", "Crash");
}
