#include "StopRobot.h"

namespace MotionControlGroup {

void StopRobot::onEnter() {
  auto unit = getKinematicUnit();
  std::map<std::string, ::scc::components::ControlMode> hold;
  for (const std::string& joint : unit->jointNames())
    hold[joint] = ::scc::components::ControlMode::Position;
  unit->switchControlMode(hold);
  emit<Success>();
}

}  // namespace MotionControlGroup
