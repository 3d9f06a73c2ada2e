// User code of state Blocking: onBreak waits for a thread (SCC4003).
#pragma once

#include "Blocking.generated.h"

namespace LintGroup {

class Blocking : public BlockingGeneratedBase<Blocking> {
public:
  void onBreak() override;
};

}  // namespace LintGroup
