// User code of state ZeroForce (group TCPControlGroup): a compliant hold of a TCP.
#pragma once

#include <Eigen/Core>

#include "ZeroForce.generated.h"

namespace TCPControlGroup {

class ZeroForce : public ZeroForceGeneratedBase<ZeroForce> {
 public:
  // Checks the chain and the sensor (unknown ones fail at once, naming them).
  void onEnter() override;
  // Tares the sensor 200 ms after entry (averaged, global frame: the hand's own weight counts
  // as no force), then moves the TCP along the external force (gain mm/s per N) so a push moves the
  // hand away, until the force has stayed below the threshold for holdMs: Success; Failure at the
  // timeout with the force left. The force is low-passed (about 20 ms) and the loop runs every
  // 2 ms of statechart time, so the compliance does not depend on --sim-speed.
  void run() override;
  void onExit() override;

 private:
  Eigen::Vector3f tare_ = Eigen::Vector3f::Zero();
};

}  // namespace TCPControlGroup
