#include "MoveJoints.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace MotionControlGroup {

using ::scc::components::ControlMode;
using ::scc::runtime::Term;

void MoveJoints::onEnter() {
  drive_.reset();
  const std::string mode = in.getmode();
  if (mode != "Position" && mode != "Velocity") {
    fail("MoveJoints: mode must be Position or Velocity, not '" + mode + "'");
    return;
  }
  const std::map<std::string, float> targets =
      in.isjointTargetsSet() ? in.getjointTargets() : std::map<std::string, float>{};
  const float tolerance = in.gettolerance();
  if (!(tolerance > 0)) {
    fail("MoveJoints: tolerance must be positive");
    return;
  }
  if (mode == "Velocity") {
    if (targets.empty() && in.getdurationMs() <= 0) {
      fail("MoveJoints: Velocity mode needs jointTargets or a positive durationMs");
      return;
    }
    auto drive = std::make_unique<JointVelocityDrive>(
        getKinematicUnit(), getKinematicUnitObserver(),
        in.isjointVelocitiesSet() ? in.getjointVelocities() : std::map<std::string, float>{},
        targets, tolerance);
    if (const std::string why = drive->check(); !why.empty()) {
      fail("MoveJoints: " + why);
      return;
    }
    drive->start();  // an unknown joint throws: Failure naming it
    drive_ = std::move(drive);
    return;
  }
  if (targets.empty()) {
    fail("MoveJoints: jointTargets is empty");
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
  if (in.getmode() == "Velocity") {
    if (drive_) runVelocity();
    return;
  }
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
    // Polled often: the simulation does not wait for this thread, and at --sim-speed max a 5 ms
    // sleep of wall time let a few hundred ms of robot time pass, so the timeout was seen (and
    // the joints reported) that late.
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

void MoveJoints::runVelocity() {
  const bool toTargets = in.isjointTargetsSet() && !in.getjointTargets().empty();
  const ::scc::runtime::Deadline timeout{std::chrono::milliseconds(in.gettimeoutMs())};
  const ::scc::runtime::Deadline duration{std::chrono::milliseconds(in.getdurationMs())};
  while (!isRunningTaskStopped()) {
    if (toTargets && drive_->update()) {
      // A joint stops at the first reading at or past its target, then position control
      // brings it back; Success once each is within tolerance.
      if (drive_->offTarget().empty()) {
        emit<Success>();
        return;
      }
    } else if (!toTargets && duration.passed()) {
      drive_->stop();
      const std::string shortfall = drive_->shortfall(in.getdurationMs() / 1000.0);
      if (!shortfall.empty()) {
        fail("MoveJoints: blocked during " + std::to_string(in.getdurationMs()) +
             " ms:" + shortfall);
        return;
      }
      emit<Success>();
      return;
    }
    if (timeout.passed()) {
      const std::string off = toTargets ? drive_->offTarget() : std::string();
      drive_->stop();
      std::ostringstream why;
      why << "MoveJoints: velocity mode not done after " << in.gettimeoutMs() << " ms";
      if (!off.empty()) why << ": not within " << in.gettolerance() << " of the targets:" << off;
      fail(why.str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void MoveJoints::onExit() {
  if (drive_) {
    drive_->stop();  // a joint still driven holds where it is: nothing keeps moving after a break
    drive_.reset();
    return;
  }
  if (!in.isjointTargetsSet()) return;
  std::vector<std::string> joints;
  for (const auto& [joint, target] : in.getjointTargets())
    joints.push_back(joint);
  // The joints keep holding their targets (position mode); only the request ends.
  getKinematicUnit()->releaseJoints(joints);
}

}  // namespace MotionControlGroup
