#pragma once
// KinematicUnitObserver of a simulated robot: datafields jointangles.<joint> (rad or mm),
// jointvelocities.<joint> and jointtorques.<joint> (floats), updated from the world's snapshot
// every `period` steps on the stepping thread, then published so that installed literals are
// evaluated (only truth changes reach the condition handler).
#include <memory>

#include "scc/runtime/components/KinematicUnitObserver.h"
#include "scc/sim/World.h"
#include "scc/sim/units/ObserverBacked.h"

namespace scc::sim {

class SimKinematicUnitObserver : public ObserverBacked<components::KinematicUnitObserver> {
 public:
  // Registers a step callback on `world`; the destructor removes it.
  SimKinematicUnitObserver(World& world, std::string name = "KinematicUnitObserver",
                           int period = 10);
  ~SimKinematicUnitObserver() override;
  SimKinematicUnitObserver(const SimKinematicUnitObserver&) = delete;
  SimKinematicUnitObserver& operator=(const SimKinematicUnitObserver&) = delete;

  [[nodiscard]] std::map<std::string, float> jointAngles() const override;
  [[nodiscard]] std::map<std::string, float> jointVelocities() const override;
  [[nodiscard]] std::map<std::string, float> jointTorques() const override;

 private:
  void update(const Snapshot& s);
  World& world_;
  int period_;
  // Field handles by joint slot (the snapshot's joint order).
  std::vector<std::uint32_t> angles_, velocities_, torques_;
  int callback_ = 0;
};

}  // namespace scc::sim
