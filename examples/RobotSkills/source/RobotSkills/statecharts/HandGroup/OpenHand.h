// User code of state OpenHand (group HandGroup): open a hand, releasing what it holds.
#pragma once

#include "OpenHand.generated.h"

namespace HandGroup {

class OpenHand : public OpenHandGeneratedBase<OpenHand> {
 public:
  void onEnter() override;
  // Waits for the fingers to be open (the hand unit's answer), then Success.
  void run() override;
};

}  // namespace HandGroup
