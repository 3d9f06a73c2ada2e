#pragma once
// RobotStateComponent of a simulated robot: forward kinematics (RobotModel, Eigen) on the joint
// angles and base pose of the world's latest snapshot, so a frame's pose is the model's answer
// for the measured state (not ODE's body poses, which carry a little constraint error).
#include "scc/runtime/components/RobotStateComponent.h"
#include "scc/sim/World.h"

namespace scc::sim {

class SimRobotStateComponent : public components::RobotStateComponent {
 public:
  explicit SimRobotStateComponent(World& world) : world_(world) {}
  [[nodiscard]] std::string robotName() const override { return world_.robot()->name(); }
  [[nodiscard]] std::vector<std::string> frames() const override {
    return world_.robot()->frames();
  }
  [[nodiscard]] std::string rootFrame() const override {
    return world_.robot()->links()[std::size_t(world_.robot()->rootLink())].name;
  }
  [[nodiscard]] Eigen::Matrix4f globalPose(const std::string& frame) const override;
  [[nodiscard]] std::map<std::string, float> jointAngles() const override {
    return world_.snapshot().jointAngleMap();
  }

 private:
  World& world_;
};

}  // namespace scc::sim
