#include "scc/runtime/StatechartContext.h"

#include <stdexcept>

namespace scc::runtime {

std::optional<std::string> StatechartContext::getProperty(std::string_view name) const {
  auto it = group_.properties.find(std::string(name));
  if (it != group_.properties.end()) return it->second;
  it = group_.properties.find("ArmarX." + group_.name + "RemoteStateOfferer." + std::string(name));
  if (it != group_.properties.end()) return it->second;
  return std::nullopt;
}

void StatechartContext::throwMissing(std::string_view proxyKey) const {
  throw std::runtime_error(
      "group '" + group_.name + "' needs component '" + std::string(proxyKey) +
      "', which is not running; start it (scc run starts the components a scenario names)");
}

}  // namespace scc::runtime
