#include "VisualServo.h"

#include <Eigen/Geometry>
#include <chrono>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace VisualServoGroup {

namespace {

constexpr auto kCycle = std::chrono::milliseconds(10);  // statechart (simulated) time
constexpr float kOrientationGain = 2.0f;                // 1/s: rad/s per rad of tilt

Eigen::Vector3f positionOf(const Eigen::Matrix4f& pose) {
  return pose.topRightCorner<3, 1>();
}

}  // namespace

void VisualServo::onEnter() {
  if (!(in.gettolerance() > 0) || !(in.getgain() > 0) || !(in.getmaxSpeed() > 0)) {
    fail("VisualServo: tolerance, gain and maxSpeed must be positive");
    return;
  }
  (void)getTCPControlUnit()->tcpPose(in.getchain());  // an unknown chain throws, naming it
  if (!getObjectMemoryObserver()->objectPose(in.getobject())) {
    fail("VisualServo: no object '" + in.getobject() + "' in ObjectMemory");
    return;
  }
  checked_ = true;
}

void VisualServo::run() {
  if (!checked_) return;
  auto unit = getTCPControlUnit();
  auto memory = getObjectMemoryObserver();
  const std::string chain = in.getchain(), object = in.getobject();
  const Eigen::Vector3f offset = in.getoffset();
  const float tolerance = in.gettolerance(), gain = in.getgain(), maxSpeed = in.getmaxSpeed();
  // Timeouts and the control cycle on the statechart clock: simulated time on the simulator, so
  // the loop behaves the same at any --sim-speed.
  const scc::runtime::Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  // The hand keeps the orientation it had at entry: only the position is servoed, and the
  // orientation error that the velocity control accumulates (under gravity) is corrected.
  const Eigen::Matrix3f orientation = unit->tcpPose(chain).topLeftCorner<3, 3>();
  while (!isRunningTaskStopped()) {
    const auto pose = memory->objectPose(object);
    if (!pose) {
      fail("VisualServo: object '" + object + "' is no longer in ObjectMemory");
      return;
    }
    const Eigen::Vector3f target = positionOf(*pose) + offset;
    const Eigen::Matrix4f now = unit->tcpPose(chain);
    const Eigen::Vector3f tcp = positionOf(now);
    const Eigen::Vector3f error = target - tcp;
    out.settarget(target);
    out.settcpPosition(tcp);
    if (error.norm() <= tolerance) {
      unit->stop(chain);
      emit<Success>();
      return;
    }
    if (deadline.passed()) {
      std::ostringstream why;
      why << "VisualServo: TCP of '" << chain << "' is " << error.norm()
          << " mm from its target at '" << object << "' after " << in.gettimeoutMs() << " ms";
      fail(why.str());
      return;
    }
    Eigen::Vector3f velocity = gain * error;
    if (velocity.norm() > maxSpeed) velocity *= maxSpeed / velocity.norm();
    const Eigen::AngleAxisf tilt(
        Eigen::Matrix3f(orientation * now.topLeftCorner<3, 3>().transpose()));
    unit->setTCPVelocity(chain, velocity, kOrientationGain * tilt.angle() * tilt.axis());
    const scc::runtime::Deadline next{kCycle};
    while (!next.passed() && !isRunningTaskStopped())
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void VisualServo::onBreak() {
  if (!checked_) return;
  getTCPControlUnit()->stop(in.getchain());
  out.settcpPosition(positionOf(getTCPControlUnit()->tcpPose(in.getchain())));
  checked_ = false;
}

void VisualServo::onExit() {
  if (checked_) getTCPControlUnit()->stop(in.getchain());
  checked_ = false;
}

}  // namespace VisualServoGroup
