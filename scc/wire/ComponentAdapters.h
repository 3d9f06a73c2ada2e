#pragma once
// The robot components over Ice, one pair per interface of runtime/components/*.h: a servant
// serves a C++ component object as its Slice interface (wire/Components.ice); a client
// implements the same C++ interface by calling the proxy, so user code cannot tell a remote
// component from a local one (except in speed). Errors: see ComponentWire.h.
#include <memory>

#include <Ice/Ice.h>

#include "scc/runtime/components/ForceTorqueObserver.h"
#include "scc/runtime/components/HandUnit.h"
#include "scc/runtime/components/KinematicUnit.h"
#include "scc/runtime/components/KinematicUnitObserver.h"
#include "scc/runtime/components/ObjectMemoryObserver.h"
#include "scc/runtime/components/PlatformUnit.h"
#include "scc/runtime/components/RobotStateComponent.h"
#include "scc/runtime/components/TCPControlUnit.h"
#include "scc/wire/Components.h"

namespace scc::wire {

// make<Component>Servant and make<Component>Client for every row of Components.def with
// OVER_ICE 1, defined in Ice<Component>.cpp (the observers' in IceObservers.cpp). Observers:
// their datafields are read over Ice; conditions on them are installed where the observer runs
// (Components.ice).
#define SCC_ADAPTERS_0(Component)
#define SCC_ADAPTERS_1(Component)                                 \
  std::shared_ptr<Ice::Object> make##Component##Servant(          \
      std::shared_ptr<components::Component> component);          \
  std::shared_ptr<components::Component> make##Component##Client( \
      std::shared_ptr<Component##Prx> proxy);
#define SCC_COMPONENT(member, Component, getter, header, overIce, summary) \
  SCC_ADAPTERS_##overIce(Component)
#include "scc/model/Components.def"
#undef SCC_COMPONENT
#undef SCC_ADAPTERS_1
#undef SCC_ADAPTERS_0

}  // namespace scc::wire
