// User code of state MovePlatform (group PlatformGroup): drive the platform to a global pose.
#pragma once

#include "MovePlatform.generated.h"

namespace PlatformGroup {

class MovePlatform : public MovePlatformGeneratedBase<MovePlatform> {
 public:
  void onEnter() override;
  // Watches the platform's pose (RobotStateComponent) until it is within the accuracies.
  void run() override;
  // Leaving early (a timeout, a parent's transition) must not leave the platform driving.
  void onBreak() override;
};

}  // namespace PlatformGroup
