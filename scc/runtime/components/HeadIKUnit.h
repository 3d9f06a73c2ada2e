#pragma once
// Gaze control: ArmarX's HeadIKUnit.
#include <Eigen/Core>

namespace scc::components {

class HeadIKUnit {
 public:
  virtual ~HeadIKUnit() = default;
  // Turn the head so that the cameras look at a global point (mm).
  virtual void lookAt(const Eigen::Vector3f& target) = 0;
};

}  // namespace scc::components
