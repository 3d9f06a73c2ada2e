#pragma once
// The robot's kinematic state: joint angles and the poses of its frames (forward kinematics).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace scc::components {

class RobotStateComponent {
 public:
  virtual ~RobotStateComponent() = default;
  [[nodiscard]] virtual std::string robotName() const = 0;
  [[nodiscard]] virtual std::vector<std::string> frames() const = 0;
  // The robot's root frame (its base; for a mobile robot the platform).
  [[nodiscard]] virtual std::string rootFrame() const = 0;
  // Pose of a frame in the global (world) frame, in mm; throws std::out_of_range for an unknown
  // frame.
  [[nodiscard]] virtual Eigen::Matrix4f globalPose(const std::string& frame) const = 0;
  [[nodiscard]] virtual std::map<std::string, float> jointAngles() const = 0;
};

}  // namespace scc::components
