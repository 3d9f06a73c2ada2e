#include "Fail.h"

namespace SccUtility {

void Fail::onEnter() {
  fail(in.getreason());
}

}  // namespace SccUtility
