#include "scc/sim/units/SimKinematicUnit.h"

#include <stdexcept>

namespace scc::sim {

namespace {

JointMode toSim(components::ControlMode mode) {
  switch (mode) {
    case components::ControlMode::Position:
      return JointMode::Position;
    case components::ControlMode::Velocity:
      return JointMode::Velocity;
    case components::ControlMode::Torque:
      return JointMode::Torque;
  }
  return JointMode::Position;
}

}  // namespace

std::vector<std::string> SimKinematicUnit::jointNames() const {
  return world_.robot()->movableJointNames();
}

void SimKinematicUnit::check(const std::string& joint) const {
  const auto& model = *world_.robot();
  const auto j = model.jointIndex(joint);
  if (!j || !model.joints()[std::size_t(*j)].movable())
    throw std::invalid_argument("KinematicUnit: robot '" + model.name() +
                                "' has no movable joint '" + joint + "'");
}

void SimKinematicUnit::requestJoints(const std::vector<std::string>& joints) {
  for (const auto& j : joints)
    check(j);
  std::lock_guard lock(mutex_);
  requested_.insert(joints.begin(), joints.end());
}

void SimKinematicUnit::releaseJoints(const std::vector<std::string>& joints) {
  std::lock_guard lock(mutex_);
  for (const auto& j : joints)
    requested_.erase(j);
}

void SimKinematicUnit::switchControlMode(
    const std::map<std::string, components::ControlMode>& modes) {
  std::map<std::string, JointMode> sim;
  for (const auto& [joint, mode] : modes)
    sim[joint] = toSim(mode);
  world_.setJointModes(sim);
}

void SimKinematicUnit::setJointAngles(const std::map<std::string, float>& angles) {
  world_.setJointTargets(angles);
}

void SimKinematicUnit::setJointVelocities(const std::map<std::string, float>& velocities) {
  world_.setJointVelocities(velocities);
}

void SimKinematicUnit::setJointTorques(const std::map<std::string, float>& torques) {
  world_.setJointTorques(torques);
}

}  // namespace scc::sim
