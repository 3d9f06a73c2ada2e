#include "scc/sim/units/SimForceTorqueObserver.h"

#include <stdexcept>

namespace scc::sim {

namespace {

model::Value vector(const Eigen::Vector3f& v) {
  return model::Value(model::Vector3{v.x(), v.y(), v.z()});
}

}  // namespace

SimForceTorqueObserver::SimForceTorqueObserver(World& world, std::string name, int period)
    : ObserverBacked(std::move(name)), world_(world), period_(period) {
  if (period_ < 1) throw std::invalid_argument("observer period must be at least one step");
  const Snapshot s = world_.snapshot();
  const auto& sensors = s.layout->forceTorqueSensors;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const Wrench w = i < s.forceTorque.size() ? s.forceTorque[i] : Wrench{};
    forces_.push_back(observer_->declare("forces", sensors[i], vector(w.force)));
    torques_.push_back(observer_->declare("torques", sensors[i], vector(w.torque)));
  }
  callback_ = world_.onStep([this](const Snapshot& snapshot) { update(snapshot); });
}

SimForceTorqueObserver::~SimForceTorqueObserver() {
  world_.removeOnStep(callback_);
}

void SimForceTorqueObserver::update(const Snapshot& s) {
  if (s.step % std::uint64_t(period_) != 0 || forces_.empty()) return;
  for (std::size_t i = 0; i < forces_.size() && i < s.forceTorque.size(); ++i) {
    observer_->set(forces_[i], vector(s.forceTorque[i].force));
    observer_->set(torques_[i], vector(s.forceTorque[i].torque));
  }
  observer_->publish();
}

Wrench SimForceTorqueObserver::reading(const std::string& sensor) const {
  Wrench w;
  bool found = false;
  world_.readSnapshot([&](const Snapshot& s) {
    const auto it = s.layout->sensorIndex.find(sensor);
    if (it == s.layout->sensorIndex.end() || std::size_t(it->second) >= s.forceTorque.size())
      return;
    w = s.forceTorque[std::size_t(it->second)];
    found = true;
  });
  if (!found)
    throw std::invalid_argument("ForceTorqueObserver: robot '" + world_.robot()->name() +
                                "' has no force/torque sensor '" + sensor + "'");
  return w;
}

Eigen::Vector3f SimForceTorqueObserver::force(const std::string& sensor) const {
  return reading(sensor).force;
}

Eigen::Vector3f SimForceTorqueObserver::torque(const std::string& sensor) const {
  return reading(sensor).torque;
}

}  // namespace scc::sim
