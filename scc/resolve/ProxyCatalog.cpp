#include "scc/resolve/ProxyCatalog.h"

#include <array>

namespace scc::resolve {
namespace {

constexpr std::array kProxies = {
    ProxyInfo{"kinematicUnit", "KinematicUnit", "getKinematicUnit", "joint position/velocity/torque control"},
    ProxyInfo{"kinematicUnitObserver", "KinematicUnitObserver", "getKinematicUnitObserver",
              "datafields jointangles.*, jointvelocities.*, jointtorques.*"},
    ProxyInfo{"robotStateComponent", "RobotStateComponent", "getRobotStateComponent", "forward kinematics and frames"},
    ProxyInfo{"tcpControlUnit", "TCPControlUnit", "getTCPControlUnit", "Cartesian TCP velocity and pose control"},
    ProxyInfo{"handUnit", "HandUnit", "getHandUnit", "open, close and shape the hands"},
    ProxyInfo{"platformUnit", "PlatformUnit", "getPlatformUnit", "holonomic platform motion"},
    ProxyInfo{"platformUnitObserver", "PlatformUnitObserver", "getPlatformUnitObserver", "platform pose datafields"},
    ProxyInfo{"forceTorqueObserver", "ForceTorqueObserver", "getForceTorqueObserver", "datafields forces.*, torques.*"},
    ProxyInfo{"objectMemoryObserver", "ObjectMemoryObserver", "getObjectMemoryObserver", "object and hand poses"},
    ProxyInfo{"conditionHandler", "ConditionHandler", "getConditionHandler", "installs conditions on observers"},
    ProxyInfo{"systemObserver", "SystemObserver", "getSystemObserver", "timers and counters"},
    ProxyInfo{"simulatorInterface", "Simulator", "getSimulatorInterface", "the simulated world (objects, reset)"},
    ProxyInfo{"priorKnowledge", "PriorKnowledge", "getPriorKnowledge", "object classes known in advance"},
    ProxyInfo{"workingMemory", "WorkingMemory", "getWorkingMemory", "object instances seen by the robot"},
    ProxyInfo{"headIKUnit", "HeadIKUnit", "getHeadIKUnit", "gaze control (look at a point)"},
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
