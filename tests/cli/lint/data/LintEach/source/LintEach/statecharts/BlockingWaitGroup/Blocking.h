// User code of state Blocking: waits for a future, a condition variable, a thread and a process
// (SCC4003).
#pragma once

#include "Blocking.generated.h"

namespace BlockingWaitGroup {

class Blocking : public BlockingGeneratedBase<Blocking> {
 public:
  void onEnter() override;
  void onExit() override;
  void onBreak() override;
};

}  // namespace BlockingWaitGroup
