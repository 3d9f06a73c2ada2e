#pragma once
// ForceTorqueObserver of a simulated robot: for every F/T sensor of the side file, datafields
// forces.<sensor> (Vector3, N) and torques.<sensor> (Vector3, Nm), in the sensor frame, from the
// ODE joint feedback of the sensor's fixed joint (World: what the distal side exerts through it;
// a hand held still reads its own weight), low-passed in the world (the mean of the last
// WorldOptions::forceTorqueFilterTime, 10 ms). Updated every `period` steps, then published so that
// literals such as `forces."FT R" magnitudeLarger(5)` are evaluated.
#include <memory>

#include "scc/runtime/components/ForceTorqueObserver.h"
#include "scc/sim/World.h"
#include "scc/sim/units/ObserverBacked.h"

namespace scc::sim {

class SimForceTorqueObserver : public ObserverBacked<components::ForceTorqueObserver> {
 public:
  // Registers a step callback on `world`; the destructor removes it.
  SimForceTorqueObserver(World& world, std::string name = "ForceTorqueObserver", int period = 10);
  ~SimForceTorqueObserver() override;
  SimForceTorqueObserver(const SimForceTorqueObserver&) = delete;
  SimForceTorqueObserver& operator=(const SimForceTorqueObserver&) = delete;

  // The latest step's (low-passed) reading; std::invalid_argument for an unknown sensor.
  [[nodiscard]] Eigen::Vector3f force(const std::string& sensor) const override;
  [[nodiscard]] Eigen::Vector3f torque(const std::string& sensor) const override;

 private:
  [[nodiscard]] Wrench reading(const std::string& sensor) const;
  void update(const Snapshot& s);
  World& world_;
  int period_;
  std::vector<std::uint32_t> forces_, torques_;  // by sensor (the snapshot's order)
  int callback_ = 0;
};

}  // namespace scc::sim
