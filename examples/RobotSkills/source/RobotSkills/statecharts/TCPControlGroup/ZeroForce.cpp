#include "ZeroForce.h"

#include <Eigen/Geometry>
#include <chrono>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace TCPControlGroup {

namespace {
constexpr int kSettleMs = 200, kTareSamples = 20;  // the tare: 20 readings 2 ms apart
constexpr float kSmoothing = 0.1f;  // per 2 ms cycle: a low-pass of about 20 ms on the force

// Waits `ms` of statechart (simulated) time; false when the state is stopped meanwhile. Every
// wait of the skill is on this clock, so that what it does is the same at any --sim-speed: a
// wall-time sleep at --sim-speed max lasts tens of simulated ms, more the faster the simulation
// and the busier the machine (one command on for many simulation steps makes the force loop ring;
// a tare whose samples are 2 ms of wall time apart spread over a second of robot time and took in
// a push that came meanwhile).
bool wait(const scc::runtime::UserState& state, int ms) {
  const scc::runtime::Deadline next{std::chrono::milliseconds(ms)};
  while (!next.passed()) {
    if (state.isRunningTaskStopped()) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return true;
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
  if (!wait(*this, kSettleMs)) return;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int i = 0; i < kTareSamples; ++i) {
    sum += unit->tcpPose(chain).topLeftCorner<3, 3>() * sensor->force(name);
    if (!wait(*this, 2)) return;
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
    wait(*this, 2);  // one control cycle
  }
}

void ZeroForce::onExit() {
  getTCPControlUnit()->stop(in.getchain());
}

}  // namespace TCPControlGroup
