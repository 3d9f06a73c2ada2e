#include "LocateObject.h"

namespace PickAndPlaceGroup {

void LocateObject::onEnter() {
  const std::string object = in.getobject();
  const auto pose = getObjectMemoryObserver()->objectPose(object);
  if (!pose) {
    fail("LocateObject: no object '" + object + "' in memory");
    return;
  }
  out.setposition(Eigen::Vector3f(pose->topRightCorner<3, 1>()));
  emit<Success>();
}

}  // namespace PickAndPlaceGroup
