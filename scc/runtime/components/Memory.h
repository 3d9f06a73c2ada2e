#pragma once
// Knowledge about objects (MemoryX's priorKnowledge and workingMemory), as far as the skills use
// it.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace scc::components {

class PriorKnowledge {
 public:
  virtual ~PriorKnowledge() = default;
  [[nodiscard]] virtual std::vector<std::string> objectClasses() const = 0;
  [[nodiscard]] virtual bool hasObjectClass(const std::string& name) const = 0;
};

class WorkingMemory {
 public:
  virtual ~WorkingMemory() = default;
  [[nodiscard]] virtual std::vector<std::string> objectInstances() const = 0;
  [[nodiscard]] virtual std::optional<Eigen::Matrix4f> instancePose(
      const std::string& name) const = 0;
};

}  // namespace scc::components
