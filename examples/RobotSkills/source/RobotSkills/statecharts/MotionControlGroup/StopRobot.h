// User code of state StopRobot (group MotionControlGroup): every joint holds where it is.
#pragma once

#include "StopRobot.generated.h"

namespace MotionControlGroup {

class StopRobot : public StopRobotGeneratedBase<StopRobot> {
 public:
  // Switching to position mode without a target holds the current angles (KinematicUnit), which
  // also ends any velocity or torque command.
  void onEnter() override;
};

}  // namespace MotionControlGroup
