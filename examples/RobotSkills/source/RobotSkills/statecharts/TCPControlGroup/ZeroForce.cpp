#include "ZeroForce.h"

#include <Eigen/Geometry>
#include <chrono>
#include <sstream>
#include <thread>

#include "runtime/StatechartClock.h"

namespace TCPControlGroup {

namespace {
constexpr int kSettleMs = 200, kTareSamples = 20;
}  // namespace

void ZeroForce::onEnter() {
  if (!(in.getthreshold() > 0) || !(in.getgain() > 0)) {
    fail("ZeroForce: threshold and gain must be positive");
    return;
  }
  // Tared in the global frame, where the hand's weight does not turn with the hand.
  const Eigen::Matrix3f toGlobal =
      getTCPControlUnit()->tcpPose(in.getchain()).topLeftCorner<3, 3>();  // unknown chain throws
  tare_ = toGlobal * getForceTorqueObserver()->force(in.getsensor());     // unknown sensor throws
}

void ZeroForce::run() {
  using scc::runtime::Deadline;
  auto unit = getTCPControlUnit();
  auto sensor = getForceTorqueObserver();
  const std::string chain = in.getchain(), name = in.getsensor();
  const Deadline deadline{std::chrono::milliseconds(in.gettimeoutMs())};
  // The tare again after a short settle, averaged: a reading taken while the arm still swings
  // (right after a motion) would count its swing as a push.
  for (const Deadline settle{std::chrono::milliseconds(kSettleMs)}; !settle.passed();) {
    if (isRunningTaskStopped()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int i = 0; i < kTareSamples; ++i) {
    sum += unit->tcpPose(chain).topLeftCorner<3, 3>() * sensor->force(name);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  tare_ = sum / float(kTareSamples);
  bool calm = false;  // the force is below the threshold, since `held` was set
  Deadline held{std::chrono::milliseconds(0)};
  float magnitude = 0;
  while (!isRunningTaskStopped()) {
    // The sensor frame is the hand's: turn the reading into the global frame of the TCP.
    const Eigen::Matrix3f toGlobal = unit->tcpPose(chain).topLeftCorner<3, 3>();
    const Eigen::Vector3f external = toGlobal * sensor->force(name) - tare_;
    magnitude = external.norm();
    if (magnitude < in.getthreshold()) {
      unit->setTCPVelocity(chain, Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero());
      if (!calm) held = Deadline{std::chrono::milliseconds(in.getholdMs())};
      calm = true;
      if (held.passed()) {
        emit<Success>();
        return;
      }
    } else {
      calm = false;
      // The sensor reads what the hand exerts on it: a push on the hand reads against the push,
      // so yielding means moving against the reading.
      unit->setTCPVelocity(chain, -in.getgain() * external, Eigen::Vector3f::Zero());
    }
    if (deadline.passed()) {
      std::ostringstream why;
      why << "ZeroForce: external force on '" << name << "' still " << magnitude << " N after "
          << in.gettimeoutMs() << " ms";
      fail(why.str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ZeroForce::onExit() {
  getTCPControlUnit()->stop(in.getchain());
}

}  // namespace TCPControlGroup
