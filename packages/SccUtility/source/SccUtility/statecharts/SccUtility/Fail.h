// SccUtility's Fail: fails with the given reason.
#pragma once

#include "Fail.generated.h"

namespace SccUtility {

class Fail : public FailGeneratedBase<Fail> {
 public:
  void onEnter() override;
};

}  // namespace SccUtility
