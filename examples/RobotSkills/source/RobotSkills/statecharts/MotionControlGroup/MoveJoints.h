// User code of state MoveJoints (group MotionControlGroup): joints to target angles (Position
// mode), or driven at velocities until targets or for a duration (Velocity mode).
#pragma once

#include <memory>

#include "JointVelocityDrive.h"
#include "MoveJoints.generated.h"

namespace MotionControlGroup {

class MoveJoints : public MoveJointsGeneratedBase<MoveJoints> {
 public:
  // Position mode commands the targets and installs the "all joints there" condition (Box 1
  // style): the observer decides when Success fires, no polling. Velocity mode starts the joints.
  void onEnter() override;
  // Position mode: only the timeout, then fails naming the joints that are still off. Velocity
  // mode: stops each joint at its target (or all after durationMs), and the timeout.
  void run() override;
  void onExit() override;

 private:
  void runVelocity();
  std::unique_ptr<JointVelocityDrive> drive_;  // Velocity mode only
};

}  // namespace MotionControlGroup
