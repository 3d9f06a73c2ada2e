// SccUtility's Compare: Less, Equal or Greater for a against b.
#pragma once

#include "Compare.generated.h"

namespace SccUtility {

class Compare : public CompareGeneratedBase<Compare> {
 public:
  void onEnter() override;
};

}  // namespace SccUtility
