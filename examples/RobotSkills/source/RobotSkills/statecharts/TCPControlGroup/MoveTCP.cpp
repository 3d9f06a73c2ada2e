#include "MoveTCP.h"

#include <Eigen/Geometry>
#include <chrono>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace TCPControlGroup {

namespace {

Eigen::Matrix4f targetOf(float x, float y, float z, float roll, float pitch, float yaw) {
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  pose.topLeftCorner<3, 3>() = (Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                                Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
                                Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX()))
                                   .toRotationMatrix();
  pose.topRightCorner<3, 1>() = Eigen::Vector3f(x, y, z);
  return pose;
}

}  // namespace

void MoveTCP::onEnter() {
  if (!(in.gettolerance() > 0)) {
    fail("MoveTCP: tolerance must be positive");
    return;
  }
  getTCPControlUnit()->moveTCPTo(
      in.getchain(),
      targetOf(in.getx(), in.gety(), in.getz(), in.getroll(), in.getpitch(), in.getyaw()),
      in.getorientation());
}

void MoveTCP::run() {
  auto unit = getTCPControlUnit();
  const std::string chain = in.getchain();
  const Eigen::Matrix4f target =
      targetOf(in.getx(), in.gety(), in.getz(), in.getroll(), in.getpitch(), in.getyaw());
  const float tolerance = in.gettolerance();
  float distance = 0, angle = 0;
  const auto within = [&] {
    const Eigen::Matrix4f now = unit->tcpPose(chain);
    distance = (now.topRightCorner<3, 1>() - target.topRightCorner<3, 1>()).norm();
    angle = Eigen::AngleAxisf(Eigen::Matrix3f(now.topLeftCorner<3, 3>() *
                                              target.topLeftCorner<3, 3>().transpose()))
                .angle();
    return distance <= tolerance && (!in.getorientation() || angle <= tolerance / 100);
  };
  // Timeouts on the statechart clock: simulated time when scc run drives the simulator.
  const scc::runtime::Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  while (!isRunningTaskStopped()) {
    if (within()) {
      emit<Success>();
      return;
    }
    if (deadline.passed()) {
      std::ostringstream why;
      why << "MoveTCP: TCP of '" << chain << "' is " << distance << " mm";
      if (in.getorientation()) why << " and " << angle << " rad";
      why << " from the target after " << in.gettimeoutMs() << " ms";
      fail(why.str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void MoveTCP::onExit() {
  auto unit = getTCPControlUnit();
  // Reached: the unit holds there already; otherwise the arm stops where it is.
  if (unit->isMoving(in.getchain())) unit->stop(in.getchain());
}

}  // namespace TCPControlGroup
