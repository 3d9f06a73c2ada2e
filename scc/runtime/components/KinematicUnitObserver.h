#pragma once
// Datafields jointangles.<joint>, jointvelocities.<joint>, jointtorques.<joint>.
#include <map>
#include <string>

#include "scc/runtime/components/Observer.h"

namespace scc::components {

class KinematicUnitObserver : public Observer {
 public:
  [[nodiscard]] virtual std::map<std::string, float> jointAngles() const = 0;
  [[nodiscard]] virtual std::map<std::string, float> jointVelocities() const = 0;
  [[nodiscard]] virtual std::map<std::string, float> jointTorques() const = 0;
};

}  // namespace scc::components
