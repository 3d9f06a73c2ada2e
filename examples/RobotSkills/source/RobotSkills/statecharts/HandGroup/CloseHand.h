// User code of state CloseHand (group HandGroup): close a hand; what it holds is an output.
#pragma once

#include "CloseHand.generated.h"

namespace HandGroup {

class CloseHand : public CloseHandGeneratedBase<CloseHand> {
 public:
  void onEnter() override;
  // Waits until the fingers have closed or stalled on an object, then reports the object.
  void run() override;
};

}  // namespace HandGroup
