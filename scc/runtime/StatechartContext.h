#pragma once
// A group's context (paper 3.3.6): its configuration for the active profile and the
// components (proxies) its states use. The generated <Group>StatechartContext wraps it with
// one typed getter per Proxy.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>

#include "scc/runtime/Program.h"

namespace scc::runtime {

// Gives components to contexts: scc run registers the simulated units here (scc-run(1),
// SIMULATED ROBOTS).
class ComponentDirectory {
 public:
  virtual ~ComponentDirectory() = default;
  // The component behind a proxy key ("RobotAPIInterfaces.kinematicUnit"), or null.
  [[nodiscard]] virtual std::shared_ptr<void> find(std::string_view proxyKey,
                                                   std::type_index type) const = 0;
};

class StatechartContext {
 public:
  StatechartContext(const GroupRuntime& group, const ComponentDirectory* components)
      : group_(group), components_(components) {}

  [[nodiscard]] const std::string& groupName() const { return group_.name; }
  // A configuration property: "KinematicUnitName" finds
  // "ArmarX.<Group>RemoteStateOfferer.KinematicUnitName"; a full key is found as written.
  [[nodiscard]] std::optional<std::string> getProperty(std::string_view name) const;

  // The component of type T for a proxy key; throws std::runtime_error naming the key when
  // none is available (the state then fails).
  template <typename T>
  [[nodiscard]] std::shared_ptr<T> getComponent(std::string_view proxyKey) const {
    std::shared_ptr<void> p =
        components_ != nullptr ? components_->find(proxyKey, typeid(T)) : nullptr;
    if (!p) throwMissing(proxyKey);
    return std::static_pointer_cast<T>(p);
  }

 private:
  [[noreturn]] void throwMissing(std::string_view proxyKey) const;
  const GroupRuntime& group_;
  const ComponentDirectory* components_;
};

}  // namespace scc::runtime
