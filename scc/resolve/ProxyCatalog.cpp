#include "scc/resolve/ProxyCatalog.h"

#include <array>

namespace scc::resolve {
namespace {

constexpr std::array kProxies = {
    ProxyInfo{"kinematicUnit", "KinematicUnit", "getKinematicUnit",
              "joint position/velocity/torque control", "scc/runtime/components/KinematicUnit.h"},
    ProxyInfo{"kinematicUnitObserver", "KinematicUnitObserver", "getKinematicUnitObserver",
              "datafields jointangles.*, jointvelocities.*, jointtorques.*",
              "scc/runtime/components/KinematicUnitObserver.h"},
    ProxyInfo{"robotStateComponent", "RobotStateComponent", "getRobotStateComponent",
              "forward kinematics and frames", "scc/runtime/components/RobotStateComponent.h"},
    ProxyInfo{"tcpControlUnit", "TCPControlUnit", "getTCPControlUnit",
              "Cartesian TCP velocity and pose control", "scc/runtime/components/TCPControlUnit.h"},
    ProxyInfo{"handUnit", "HandUnit", "getHandUnit", "open, close and shape the hands",
              "scc/runtime/components/HandUnit.h"},
    ProxyInfo{"platformUnit", "PlatformUnit", "getPlatformUnit", "holonomic platform motion",
              "scc/runtime/components/PlatformUnit.h"},
    ProxyInfo{"platformUnitObserver", "PlatformUnitObserver", "getPlatformUnitObserver",
              "platform pose datafields", "scc/runtime/components/Misc.h"},
    ProxyInfo{"forceTorqueObserver", "ForceTorqueObserver", "getForceTorqueObserver",
              "datafields forces.*, torques.*", "scc/runtime/components/ForceTorqueObserver.h"},
    ProxyInfo{"objectMemoryObserver", "ObjectMemoryObserver", "getObjectMemoryObserver",
              "object and hand poses", "scc/runtime/components/ObjectMemoryObserver.h"},
    ProxyInfo{"conditionHandler", "ConditionHandler", "getConditionHandler",
              "installs conditions on observers", "scc/runtime/components/Misc.h"},
    ProxyInfo{"systemObserver", "SystemObserver", "getSystemObserver", "timers and counters",
              "scc/runtime/components/Misc.h"},
    ProxyInfo{"simulatorInterface", "Simulator", "getSimulatorInterface",
              "the simulated world (objects, reset)", "scc/runtime/components/Simulator.h"},
    ProxyInfo{"priorKnowledge", "PriorKnowledge", "getPriorKnowledge",
              "object classes known in advance", "scc/runtime/components/Memory.h"},
    ProxyInfo{"workingMemory", "WorkingMemory", "getWorkingMemory",
              "object instances seen by the robot", "scc/runtime/components/Memory.h"},
    ProxyInfo{"headIKUnit", "HeadIKUnit", "getHeadIKUnit", "gaze control (look at a point)",
              "scc/runtime/components/Misc.h"},
};

}  // namespace

std::span<const ProxyInfo> knownProxies() { return kProxies; }

std::optional<std::string_view> proxyMember(std::string_view value) {
  std::size_t dot = value.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == value.size()) return std::nullopt;
  return value.substr(dot + 1);
}

const ProxyInfo* findProxy(std::string_view value) {
  auto member = proxyMember(value);
  if (!member) return nullptr;
  for (const ProxyInfo& p : kProxies) {
    if (p.member == *member) return &p;
  }
  return nullptr;
}

}  // namespace scc::resolve
