#pragma once
// The robot components over Ice, one pair per interface of runtime/components/*.h: a servant
// serves a C++ component object as its Slice interface (runtime/ice/Components.ice); a client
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
#include "scc/runtime/ice/Components.h"

namespace scc::wire {

std::shared_ptr<Ice::Object> makeKinematicUnitServant(
    std::shared_ptr<components::KinematicUnit> unit);
std::shared_ptr<components::KinematicUnit> makeKinematicUnitClient(
    std::shared_ptr<KinematicUnitPrx> proxy);

std::shared_ptr<Ice::Object> makeHandUnitServant(std::shared_ptr<components::HandUnit> unit);
std::shared_ptr<components::HandUnit> makeHandUnitClient(std::shared_ptr<HandUnitPrx> proxy);

std::shared_ptr<Ice::Object> makePlatformUnitServant(
    std::shared_ptr<components::PlatformUnit> unit);
std::shared_ptr<components::PlatformUnit> makePlatformUnitClient(
    std::shared_ptr<PlatformUnitPrx> proxy);

std::shared_ptr<Ice::Object> makeTCPControlUnitServant(
    std::shared_ptr<components::TCPControlUnit> unit);
std::shared_ptr<components::TCPControlUnit> makeTCPControlUnitClient(
    std::shared_ptr<TCPControlUnitPrx> proxy);

std::shared_ptr<Ice::Object> makeRobotStateComponentServant(
    std::shared_ptr<components::RobotStateComponent> c);
std::shared_ptr<components::RobotStateComponent> makeRobotStateComponentClient(
    std::shared_ptr<RobotStateComponentPrx> proxy);

// Observers: their datafields are read over Ice; conditions on them are installed where the
// observer runs (Components.ice).
std::shared_ptr<Ice::Object> makeKinematicUnitObserverServant(
    std::shared_ptr<components::KinematicUnitObserver> o);
std::shared_ptr<components::KinematicUnitObserver> makeKinematicUnitObserverClient(
    std::shared_ptr<KinematicUnitObserverPrx> proxy);

std::shared_ptr<Ice::Object> makeForceTorqueObserverServant(
    std::shared_ptr<components::ForceTorqueObserver> o);
std::shared_ptr<components::ForceTorqueObserver> makeForceTorqueObserverClient(
    std::shared_ptr<ForceTorqueObserverPrx> proxy);

std::shared_ptr<Ice::Object> makeObjectMemoryObserverServant(
    std::shared_ptr<components::ObjectMemoryObserver> o);
std::shared_ptr<components::ObjectMemoryObserver> makeObjectMemoryObserverClient(
    std::shared_ptr<ObjectMemoryObserverPrx> proxy);

}  // namespace scc::wire
