// User code of state WaitMotion: calls into a unit that wait for a motion to finish (SCC4005).
#pragma once

#include "WaitMotion.generated.h"

namespace WaitForMotionGroup {

class WaitMotion : public WaitMotionGeneratedBase<WaitMotion> {
 public:
  void onEnter() override;
  void onBreak() override;
};

}  // namespace WaitForMotionGroup
