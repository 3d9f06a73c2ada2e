// User code of state ShapeHand (group HandGroup): a named hand shape of the robot's side file.
#pragma once

#include "ShapeHand.generated.h"

namespace HandGroup {

class ShapeHand : public ShapeHandGeneratedBase<ShapeHand> {
 public:
  // An unknown hand or shape throws: Failure naming it (and the shapes the hand has).
  void onEnter() override;
  // Success once the fingers have reached the shape or stalled on an object.
  void run() override;
};

}  // namespace HandGroup
