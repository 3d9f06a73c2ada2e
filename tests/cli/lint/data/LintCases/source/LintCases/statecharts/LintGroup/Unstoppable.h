// User code of state Unstoppable: run() with a loop that never checks for a stop (SCC4006), and one that does.
#pragma once

#include "Unstoppable.generated.h"

namespace LintGroup {

class Unstoppable : public UnstoppableGeneratedBase<Unstoppable> {
public:
  void run() override;
};

}  // namespace LintGroup
