#pragma once
// The components that travel over Ice (the rows of scc/model/Components.def with OVER_ICE 1),
// by the C++ interface a state asks for (getComponent<T>) and by the component name of the
// proxy catalogue ("HandUnit" for <Proxy value="RobotAPIInterfaces.handUnit"/>): what serves
// one and what calls one. The others (Simulator, HeadIKUnit, memories, ...) stay in the
// process that has them.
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
