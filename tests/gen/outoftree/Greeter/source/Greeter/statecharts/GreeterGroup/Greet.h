#pragma once

#include "Greet.generated.h"

namespace GreeterGroup {

class Greet : public GreetGeneratedBase<Greet> {
 public:
  void onEnter() override;
};

}  // namespace GreeterGroup
