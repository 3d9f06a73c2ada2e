// User code of state CorrectGrasp (group VisualServoGroup): after a collision, the grasp pose is
// moved away from the obstacle, along the force the obstacle exerts on the hand.
#pragma once

#include "CorrectGrasp.generated.h"

namespace VisualServoGroup {

class CorrectGrasp : public CorrectGraspGeneratedBase<CorrectGrasp> {
 public:
  // Measures the contact force (the sensor's reading in the global frame minus restForce,
  // averaged over 10 ms: what the obstacle adds to the hand's load), backs the hand off along it
  // until the contact is gone (at most 300 ms), and outputs offset + clearance * its direction.
  // Failure when there is no contact force to go by or the offset would exceed maxOffset.
  void run() override;
  void onExit() override;
};

}  // namespace VisualServoGroup
