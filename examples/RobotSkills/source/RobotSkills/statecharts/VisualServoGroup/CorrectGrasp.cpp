#include "CorrectGrasp.h"

#include <chrono>
#include <sstream>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace VisualServoGroup {

namespace {

constexpr float kMinContact = 1.0f;     // N: less is no contact to go by
constexpr float kBackoffSpeed = 50.0f;  // mm/s
constexpr int kSamples = 5;

void waitStatechart(std::chrono::milliseconds span, const scc::runtime::UserState& state) {
  const scc::runtime::Deadline until{span};
  while (!until.passed() && !state.isRunningTaskStopped())
    std::this_thread::sleep_for(std::chrono::microseconds(200));
}

}  // namespace

void CorrectGrasp::run() {
  auto unit = getTCPControlUnit();
  auto sensor = getForceTorqueObserver();
  const std::string chain = in.getchain(), name = in.getsensor();
  const Eigen::Vector3f rest = in.getrestForce();
  // What the hand exerts on the sensor beyond its weight, in the global frame.
  const auto external = [&] {
    return Eigen::Vector3f(unit->tcpPose(chain).topLeftCorner<3, 3>() * sensor->force(name) - rest);
  };
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int i = 0; i < kSamples && !isRunningTaskStopped(); ++i) {
    sum += external();
    waitStatechart(std::chrono::milliseconds(2), *this);
  }
  // The arm holds the hand, so the obstacle's push on it adds to the reading (see ZeroForce).
  const Eigen::Vector3f contact = sum / float(kSamples);
  if (contact.norm() < kMinContact) {
    std::ostringstream why;
    why << "CorrectGrasp: no contact force on '" << name << "' to correct from (" << contact.norm()
        << " N)";
    fail(why.str());
    return;
  }
  const Eigen::Vector3f away = contact.normalized();
  const Eigen::Vector3f offset = in.getoffset() + in.getclearance() * away;
  if (offset.norm() > in.getmaxOffset()) {
    std::ostringstream why;
    why << "CorrectGrasp: the corrected grasp pose would be " << offset.norm()
        << " mm from the object (maxOffset " << in.getmaxOffset() << ")";
    fail(why.str());
    return;
  }
  // Off the obstacle first, so that the next approach does not start in contact (its condition
  // would fire at once).
  unit->setTCPVelocity(chain, kBackoffSpeed * away, Eigen::Vector3f::Zero());
  const scc::runtime::Deadline backoff{std::chrono::milliseconds(300)};
  while (!backoff.passed() && !isRunningTaskStopped() && external().norm() > kMinContact)
    waitStatechart(std::chrono::milliseconds(5), *this);
  waitStatechart(std::chrono::milliseconds(50), *this);  // a little clearance beyond the contact
  unit->stop(chain);
  out.setoffset(offset);
  out.setcontactForce(contact);
  emit<Success>();
}

void CorrectGrasp::onExit() {
  getTCPControlUnit()->stop(in.getchain());
}

}  // namespace VisualServoGroup
