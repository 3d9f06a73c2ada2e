#pragma once
// Cartesian control of a tool centre point through a kinematic chain (damped least squares).
// A chain is one of the robot's (its side file: "LeftArm", "RightArm", "Arm", ...); its TCP is
// the chain's TCP frame. Poses are global (world frame) 4x4 matrices in mm. Unknown chains are
// std::invalid_argument, so a typo fails at once.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace scc::components {

class TCPControlUnit {
 public:
  virtual ~TCPControlUnit() = default;
  [[nodiscard]] virtual std::vector<std::string> chains() const = 0;
  // Linear (mm/s) and angular (rad/s) velocity of the TCP, in the global frame, until stop() or
  // another command for the chain.
  virtual void setTCPVelocity(const std::string& chain, const Eigen::Vector3f& linear,
                              const Eigen::Vector3f& angular) = 0;
  // Drive the TCP towards a global pose (mm); the unit stops (the joints hold) when it is
  // reached. `orientation` false: only the TCP's position is controlled (for arms with fewer
  // than 6 joints, or when the hand's orientation does not matter).
  virtual void moveTCPTo(const std::string& chain, const Eigen::Matrix4f& pose,
                         bool orientation) = 0;
  // The joints hold where they are.
  virtual void stop(const std::string& chain) = 0;
  // The chain's TCP now (global, mm), and whether a velocity or an unreached pose is commanded.
  [[nodiscard]] virtual Eigen::Matrix4f tcpPose(const std::string& chain) const = 0;
  [[nodiscard]] virtual bool isMoving(const std::string& chain) const = 0;
};

}  // namespace scc::components
