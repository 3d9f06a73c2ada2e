// User code of state Bounded: loops with a small constant bound in coordination phases, which lint
// accepts.
#pragma once

#include "Bounded.generated.h"

namespace BoundedLoopGroup {

class Bounded : public BoundedGeneratedBase<Bounded> {
 public:
  void onEnter() override;
  void onExit() override;
};

}  // namespace BoundedLoopGroup
