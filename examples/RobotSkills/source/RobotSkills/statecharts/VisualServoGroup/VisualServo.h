// User code of state VisualServo (group VisualServoGroup): a stand-in for visual servoing. The
// target is an object's position from ObjectMemory plus an offset, read again on every control
// cycle, so a moving object is followed; the TCP goes there under TCP velocity control.
#pragma once

#include <atomic>

#include "VisualServo.generated.h"

namespace VisualServoGroup {

class VisualServo : public VisualServoGeneratedBase<VisualServo> {
 public:
  // Checks the parameters, the chain and the object (unknown ones fail at once, naming them).
  void onEnter() override;
  // Every 10 ms of statechart time: velocity = gain * (target - TCP), at most maxSpeed. Success
  // once within tolerance (the arm stops there); Failure at the timeout with the distance left.
  // The hand keeps its orientation at entry.
  void run() override;
  // Interrupted (a condition of a state above fired): the arm stops where it is, and the
  // outputs say where that was.
  void onBreak() override;
  void onExit() override;

 private:
  // onEnter found the chain and the object: there is an arm to stop (read by run()'s thread).
  std::atomic<bool> checked_{false};
};

}  // namespace VisualServoGroup
