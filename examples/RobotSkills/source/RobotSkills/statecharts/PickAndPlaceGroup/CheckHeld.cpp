#include "CheckHeld.h"

namespace PickAndPlaceGroup {

void CheckHeld::onEnter() {
  if (in.getheldObject() != in.getobject()) {
    fail("GraspObject: the hand holds '" + in.getheldObject() + "', not '" + in.getobject() + "'");
    return;
  }
  emit<Success>();
}

}  // namespace PickAndPlaceGroup
