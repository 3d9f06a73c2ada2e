// User code of state Unstoppable: loops in run() that never check isRunningTaskStopped() (SCC4006).
#pragma once

#include "Unstoppable.generated.h"

namespace RunUnstoppableGroup {

class Unstoppable : public UnstoppableGeneratedBase<Unstoppable> {
 public:
  void run() override;
};

}  // namespace RunUnstoppableGroup
