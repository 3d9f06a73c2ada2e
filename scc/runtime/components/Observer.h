#pragma once
// An observer (paper 3.3.3.1): channels of datafields that sensor updates change; conditions
// are evaluated on them. Datafields are named "channel.datafield" within an observer.
#include <optional>
#include <string>
#include <vector>

#include "scc/model/Value.h"

namespace scc::components {

class Observer {
 public:
  virtual ~Observer() = default;
  [[nodiscard]] virtual std::string observerName() const = 0;
  [[nodiscard]] virtual std::vector<std::string> channels() const = 0;
  [[nodiscard]] virtual std::vector<std::string> datafields(const std::string& channel) const = 0;
  // The current value, or nullopt when the channel or datafield does not exist.
  [[nodiscard]] virtual std::optional<model::Value> getDatafield(
      const std::string& channel, const std::string& datafield) const = 0;
};

}  // namespace scc::components
