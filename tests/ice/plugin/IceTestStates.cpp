// The C++ of the test group IceRemoteGroup (tests/ice/data): states whose effects a test in
// another process can see. Hold leaves files next to its `marker` input, because the test that
// checks its onBreak ran is not in the offerer's process (and may have killed its caller).
#include <fstream>
#include <string>

#include "runtime/Plugin.h"
#include "runtime/StatechartContext.h"
#include "runtime/UserState.h"
#include "runtime/components/KinematicUnit.h"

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

SCC_STATECHART_PLUGIN(registry) {
  registry.add<IceRemoteGroup::Echo>("IceRemoteGroup", "Echo");
  registry.add<IceRemoteGroup::Hold>("IceRemoteGroup", "Hold");
  registry.add<IceComponentGroup::CountJoints>("IceComponentGroup", "CountJoints");
  for (int k = 1; k <= 8; ++k)
    registry.add<IceRemoteGroup::Tally>("IceRemoteGroup", "Tally" + std::to_string(k));
}
