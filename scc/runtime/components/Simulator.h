#pragma once
// The simulated world: objects can be added and moved (ArmarX's simulatorInterface).
#include <Eigen/Core>
#include <string>

namespace scc::components {

class Simulator {
 public:
  virtual ~Simulator() = default;
  [[nodiscard]] virtual bool hasObject(const std::string& name) const = 0;
  // A box of the given size (mm) and mass (kg) at a global pose (mm).
  virtual void addBox(const std::string& name, const Eigen::Vector3f& size, float massKg,
                      const Eigen::Matrix4f& pose) = 0;
  virtual void setObjectPose(const std::string& name, const Eigen::Matrix4f& pose) = 0;
};

}  // namespace scc::components
