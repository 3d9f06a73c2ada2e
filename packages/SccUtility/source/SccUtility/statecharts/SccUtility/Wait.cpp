#include "Wait.h"

#include <stdexcept>
#include <string>

namespace SccUtility {

void Wait::onEnter() {
  int ms = in.getdurationMs();
  if (ms < 0)
    throw std::invalid_argument("durationMs must not be negative, got " + std::to_string(ms));
  setTimeoutEvent(ms, "Success");
}

}  // namespace SccUtility
