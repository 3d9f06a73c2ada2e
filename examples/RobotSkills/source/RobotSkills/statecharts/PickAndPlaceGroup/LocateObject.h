// User code of state LocateObject (group PickAndPlaceGroup): an object's position from memory.
#pragma once

#include "LocateObject.generated.h"

namespace PickAndPlaceGroup {

class LocateObject : public LocateObjectGeneratedBase<LocateObject> {
 public:
  void onEnter() override;
};

}  // namespace PickAndPlaceGroup
