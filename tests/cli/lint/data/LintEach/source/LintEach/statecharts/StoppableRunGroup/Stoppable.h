// User code of state Stoppable: loops in run() that check isRunningTaskStopped(), which lint
// accepts.
#pragma once

#include "Stoppable.generated.h"

namespace StoppableRunGroup {

class Stoppable : public StoppableGeneratedBase<Stoppable> {
 public:
  void run() override;
};

}  // namespace StoppableRunGroup
