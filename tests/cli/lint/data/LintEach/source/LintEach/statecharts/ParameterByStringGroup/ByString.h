// User code of state ByString: parameters accessed by string where a generated accessor exists
// (SCC4007).
#pragma once

#include "ByString.generated.h"

namespace ParameterByStringGroup {

class ByString : public ByStringGeneratedBase<ByString> {
 public:
  void onEnter() override;
};

}  // namespace ParameterByStringGroup
