#pragma once
// The components that travel over Ice, by the C++ interface a state asks for
// (getComponent<T>) and by the name scc's proxy catalogue gives them (scc/resolve/
// ProxyCatalog: "HandUnit" for <Proxy value="RobotAPIInterfaces.handUnit"/>): what serves one
// and what calls one. A component not listed here (Simulator, HeadIKUnit, memories, ...)
// stays in the process that has it.
#include <memory>
#include <span>
#include <string_view>
#include <typeindex>

#include <Ice/Ice.h>

namespace scc::wire {

struct ComponentKind {
  std::string_view component;  // "HandUnit"
  std::type_index type;        // typeid(components::HandUnit)
  // `object` points to the C++ interface `type` (as a ComponentDirectory returns it).
  std::shared_ptr<Ice::Object> (*servant)(const std::shared_ptr<void>& object);
  // A client of interface `type`, as a ComponentDirectory returns it.
  std::shared_ptr<void> (*client)(const std::shared_ptr<Ice::ObjectPrx>& proxy);
};

std::span<const ComponentKind> componentKinds();
const ComponentKind* findComponentKind(std::type_index type);
const ComponentKind* findComponentKind(std::string_view component);

}  // namespace scc::wire
