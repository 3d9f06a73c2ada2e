#include "MoveJoints.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <thread>

#include "runtime/StatechartClock.h"

namespace MotionControlGroup {

using ::scc::components::ControlMode;
using ::scc::runtime::Term;

void MoveJoints::onEnter() {
  const std::map<std::string, float> targets = in.getjointTargets();
  if (targets.empty()) {
    fail("MoveJoints: jointTargets is empty");
    return;
  }
  const float tolerance = in.gettolerance();
  if (!(tolerance > 0)) {
    fail("MoveJoints: tolerance must be positive");
    return;
  }
  auto unit = getKinematicUnit();
  auto observer = getKinematicUnitObserver();
  std::vector<std::string> joints;
  std::map<std::string, ControlMode> modes;
  for (const auto& [joint, target] : targets) {
    joints.push_back(joint);
    modes[joint] = ControlMode::Position;
  }
  unit->requestJoints(joints);  // an unknown joint throws: Failure naming it
  unit->switchControlMode(modes);
  unit->setJointAngles(targets);

  std::optional<Term> reached;
  for (const auto& [joint, target] : targets) {
    Term near = Term::literal(observer->observerName(), "jointangles", joint, "inrange",
                              {double(target - tolerance), double(target + tolerance)});
    reached = reached ? (*reached && near) : near;
  }
  installConditionFor<Success>(*reached);
}

void MoveJoints::run() {
  // On the statechart clock: simulated time when scc run drives the simulator.
  const ::scc::runtime::Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  while (!isRunningTaskStopped()) {
    if (deadline.passed()) {
      const auto angles = getKinematicUnitObserver()->jointAngles();
      std::ostringstream why;
      why << "MoveJoints: not within " << in.gettolerance() << " of the targets after "
          << in.gettimeoutMs() << " ms:";
      for (const auto& [joint, target] : in.getjointTargets()) {
        const float now = angles.count(joint) ? angles.at(joint) : NAN;
        if (!(std::abs(now - target) <= in.gettolerance()))
          why << ' ' << joint << " at " << now << " (target " << target << ")";
      }
      fail(why.str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void MoveJoints::onExit() {
  std::vector<std::string> joints;
  for (const auto& [joint, target] : in.getjointTargets())
    joints.push_back(joint);
  // The joints keep holding their targets (position mode); only the request ends.
  getKinematicUnit()->releaseJoints(joints);
}

}  // namespace MotionControlGroup
