#pragma once
// Cartesian control of a tool centre point through a kinematic chain (damped least squares).
#include <Eigen/Core>
#include <string>

namespace scc::components {

class TCPControlUnit {
public:
  virtual ~TCPControlUnit() = default;
  // Linear (mm/s) and angular (rad/s) velocity of the TCP, in the global frame.
  virtual void setTCPVelocity(const std::string& chain, const Eigen::Vector3f& linear, const Eigen::Vector3f& angular) = 0;
  // Drive the TCP towards a global pose (mm); the unit stops when it is reached.
  virtual void moveTCPTo(const std::string& chain, const Eigen::Matrix4f& pose) = 0;
  virtual void stop(const std::string& chain) = 0;
};

}  // namespace scc::components
