// The C++ of the test group IceRemoteGroup (tests/ice/data): states whose effects a test in
// another process can see. Hold leaves files next to its `marker` input, because the test that
// checks its onBreak ran is not in the offerer's process (and may have killed its caller).
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "scc/runtime/Condition.h"
#include "scc/runtime/Plugin.h"
#include "scc/runtime/StatechartClock.h"
#include "scc/runtime/StatechartContext.h"
#include "scc/runtime/UserState.h"
#include "scc/runtime/components/HandUnit.h"
#include "scc/runtime/components/KinematicUnit.h"
#include "scc/runtime/components/KinematicUnitObserver.h"

namespace IceRemoteGroup {

using scc::runtime::UserState;

// Doubles its input and ends at once: the round trip of the tests and benchmarks.
class Echo : public UserState {
 public:
  void onEnter() override {
    setOutput("doubled", 2 * getInput<int>("n"));
    sendEvent("Done");
  }
};

// Gives its (large) input back with its length: parameters of any size cross the wire.
class Measure : public UserState {
 public:
  void onEnter() override {
    auto blob = getInput<std::string>("blob");
    setOutput("length", static_cast<int>(blob.size()));
    setOutput("echo", blob);
    sendEvent("Done");
  }
};

// Never ends by itself; <marker>.entered when entered, <marker>.broken when broken.
class Hold : public UserState {
 public:
  void onEnter() override { touch(".entered"); }
  void onBreak() override { touch(".broken"); }

 private:
  void touch(const char* suffix) const {
    std::ofstream(getInput<std::string>("marker") + suffix) << "1\n";
  }
};

// count + 1: how many states of the Chain were entered (Tally1..Tally8 differ only in their
// event, so that each state of the chain has exactly one way on).
class Tally : public UserState {
 public:
  void onEnter() override { setOutput("count", getInput<int>("count") + 1); }
};

}  // namespace IceRemoteGroup

namespace IceComponentGroup {

// How many joints the group's kinematic unit has: a call to the component (over Ice in an
// offerer), so that a test sees the component is used, not just pinged.
class CountJoints : public scc::runtime::UserState {
 public:
  void onEnter() override {
    auto unit = getContext().getComponent<scc::components::KinematicUnit>(
        "RobotAPIInterfaces.kinematicUnit");
    setOutput("joints", static_cast<int>(unit->jointNames().size()));
    sendEvent("Done");
  }
};

}  // namespace IceComponentGroup

namespace IceSimHandGroup {

// Opens the hand, then closes it, and reads the finger's jointangles datafield after each: a
// group that uses a unit and an observer of a simulated robot in another process (the test
// compares with the simulation's own report and checks `pid` is not the simulation's).
class OpenCloseAndRead : public scc::runtime::UserState {
 public:
  void run() override {
    auto hand = getContext().getComponent<scc::components::HandUnit>("RobotAPIInterfaces.handUnit");
    auto observer = getContext().getComponent<scc::components::KinematicUnitObserver>(
        "RobotAPIInterfaces.kinematicUnitObserver");
    const auto name = getInput<std::string>("hand");
    hand->open(name);
    if (!settled([&] { return hand->isOpen(name); })) return fail("the hand did not open");
    setOutput("opened", finger(*observer));
    hand->close(name);
    if (!settled([&] { return hand->isClosed(name); })) return fail("the hand did not close");
    setOutput("closed", finger(*observer));
    setOutput("pid", static_cast<int>(getpid()));
    sendEvent("Done");
  }

 private:
  // Polls the unit until `done` (the fingers settle in simulated time, at any --sim-speed).
  template <typename F>
  bool settled(F done) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!done()) {
      if (isRunningTaskStopped() || std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }
  float finger(const scc::components::KinematicUnitObserver& observer) const {
    auto v = observer.getDatafield("jointangles", getInput<std::string>("finger"));
    if (!v || !v->get<float>())
      throw std::runtime_error("no float datafield jointangles." + getInput<std::string>("finger"));
    return *v->get<float>();
  }
};

// Opens the hand and waits for the observer's condition (installed from this process, which
// under --sim-offerers is not the observer's) to say the finger is open; no polling here.
class OpenUntilCondition : public scc::runtime::UserState {
 public:
  void onEnter() override {
    auto hand = getContext().getComponent<scc::components::HandUnit>("RobotAPIInterfaces.handUnit");
    observer_ = getContext().getComponent<scc::components::KinematicUnitObserver>(
        "RobotAPIInterfaces.kinematicUnitObserver");
    const auto finger = getInput<std::string>("finger");
    setOutput("before", read(finger));
    setOutput("pid", static_cast<int>(getpid()));
    installCondition(
        "Opened", scc::runtime::Literal(observer_->observerName(), "jointangles", finger, "larger",
                                        {double(getInput<float>("openedAbove"))}));
    hand->open(getInput<std::string>("hand"));
  }
  void onExit() override { setOutput("atEvent", read(getInput<std::string>("finger"))); }

 private:
  float read(const std::string& finger) const {
    auto v = observer_->getDatafield("jointangles", finger);
    if (!v || !v->get<float>())
      throw std::runtime_error("no float datafield jointangles." + finger);
    return *v->get<float>();
  }
  std::shared_ptr<scc::components::KinematicUnitObserver> observer_;
};

// Waits for its timeout and says when, on this process's statechart clock: under
// --sim-offerers the simulation's time, shared by scc run (runtime/SharedClock.h).
class TimedWait : public scc::runtime::UserState {
 public:
  void onEnter() override {
    setOutput("enteredAt", now());
    setTimeoutEvent(getInput<int>("durationMs"), "Elapsed");
  }
  void onExit() override { setOutput("leftAt", now()); }

 private:
  static double now() {
    return std::chrono::duration<double>(scc::runtime::statechartNow()).count();
  }
};

}  // namespace IceSimHandGroup

SCC_STATECHART_PLUGIN(registry) {
  registry.add<IceRemoteGroup::Echo>("IceRemoteGroup", "Echo");
  registry.add<IceRemoteGroup::Measure>("IceRemoteGroup", "Measure");
  registry.add<IceRemoteGroup::Hold>("IceRemoteGroup", "Hold");
  registry.add<IceComponentGroup::CountJoints>("IceComponentGroup", "CountJoints");
  registry.add<IceSimHandGroup::OpenCloseAndRead>("IceSimHandGroup", "OpenCloseAndRead");
  registry.add<IceSimHandGroup::OpenUntilCondition>("IceSimHandGroup", "OpenUntilCondition");
  registry.add<IceSimHandGroup::TimedWait>("IceSimHandGroup", "TimedWait");
  for (int k = 1; k <= 8; ++k)
    registry.add<IceRemoteGroup::Tally>("IceRemoteGroup", "Tally" + std::to_string(k));
}
