// User code of state MoveTCP (group TCPControlGroup): the TCP of a chain to a global pose.
#pragma once

#include "MoveTCP.generated.h"

namespace TCPControlGroup {

class MoveTCP : public MoveTCPGeneratedBase<MoveTCP> {
 public:
  // Commands the pose (an unknown chain throws: Failure naming it).
  void onEnter() override;
  // Success once the TCP is within tolerance; Failure with the distance left at the timeout.
  void run() override;
  // Leaving early (a break, a parent's transition) stops the arm where it is.
  void onExit() override;
};

}  // namespace TCPControlGroup
