// Shared by the simulation tests: the shipped YouBot and a world with it, a table and a cube.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "scc/sim/RobotModel.h"
#include "scc/sim/World.h"

namespace scc::sim::test {

inline std::string robotsDir() {
  return SCC_EXAMPLES_DIR "/robots";
}

inline std::shared_ptr<const RobotModel> youbot() {
  static std::shared_ptr<const RobotModel> model = [] {
    auto m = RobotModel::load(robotsDir() + "/youbot.urdf");
    if (!m) throw std::runtime_error(m.error().message);
    return std::make_shared<const RobotModel>(std::move(*m));
  }();
  return model;
}

inline Eigen::Matrix4f at(float x, float y, float z) {
  Eigen::Matrix4f p = Eigen::Matrix4f::Identity();
  p.topRightCorner<3, 1>() = Eigen::Vector3f(x, y, z);
  return p;
}

// The scene of examples/robots/youbot-table.scene.json, built directly.
inline std::unique_ptr<World> tableWorld(std::uint32_t seed = 1, WorldOptions options = {}) {
  options.seed = seed;
  auto w = std::make_unique<World>(options);
  w->addRobot(youbot(), Eigen::Matrix4f::Identity(),
              {{"arm_joint_3", 0.3f}, {"arm_joint_4", 0.3f}});
  w->addTable("table", {400, 700, 100}, at(520, 0, 50));
  w->addBox("cube", {40, 40, 40}, 0.1f, at(390, 0, 120));
  return w;
}

// Arm poses of the pick-and-place chart (examples/RobotSkills PickAndPlace).
inline std::map<std::string, float> armPose(float q1, float q2, float q3, float q4) {
  return {{"arm_joint_1", q1},
          {"arm_joint_2", q2},
          {"arm_joint_3", q3},
          {"arm_joint_4", q4},
          {"arm_joint_5", 0}};
}

}  // namespace scc::sim::test
