// User code of state Greet (group TrickyGroup).
#pragma once

#include "Greet.generated.h"
#include "TrickyGroupHelper.h"

namespace TrickyGroup {

class Greet : public GreetGeneratedBase<Greet> {
public:
  void onEnter() override;
};

}  // namespace TrickyGroup
