// User code of state LookTo (group HeadGroup): point the camera at a position with the neck's pan
// and tilt joints.
#pragma once

#include "LookTo.generated.h"

namespace HeadGroup {

class LookTo : public LookToGeneratedBase<LookTo> {
 public:
  // Requests the pan and tilt joints (an unknown joint throws: Failure naming it) and checks
  // the camera frame.
  void onEnter() override;
  // Closed loop on the camera's pose (RobotStateComponent): every 10 ms the pan and tilt targets
  // become their angles now plus the target's azimuth and elevation in the camera frame, so that
  // the camera's offset from the neck axes is corrected as the head turns. Success once the
  // gaze is within tolerance; Failure at the timeout (a target behind the head or beyond a
  // joint limit) with the angle left.
  void run() override;
  void onExit() override;
};

}  // namespace HeadGroup
