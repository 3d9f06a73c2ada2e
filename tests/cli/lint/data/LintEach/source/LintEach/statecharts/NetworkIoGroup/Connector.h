// User code of state Connector: opens a socket, connects and resolves a host name in coordination
// phases (SCC4004).
#pragma once

#include "Connector.generated.h"

namespace NetworkIoGroup {

class Connector : public ConnectorGeneratedBase<Connector> {
 public:
  void onEnter() override;
  void onExit() override;
};

}  // namespace NetworkIoGroup
