#pragma once
// Joint-level control of a robot (paper figure 1): request joints, choose the control mode,
// command angles (rad), velocities (rad/s) or torques (Nm).
#include <map>
#include <string>
#include <vector>

namespace scc::components {

enum class ControlMode { Position, Velocity, Torque };

class KinematicUnit {
 public:
  virtual ~KinematicUnit() = default;
  [[nodiscard]] virtual std::vector<std::string> jointNames() const = 0;
  virtual void requestJoints(const std::vector<std::string>& joints) = 0;
  virtual void releaseJoints(const std::vector<std::string>& joints) = 0;
  virtual void switchControlMode(const std::map<std::string, ControlMode>& modes) = 0;
  virtual void setJointAngles(const std::map<std::string, float>& angles) = 0;
  virtual void setJointVelocities(const std::map<std::string, float>& velocities) = 0;
  virtual void setJointTorques(const std::map<std::string, float>& torques) = 0;
};

}  // namespace scc::components
