// User code of state TcpWaypoints (group PickAndPlaceGroup): the TCP positions of a grasp or a
// place, split into floats for MoveTCP's x/y/z inputs.
#pragma once

#include "TcpWaypoints.generated.h"

namespace PickAndPlaceGroup {

class TcpWaypoints : public TcpWaypointsGeneratedBase<TcpWaypoints> {
 public:
  // at = position + offset; pre = at + approach.
  void onEnter() override;
};

}  // namespace PickAndPlaceGroup
