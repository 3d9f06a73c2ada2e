// A state written the way ArmarX user code is: emitSuccess(), emitFailure(), createEventX().
#pragma once

#include "Greet.generated.h"

namespace ArmarxStyleGroup {

class Greet : public GreetGeneratedBase<Greet> {
 public:
  void onEnter() override;
};

}  // namespace ArmarxStyleGroup
