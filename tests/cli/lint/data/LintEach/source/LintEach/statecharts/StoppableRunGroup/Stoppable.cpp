#include "Stoppable.h"

namespace StoppableRunGroup {

void Stoppable::run() {
  long sum = 0;
  for (long i = 0; i < in.getcount(); ++i) {
    if (isRunningTaskStopped()) return;
    sum += i;
  }
  while (!isRunningTaskStopped() && sum > 0)
    sum -= 3;
  for (int joint = 0; joint < 3; ++joint)
    sum += joint;  // three steps need no check
  out.setresult(static_cast<int>(sum));
  emit<Done>();
}

}  // namespace StoppableRunGroup
