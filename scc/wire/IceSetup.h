#pragma once
// The communicator settings every scc process uses. A connection is never closed for being
// idle (ACM close off, heartbeats always): its close is how a dead peer is detected, so a
// close must mean that the peer is gone.
#include <memory>
#include <string>
#include <vector>

#include <Ice/Ice.h>

namespace scc::wire {

// Initializes a communicator from argv (removing the --Ice.* arguments it takes) on top of
// scc's defaults; `locator` (a proxy string) becomes Ice.Default.Locator unless argv sets one.
std::shared_ptr<Ice::Communicator> makeCommunicator(int& argc, char** argv,
                                                    const std::string& locator = {});
std::shared_ptr<Ice::Communicator> makeCommunicator(const std::string& locator = {});
// The same, with the properties of an Ice configuration file (`configFile`, unless empty) on
// top of scc's defaults; `locator`, unless empty, overrides its Ice.Default.Locator. Throws
// Ice::FileException if the file cannot be read.
std::shared_ptr<Ice::Communicator> makeCommunicator(const std::string& configFile,
                                                    const std::string& locator);

// The proxy of a group's offerer: "<Group>RemoteStateOfferer@<Group>RemoteStateOfferer", an
// indirect proxy that the locator (the launcher's, or IceGrid's) resolves.
std::string offererProxy(const std::string& group);
std::string offererName(const std::string& group);

}  // namespace scc::wire
