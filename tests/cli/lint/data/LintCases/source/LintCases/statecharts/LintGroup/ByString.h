// User code of state ByString: parameters by string (SCC4007, SCC4008).
#pragma once

#include "ByString.generated.h"

namespace LintGroup {

class ByString : public ByStringGeneratedBase<ByString> {
public:
  void onEnter() override;
};

}  // namespace LintGroup
