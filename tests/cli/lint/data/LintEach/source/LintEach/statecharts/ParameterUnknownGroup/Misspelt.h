// User code of state Misspelt: parameters accessed by a name its XML does not have (SCC4008).
#pragma once

#include "Misspelt.generated.h"

namespace ParameterUnknownGroup {

class Misspelt : public MisspeltGeneratedBase<Misspelt> {
 public:
  void onEnter() override;
};

}  // namespace ParameterUnknownGroup
