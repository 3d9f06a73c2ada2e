// User code of state CheckHeld (group PickAndPlaceGroup): GraspObject's check that the hand holds
// the object it was asked to grasp, not a neighbour.
#pragma once

#include "CheckHeld.generated.h"

namespace PickAndPlaceGroup {

class CheckHeld : public CheckHeldGeneratedBase<CheckHeld> {
 public:
  void onEnter() override;
};

}  // namespace PickAndPlaceGroup
