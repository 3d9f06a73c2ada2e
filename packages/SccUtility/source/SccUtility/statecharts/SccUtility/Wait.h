// SccUtility's Wait: Success after durationMs milliseconds, on a timer (no thread).
#pragma once

#include "Wait.generated.h"

namespace SccUtility {

class Wait : public WaitGeneratedBase<Wait> {
 public:
  void onEnter() override;
};

}  // namespace SccUtility
