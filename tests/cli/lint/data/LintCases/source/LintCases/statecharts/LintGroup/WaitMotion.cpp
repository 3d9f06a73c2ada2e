#include "WaitMotion.h"

namespace LintGroup {

namespace {
// Stands for a unit whose call returns when the motion is done.
struct Arm {
  void moveTo(float) {}
  void waitForMotionFinished() {}
};
}  // namespace

void WaitMotion::onEnter() {
  Arm arm;
  arm.moveTo(1.0f);
  arm.waitForMotionFinished();
  emit<Done>();
}

}  // namespace LintGroup
