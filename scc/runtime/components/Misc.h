#pragma once
// The remaining components a group can name: gaze control, and ArmarX's system observer and
// condition handler (offered by scc run itself).
#include <Eigen/Core>

#include "scc/runtime/components/Observer.h"

namespace scc::components {

class HeadIKUnit {
 public:
  virtual ~HeadIKUnit() = default;
  // Turn the head so that the cameras look at a global point (mm).
  virtual void lookAt(const Eigen::Vector3f& target) = 0;
};

class PlatformUnitObserver : public Observer {};
class SystemObserver : public Observer {};
class ConditionHandler {
 public:
  virtual ~ConditionHandler() = default;
};

}  // namespace scc::components
