#include "ZeroForce.h"

#include <Eigen/Geometry>
#include <chrono>
#include <sstream>
#include <thread>

#include "runtime/StatechartClock.h"

namespace TCPControlGroup {

namespace {
constexpr int kSettleMs = 200, kTareSamples = 20;
constexpr float kSmoothing = 0.1f;  // per 2 ms cycle: a low-pass of about 20 ms on the force

// One control cycle: 2 ms of statechart (simulated) time, so that the compliance is the same at
// any --sim-speed (a wall-time sleep at --sim-speed max would leave one command on for many
// simulation steps, a delay that makes the force feedback loop ring).
void cycle(const scc::runtime::UserState& state) {
  const scc::runtime::Deadline next{std::chrono::milliseconds(2)};
  while (!next.passed() && !state.isRunningTaskStopped())
    std::this_thread::sleep_for(std::chrono::microseconds(100));
}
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
  Eigen::Vector3f external = Eigen::Vector3f::Zero();
  while (!isRunningTaskStopped()) {
    // The sensor frame is the hand's: turn the reading into the global frame of the TCP. The
    // reading is smoothed: single-step spikes of the simulated sensor would otherwise keep
    // resetting the hold and make the hand twitch.
    const Eigen::Matrix3f toGlobal = unit->tcpPose(chain).topLeftCorner<3, 3>();
    external += kSmoothing * (toGlobal * sensor->force(name) - tare_ - external);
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
      // The sensor reads what the hand exerts on it; the arm holds the hand, so a push on the
      // hand adds to the reading along the push (a hand pressed onto a table reads less weight):
      // yielding means moving along the change of the reading.
      unit->setTCPVelocity(chain, in.getgain() * external, Eigen::Vector3f::Zero());
    }
    if (deadline.passed()) {
      std::ostringstream why;
      why << "ZeroForce: external force on '" << name << "' still " << magnitude << " N after "
          << in.gettimeoutMs() << " ms";
      fail(why.str());
      return;
    }
    cycle(*this);
  }
}

void ZeroForce::onExit() {
  getTCPControlUnit()->stop(in.getchain());
}

}  // namespace TCPControlGroup
