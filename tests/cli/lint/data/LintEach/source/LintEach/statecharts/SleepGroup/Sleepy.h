// User code of state Sleepy: sleeps in onEnter, onExit and onBreak (SCC4002).
#pragma once

#include "Sleepy.generated.h"

namespace SleepGroup {

class Sleepy : public SleepyGeneratedBase<Sleepy> {
 public:
  void onEnter() override;
  void onExit() override;
  void onBreak() override;
};

}  // namespace SleepGroup
