// SccUtility's Crash: ends the process after afterMs (segfault, abort or exit), for testing
// crash recovery of remote states.
#pragma once

#include "Crash.generated.h"

namespace SccUtility {

class Crash : public CrashGeneratedBase<Crash> {
 public:
  void onEnter() override;
  void run() override;

 private:
  std::string mode_;
  int afterMs_ = 0;
};

}  // namespace SccUtility
