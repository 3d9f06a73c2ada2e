// User code of state CostlyEnter: loops in onEnter (SCC4001), one with a small constant bound.
#pragma once

#include "CostlyEnter.generated.h"

namespace LintGroup {

class CostlyEnter : public CostlyEnterGeneratedBase<CostlyEnter> {
public:
  void onEnter() override;
};

}  // namespace LintGroup
