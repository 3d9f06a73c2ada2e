#include "scc/sim/units/SimKinematicUnitObserver.h"

#include <stdexcept>

namespace scc::sim {

SimKinematicUnitObserver::SimKinematicUnitObserver(World& world, std::string name, int period)
    : ObserverBacked(std::move(name)), world_(world), period_(period) {
  if (period_ < 1) throw std::invalid_argument("observer period must be at least one step");
  const Snapshot s = world_.snapshot();
  const auto& joints = s.layout->joints;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    angles_.push_back(observer_->declare("jointangles", joints[i], model::Value(s.jointAngles[i])));
    velocities_.push_back(
        observer_->declare("jointvelocities", joints[i], model::Value(s.jointVelocities[i])));
    torques_.push_back(
        observer_->declare("jointtorques", joints[i], model::Value(s.jointTorques[i])));
  }
  callback_ = world_.onStep([this](const Snapshot& snapshot) { update(snapshot); });
}

SimKinematicUnitObserver::~SimKinematicUnitObserver() {
  world_.removeOnStep(callback_);
}

void SimKinematicUnitObserver::update(const Snapshot& s) {
  if (s.step % std::uint64_t(period_) != 0) return;
  for (std::size_t i = 0; i < angles_.size() && i < s.jointAngles.size(); ++i) {
    observer_->set(angles_[i], model::Value(s.jointAngles[i]));
    observer_->set(velocities_[i], model::Value(s.jointVelocities[i]));
    observer_->set(torques_[i], model::Value(s.jointTorques[i]));
  }
  observer_->publish();
}

std::map<std::string, float> SimKinematicUnitObserver::jointAngles() const {
  return world_.snapshot().jointAngleMap();
}
std::map<std::string, float> SimKinematicUnitObserver::jointVelocities() const {
  return world_.snapshot().jointVelocityMap();
}
std::map<std::string, float> SimKinematicUnitObserver::jointTorques() const {
  return world_.snapshot().jointTorqueMap();
}

}  // namespace scc::sim
