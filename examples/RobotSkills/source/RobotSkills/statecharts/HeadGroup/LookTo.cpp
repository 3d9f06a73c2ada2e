#include "LookTo.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace HeadGroup {

using ::scc::components::ControlMode;

namespace {

// The angle between the camera's x axis and the direction from the camera to `target`.
float gazeError(const Eigen::Matrix4f& camera, const Eigen::Vector3f& target) {
  const Eigen::Vector3f to = target - camera.topRightCorner<3, 1>();
  const Eigen::Vector3f gaze = camera.block<3, 1>(0, 0);
  return std::atan2(gaze.cross(to).norm(), gaze.dot(to));
}

}  // namespace

void LookTo::onEnter() {
  if (!(in.gettolerance() > 0)) {
    fail("LookTo: tolerance must be positive");
    return;
  }
  const std::string camera = in.getcamera();
  const Eigen::Matrix4f pose = getRobotStateComponent()->globalPose(camera);  // unknown: throws
  if ((in.gettarget() - pose.topRightCorner<3, 1>()).norm() < 1) {
    fail("LookTo: the target is at the camera '" + camera + "'");
    return;
  }
  auto unit = getKinematicUnit();
  const std::vector<std::string> joints{in.getpanJoint(), in.gettiltJoint()};
  unit->requestJoints(joints);  // an unknown joint throws: Failure naming it
  unit->switchControlMode({{joints[0], ControlMode::Position}, {joints[1], ControlMode::Position}});
}

void LookTo::run() {
  auto state = getRobotStateComponent();
  auto unit = getKinematicUnit();
  auto observer = getKinematicUnitObserver();
  const std::string camera = in.getcamera(), pan = in.getpanJoint(), tilt = in.gettiltJoint();
  const Eigen::Vector3f target = in.gettarget();
  const ::scc::runtime::Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  float error = 0;
  while (!isRunningTaskStopped()) {
    const Eigen::Matrix4f pose = state->globalPose(camera);
    error = gazeError(pose, target);
    out.setgazeError(error);
    if (error <= in.gettolerance()) {
      emit<Success>();
      return;
    }
    if (deadline.passed()) {
      const auto angles = observer->jointAngles();
      std::ostringstream why;
      why << "LookTo: gaze " << error << " rad off the target after " << in.gettimeoutMs()
          << " ms (" << pan << " at " << angles.at(pan) << ", " << tilt << " at " << angles.at(tilt)
          << ")";
      fail(why.str());
      return;
    }
    // The target in the camera frame: its azimuth turns the pan joint (about the camera's z),
    // its elevation the tilt joint (about its y: positive turns the gaze down).
    const Eigen::Vector3f v =
        pose.topLeftCorner<3, 3>().transpose() * (target - pose.topRightCorner<3, 1>());
    const float azimuth = std::atan2(v.y(), v.x());
    const float depression = std::atan2(-v.z(), std::hypot(v.x(), v.y()));
    const auto angles = observer->jointAngles();
    unit->setJointAngles({{pan, angles.at(pan) + azimuth}, {tilt, angles.at(tilt) + depression}});
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void LookTo::onExit() {
  // The joints hold their last targets (position mode); only the request ends.
  getKinematicUnit()->releaseJoints({in.getpanJoint(), in.gettiltJoint()});
}

}  // namespace HeadGroup
