// User code of state GuardedServo (group VisualServoGroup): VisualServo (its substate) wrapped in
// a collision condition, the reactive part of paper figure 14.
#pragma once

#include "GuardedServo.generated.h"

namespace VisualServoGroup {

class GuardedServo : public GuardedServoGeneratedBase<GuardedServo> {
 public:
  // Takes the sensor's reading now as the rest (the hand's own weight) and installs
  //   ForceTorqueObserver.forces.<sensor> magnitudeLarger(|rest| + forceThreshold)
  // for Collision: when the hand hits something, the condition fires, this state is left and
  // the servo inside it is broken (its onBreak runs). Outputs the rest in the global frame.
  void onEnter() override;
};

}  // namespace VisualServoGroup
