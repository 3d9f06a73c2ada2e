// User code of state Sleepy: onExit sleeps (SCC4002).
#pragma once

#include "Sleepy.generated.h"

namespace LintGroup {

class Sleepy : public SleepyGeneratedBase<Sleepy> {
public:
  void onExit() override;
};

}  // namespace LintGroup
