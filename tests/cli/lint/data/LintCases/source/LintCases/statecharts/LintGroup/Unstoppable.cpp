#include "Unstoppable.h"

namespace LintGroup {

void Unstoppable::run() {
  long sum = 0;
  for (long i = 0; i < 1000000; ++i) {
    if (isRunningTaskStopped()) return;  // checked: fine
    sum += i;
  }
  while (sum > 0) sum -= 3;
  out.setresult(static_cast<int>(sum));
  emit<Done>();
}

}  // namespace LintGroup
