#include "MovePlatform.h"

#include "scc/runtime/StatechartClock.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <thread>

namespace PlatformGroup {

void MovePlatform::onEnter() {
  getPlatformUnit()->moveTo(in.getx(), in.gety(), in.getyaw(), in.getpositionalAccuracy(),
                            in.getorientationalAccuracy());
}

void MovePlatform::run() {
  auto state = getRobotStateComponent();
  const std::string base = state->rootFrame();
  const ::scc::runtime::Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  float distance = 0, yawError = 0;
  while (!isRunningTaskStopped()) {
    const Eigen::Matrix4f pose = state->globalPose(base);
    distance = std::hypot(pose(0, 3) - in.getx(), pose(1, 3) - in.gety());
    yawError = std::abs(std::remainder(std::atan2(pose(1, 0), pose(0, 0)) - in.getyaw(),
                                       2 * std::numbers::pi_v<float>));
    if (distance <= in.getpositionalAccuracy() && yawError <= in.getorientationalAccuracy()) {
      emit<Success>();
      return;
    }
    if (deadline.passed()) {
      getPlatformUnit()->stop();
      std::ostringstream why;
      why << "MovePlatform: " << distance << " mm and " << yawError << " rad from the target after "
          << in.gettimeoutMs() << " ms";
      fail(why.str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void MovePlatform::onBreak() {
  getPlatformUnit()->stop();
}

}  // namespace PlatformGroup
