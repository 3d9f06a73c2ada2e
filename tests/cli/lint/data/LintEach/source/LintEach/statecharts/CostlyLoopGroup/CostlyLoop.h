// User code of state CostlyLoop: loops without a small constant bound in onEnter, onExit and
// onBreak (SCC4001).
#pragma once

#include "CostlyLoop.generated.h"

namespace CostlyLoopGroup {

class CostlyLoop : public CostlyLoopGeneratedBase<CostlyLoop> {
 public:
  void onEnter() override;
  void onExit() override;
  void onBreak() override;
};

}  // namespace CostlyLoopGroup
