// SccUtility's Counter: value + 1 to the output; Continue while it is below max, then MaxReached.
#pragma once

#include "Counter.generated.h"

namespace SccUtility {

class Counter : public CounterGeneratedBase<Counter> {
 public:
  void onEnter() override;
};

}  // namespace SccUtility
