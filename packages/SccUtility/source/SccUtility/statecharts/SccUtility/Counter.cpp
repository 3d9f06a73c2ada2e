#include "Counter.h"

namespace SccUtility {

void Counter::onEnter() {
  int next = in.getvalue() + 1;
  out.setvalue(next);
  if (next < in.getmax()) {
    emit<Continue>();
  } else {
    emit<MaxReached>();
  }
}

}  // namespace SccUtility
