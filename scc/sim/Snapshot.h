#pragma once
// The state of a simulated world after one step, as readers see it: a plain value (copyable, no
// links into the physics), so a reader on another thread can keep it as long as it likes. Arrays
// are indexed like the names in `layout` (shared between snapshots, replaced when objects are
// added or removed); the look-ups by name are for code that asks once in a while.
//
// Units: mm, rad, kg, N, Nm, s; poses are global (world frame) 4x4 homogeneous matrices in mm.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace scc::sim {

enum class JointMode { Position, Velocity, Torque };

// The names behind a snapshot's arrays.
struct SnapshotLayout {
  std::string robot;                 // model name, empty without a robot
  std::vector<std::string> joints;   // movable joints (RobotModel::movableJoints() order)
  std::vector<std::string> links;    // RobotModel::links() order
  std::vector<std::string> objects;  // tables and boxes, in the order they were added
  std::vector<bool> objectIsStatic;  // tables are static
  std::vector<std::string> hands;    // by name
  std::vector<std::vector<std::string>> handShapes;  // per hand, the side file's shape names
  std::vector<std::string> forceTorqueSensors;       // by name
  std::unordered_map<std::string, int> jointIndex, linkIndex, objectIndex, handIndex, sensorIndex;

  // Fills the index maps from the name lists.
  void buildIndex();
};

struct PlatformPose {
  float x = 0, y = 0;  // mm, world frame
  float yaw = 0;       // rad about the world z axis
};

struct Wrench {
  Eigen::Vector3f force = Eigen::Vector3f::Zero();   // N
  Eigen::Vector3f torque = Eigen::Vector3f::Zero();  // Nm, about the sensor frame's origin
};

struct HandState {
  enum class Command { Open, Closed, Shape };
  Command command = Command::Open;
  int shape = -1;           // index into layout->handShapes[hand] for Command::Shape
  bool closed = false;      // a close/shape command has settled: every finger reached or stalled
  int attachedObject = -1;  // index into layout->objects, -1 when the hand holds nothing
};

struct Snapshot {
  double time = 0;  // simulated seconds since the world was made
  std::uint64_t step = 0;
  std::shared_ptr<const SnapshotLayout> layout = std::make_shared<SnapshotLayout>();

  std::vector<float> jointAngles;      // rad or mm (prismatic)
  std::vector<float> jointVelocities;  // rad/s or mm/s
  std::vector<float>
      jointTorques;  // Nm or N: what the actuator and the joint limit exert on the child link
  std::vector<JointMode> jointModes;
  std::vector<Eigen::Matrix4f> linkPoses;
  PlatformPose platform;  // the robot's root link projected on the floor
  Eigen::Vector3f platformVelocity =
      Eigen::Vector3f::Zero();  // vx, vy (mm/s, platform frame), omega (rad/s)
  bool platformMoving = false;  // a velocity or an unreached target is commanded
  std::vector<Eigen::Matrix4f> objectPoses;
  std::vector<HandState> hands;
  // What the distal side (hand and load) exerts on the sensor, in the sensor frame: a hand held
  // still reads its own weight (plus a held object's), pointing down in world terms. Low-passed:
  // the mean over WorldOptions::forceTorqueFilterTime of steps (World.h).
  std::vector<Wrench> forceTorque;

  // Look-ups by name; throw std::out_of_range for a name the snapshot does not have.
  [[nodiscard]] float jointAngle(const std::string& joint) const;
  [[nodiscard]] float jointVelocity(const std::string& joint) const;
  [[nodiscard]] float jointTorque(const std::string& joint) const;
  [[nodiscard]] Eigen::Matrix4f linkPose(const std::string& link) const;
  [[nodiscard]] const HandState& hand(const std::string& hand) const;
  [[nodiscard]] const Wrench& forceTorqueReading(const std::string& sensor) const;
  // nullopt for an unknown object (it may have been added after this snapshot was taken).
  [[nodiscard]] std::optional<Eigen::Matrix4f> objectPose(const std::string& object) const;
  // The object a hand holds, or "" when it holds nothing.
  [[nodiscard]] std::string attachedObject(const std::string& hand) const;
  [[nodiscard]] std::map<std::string, float> jointAngleMap() const;
  [[nodiscard]] std::map<std::string, float> jointVelocityMap() const;
  [[nodiscard]] std::map<std::string, float> jointTorqueMap() const;
};

}  // namespace scc::sim
