// User code of state MoveJoints (group MotionControlGroup): joints to target angles.
#pragma once

#include "MoveJoints.generated.h"

namespace MotionControlGroup {

class MoveJoints : public MoveJointsGeneratedBase<MoveJoints> {
 public:
  // Commands the targets and installs the "all joints there" condition (Box 1 style): the
  // observer decides when Success fires, no polling.
  void onEnter() override;
  // Only the timeout: waits, then fails naming the joints that are still off.
  void run() override;
  void onExit() override;
};

}  // namespace MotionControlGroup
