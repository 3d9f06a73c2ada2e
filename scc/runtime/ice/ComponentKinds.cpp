#include "scc/runtime/ice/ComponentKinds.h"

#include <vector>

#include "scc/runtime/ice/ComponentAdapters.h"

namespace scc::wire {

namespace {

// One row per interface: the C++ type T, its Slice proxy P, and the adapter factories.
template <typename T, typename P, std::shared_ptr<Ice::Object> (*MakeServant)(std::shared_ptr<T>),
          std::shared_ptr<T> (*MakeClient)(std::shared_ptr<P>)>
ComponentKind kind(std::string_view component) {
  return ComponentKind{component, typeid(T),
                       [](const std::shared_ptr<void>& object) {
                         return MakeServant(std::static_pointer_cast<T>(object));
                       },
                       [](const std::shared_ptr<Ice::ObjectPrx>& proxy) -> std::shared_ptr<void> {
                         return MakeClient(Ice::uncheckedCast<P>(proxy));
                       }};
}

const std::vector<ComponentKind>& table() {
  namespace c = components;
  static const std::vector<ComponentKind> kinds = {
      kind<c::KinematicUnit, KinematicUnitPrx, makeKinematicUnitServant, makeKinematicUnitClient>(
          "KinematicUnit"),
      kind<c::HandUnit, HandUnitPrx, makeHandUnitServant, makeHandUnitClient>("HandUnit"),
      kind<c::PlatformUnit, PlatformUnitPrx, makePlatformUnitServant, makePlatformUnitClient>(
          "PlatformUnit"),
      kind<c::TCPControlUnit, TCPControlUnitPrx, makeTCPControlUnitServant,
           makeTCPControlUnitClient>("TCPControlUnit"),
      kind<c::RobotStateComponent, RobotStateComponentPrx, makeRobotStateComponentServant,
           makeRobotStateComponentClient>("RobotStateComponent"),
      kind<c::KinematicUnitObserver, KinematicUnitObserverPrx, makeKinematicUnitObserverServant,
           makeKinematicUnitObserverClient>("KinematicUnitObserver"),
      kind<c::ForceTorqueObserver, ForceTorqueObserverPrx, makeForceTorqueObserverServant,
           makeForceTorqueObserverClient>("ForceTorqueObserver"),
      kind<c::ObjectMemoryObserver, ObjectMemoryObserverPrx, makeObjectMemoryObserverServant,
           makeObjectMemoryObserverClient>("ObjectMemoryObserver"),
  };
  return kinds;
}

}  // namespace

std::span<const ComponentKind> componentKinds() {
  return table();
}

const ComponentKind* findComponentKind(std::type_index type) {
  for (const ComponentKind& k : table()) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

const ComponentKind* findComponentKind(std::string_view component) {
  for (const ComponentKind& k : table()) {
    if (k.component == component) return &k;
  }
  return nullptr;
}

}  // namespace scc::wire
