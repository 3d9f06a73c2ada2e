#pragma once
// The RemoteStateOfferer of one group (paper 3.3.7) in its own process, once its group is
// loaded: it waits until the components the group's StatechartContext names are reachable,
// then offers the group's public states over Ice until a signal (or IceGrid) ends it.
// tools/OffererMain.cpp is the program around it.
#include <signal.h>

#include <memory>
#include <string>

#include "scc/launch/TopGroup.h"
#include "scc/support/ExitStatus.h"

namespace Ice {
class Communicator;
}

namespace scc::launch {

struct OffererConfig {
  std::string endpoints = "tcp -h 127.0.0.1 -p 0";  // when neither IceGrid nor a locator says
  long componentTimeoutMs = 30000;
};

// Serves `top` until one of `signals` arrives (blocked in every thread; waited for here) or the
// communicator is shut down. The visits' onBreak runs before it returns.
ExitStatus serveOfferer(const std::shared_ptr<Ice::Communicator>& communicator,
                        const resolve::Workspace& ws, const TopGroup& top,
                        const OffererConfig& config, const sigset_t& signals);

}  // namespace scc::launch
