#include "WaitMotion.h"

namespace WaitForMotionGroup {

namespace {
// Stands for a unit whose calls return when the motion is done.
struct Arm {
  void moveTo(float) {}
  void moveToAndWait(float) {}
  void waitForMotionFinished() {}
  bool waitUntilReached(float) { return true; }
};
}  // namespace

void WaitMotion::onEnter() {
  Arm arm;
  arm.moveTo(1.0f);  // sends the command and returns: fine
  arm.waitForMotionFinished();
  arm.moveToAndWait(0.5f);
  emit<Done>();
}

void WaitMotion::onBreak() {
  Arm arm;
  out.setresult(arm.waitUntilReached(0.0f) ? 1 : 0);
}

}  // namespace WaitForMotionGroup
