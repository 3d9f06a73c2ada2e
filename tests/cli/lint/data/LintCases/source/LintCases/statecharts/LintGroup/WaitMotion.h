// User code of state WaitMotion: onEnter waits for a motion (SCC4005).
#pragma once

#include "WaitMotion.generated.h"

namespace LintGroup {

class WaitMotion : public WaitMotionGeneratedBase<WaitMotion> {
public:
  void onEnter() override;
};

}  // namespace LintGroup
