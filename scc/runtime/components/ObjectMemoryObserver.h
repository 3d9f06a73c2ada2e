#pragma once
// Where objects and hands are: datafields <object>.pose (FramedPose, global frame).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "scc/runtime/components/Observer.h"

namespace scc::components {

class ObjectMemoryObserver : public Observer {
 public:
  [[nodiscard]] virtual std::vector<std::string> objects() const = 0;
  [[nodiscard]] virtual std::optional<Eigen::Matrix4f> objectPose(
      const std::string& object) const = 0;
};

}  // namespace scc::components
