#pragma once
// Datafields forces.<sensor> and torques.<sensor> (Vector3, N and Nm).
#include <Eigen/Core>
#include <string>

#include "scc/runtime/components/Observer.h"

namespace scc::components {

class ForceTorqueObserver : public Observer {
 public:
  [[nodiscard]] virtual Eigen::Vector3f force(const std::string& sensor) const = 0;
  [[nodiscard]] virtual Eigen::Vector3f torque(const std::string& sensor) const = 0;
};

}  // namespace scc::components
