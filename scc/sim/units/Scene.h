#pragma once
// A scene file (`*.scene.json`): the robot and the world `scc run --scene` simulates. Lengths mm,
// angles rad, masses kg; paths relative to the scene file:
//   {
//     "robot": "youbot.urdf",                      // its side file next to it (youbot.robot.json)
//     "basePose": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]},
//     "initialJoints": {"arm_joint_2": 0.3},
//     "tables": [{"name": "table", "size": [400, 700, 100], "pose": {"xyz": [520, 0, 50]}}],
//     "boxes":  [{"name": "cube", "size": [40, 40, 40], "mass": 0.1, "pose": {"xyz": [390, 0,
//     120]}}], "seed": 0,
//     "pushes": [{"body": "r_hand", "force": [0, 8, 0], "from": 1.0, "until": 1.5}]
//   }
// A table is static; "pose" is the centre of a box. Errors name the file and the place in it.
// A push is an external force (N, world frame) on a robot link or a box, at its centre of mass,
// from simulated time `from` until `until` (s): a scripted disturbance, e.g. someone pressing on
// the hand (World::setExternalForce).
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "scc/sim/RobotModel.h"
#include "scc/support/Expected.h"

namespace scc::sim {

struct SceneBox {
  std::string name;
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  float mass = 0;  // 0 for a table
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
};

struct ScenePush {
  std::string body;  // a robot link or a box
  Eigen::Vector3f force = Eigen::Vector3f::Zero();
  double from = 0, until = 0;  // simulated seconds
};

struct Scene {
  std::filesystem::path file;   // where it was read from ("" for a robot without a scene)
  std::filesystem::path robot;  // the URDF
  Eigen::Matrix4f basePose = Eigen::Matrix4f::Identity();
  JointValues initialJoints;
  std::vector<SceneBox> tables, boxes;
  std::vector<ScenePush> pushes;
  std::uint32_t seed = 0;

  static Expected<Scene> load(const std::filesystem::path& file);
  // Only a robot, in an empty world (`scc run --robot x.urdf`).
  static Scene robotOnly(const std::filesystem::path& urdf);
};

}  // namespace scc::sim
