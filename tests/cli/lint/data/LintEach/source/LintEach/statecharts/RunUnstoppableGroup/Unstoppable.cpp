#include "Unstoppable.h"

namespace RunUnstoppableGroup {

void Unstoppable::run() {
  long sum = 0;
  for (long i = 0; i < in.getcount(); ++i)
    sum += i;
  while (sum > 0)
    sum -= 3;
  out.setresult(static_cast<int>(sum));
  emit<Done>();
}

}  // namespace RunUnstoppableGroup
