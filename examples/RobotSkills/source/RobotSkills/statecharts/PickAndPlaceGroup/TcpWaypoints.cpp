#include "TcpWaypoints.h"

namespace PickAndPlaceGroup {

void TcpWaypoints::onEnter() {
  const Eigen::Vector3f at = in.getposition() + in.getoffset();
  const Eigen::Vector3f pre = at + in.getapproach();
  out.setatX(at.x());
  out.setatY(at.y());
  out.setatZ(at.z());
  out.setpreX(pre.x());
  out.setpreY(pre.y());
  out.setpreZ(pre.z());
  emit<Success>();
}

}  // namespace PickAndPlaceGroup
