#pragma once
// The Simulator component (ArmarX's simulatorInterface) over a World: add and move objects.
#include "scc/runtime/components/Simulator.h"
#include "scc/sim/World.h"

namespace scc::sim {

class SimSimulator : public components::Simulator {
 public:
  explicit SimSimulator(World& world) : world_(world) {}
  [[nodiscard]] bool hasObject(const std::string& name) const override {
    return world_.hasObject(name);
  }
  void addBox(const std::string& name, const Eigen::Vector3f& size, float massKg,
              const Eigen::Matrix4f& pose) override {
    world_.addBox(name, size, massKg, pose);
  }
  void setObjectPose(const std::string& name, const Eigen::Matrix4f& pose) override {
    world_.setObjectPose(name, pose);
  }

 private:
  World& world_;
};

}  // namespace scc::sim
