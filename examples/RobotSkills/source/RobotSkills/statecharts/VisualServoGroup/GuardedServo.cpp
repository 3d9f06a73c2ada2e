#include "GuardedServo.h"

namespace VisualServoGroup {

void GuardedServo::onEnter() {
  if (!(in.getforceThreshold() > 0)) {
    fail("GuardedServo: forceThreshold must be positive");
    return;
  }
  auto sensor = getForceTorqueObserver();
  const Eigen::Vector3f rest = sensor->force(in.getsensor());  // an unknown sensor throws
  const Eigen::Matrix3f toGlobal =
      getTCPControlUnit()->tcpPose(in.getchain()).topLeftCorner<3, 3>();
  out.setoffset(in.getoffset());
  out.setrestForce(Eigen::Vector3f(toGlobal * rest));
  // The magnitude, not a component: a contact from any side counts. The servo keeps the hand's
  // orientation, so its weight keeps its share of the magnitude.
  installConditionFor<Collision>(
      ::scc::runtime::Literal(sensor->observerName(), "forces", in.getsensor(), "magnitudeLarger",
                              {double(rest.norm() + in.getforceThreshold())}));
}

}  // namespace VisualServoGroup
