#include "JointVelocityDrive.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace MotionControlGroup {

using ::scc::components::ControlMode;

JointVelocityDrive::JointVelocityDrive(
    std::shared_ptr<::scc::components::KinematicUnit> unit,
    std::shared_ptr<::scc::components::KinematicUnitObserver> observer,
    std::map<std::string, float> velocities, std::map<std::string, float> targets, float tolerance)
    : unit_(std::move(unit)),
      observer_(std::move(observer)),
      velocities_(std::move(velocities)),
      targets_(std::move(targets)),
      tolerance_(tolerance) {}

std::string JointVelocityDrive::check() const {
  if (velocities_.empty()) return "jointVelocities is empty";
  const auto angles = observer_->jointAngles();
  for (const auto& [joint, target] : targets_) {
    const auto v = velocities_.find(joint);
    if (v == velocities_.end()) return "joint '" + joint + "' has a target but no velocity";
    const auto now = angles.find(joint);
    if (now == angles.end()) continue;  // unknown joint: start() names it
    const float towards = target - now->second;
    if (std::abs(towards) <= tolerance_) continue;  // there already
    std::ostringstream why;
    if (v->second == 0 || (towards > 0) != (v->second > 0)) {
      why << "velocity " << v->second << " of '" << joint << "' does not lead from " << now->second
          << " to its target " << target;
      return why.str();
    }
  }
  return "";
}

void JointVelocityDrive::start() {
  std::vector<std::string> joints;
  std::map<std::string, ControlMode> modes;
  for (const auto& [joint, velocity] : velocities_) {
    joints.push_back(joint);
    modes[joint] = ControlMode::Velocity;
  }
  unit_->requestJoints(joints);  // an unknown joint throws: Failure naming it
  start_ = observer_->jointAngles();
  unit_->switchControlMode(modes);
  unit_->setJointVelocities(velocities_);
  moving_.insert(joints.begin(), joints.end());
  update();  // joints already at their targets hold them at once
}

bool JointVelocityDrive::update() {
  const auto angles = observer_->jointAngles();
  std::map<std::string, float> arrived;
  for (const auto& [joint, target] : targets_) {
    if (!moving_.count(joint)) continue;
    const float left = target - angles.at(joint);
    // There, or passed it (the sign of what is left differs from the velocity's).
    if (std::abs(left) <= tolerance_ || (left > 0) != (velocities_.at(joint) > 0))
      arrived[joint] = target;
  }
  if (!arrived.empty()) {
    unit_->setJointAngles(arrived);  // position control from here: holds the target
    for (const auto& [joint, target] : arrived)
      moving_.erase(joint);
  }
  for (const auto& [joint, target] : targets_)
    if (moving_.count(joint)) return false;
  return true;
}

void JointVelocityDrive::stop() {
  std::map<std::string, ControlMode> hold;
  std::vector<std::string> joints;
  for (const auto& [joint, velocity] : velocities_) {
    joints.push_back(joint);
    if (moving_.count(joint)) hold[joint] = ControlMode::Position;
  }
  if (!hold.empty()) unit_->switchControlMode(hold);  // position mode holds the angle it is at
  moving_.clear();
  unit_->releaseJoints(joints);
}

std::string JointVelocityDrive::shortfall(double seconds) const {
  const auto angles = observer_->jointAngles();
  std::ostringstream parts;
  for (const auto& [joint, velocity] : velocities_) {
    const float expected = std::abs(velocity) * float(seconds);
    const float moved = std::abs(angles.at(joint) - start_.at(joint));
    if (moved < expected / 2) parts << ' ' << joint << " moved " << moved << " of " << expected;
  }
  return parts.str();
}

std::string JointVelocityDrive::offTarget() const {
  const auto angles = observer_->jointAngles();
  std::ostringstream parts;
  for (const auto& [joint, target] : targets_) {
    const float now = angles.at(joint);
    if (!(std::abs(now - target) <= tolerance_))
      parts << ' ' << joint << " at " << now << " (target " << target << ")";
  }
  return parts.str();
}

}  // namespace MotionControlGroup
