#include "scc/sim/units/SimRobotStateComponent.h"

#include <stdexcept>

namespace scc::sim {

Eigen::Matrix4f SimRobotStateComponent::globalPose(const std::string& frame) const {
  const RobotModel& model = *world_.robot();
  if (!model.hasFrame(frame))
    throw std::out_of_range("RobotStateComponent: robot '" + model.name() + "' has no frame '" +
                            frame + "'");
  JointValues q;
  Eigen::Matrix4f base;
  world_.readSnapshot([&](const Snapshot& s) {
    q = s.jointAngleMap();
    base = s.linkPoses[std::size_t(model.rootLink())];
  });
  return model.framePose(frame, q, base);
}

}  // namespace scc::sim
