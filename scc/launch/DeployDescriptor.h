#pragma once
// The IceGrid application descriptor that `scc deploy` writes (paper 5.1: each group is one
// RemoteStateOfferer process): one IceGrid node per host, one server per group running
// scc-offerer for it, with activation "always" so that IceGrid starts it with its node and
// restarts it when it dies, and the adapter "Offerer" whose id is the one callers look up
// ("<Group>RemoteStateOfferer", see wire/IceSetup.h).
#include <string>
#include <vector>

namespace scc::launch {

struct DeployServer {
  std::string group;
  std::string node;
  std::string address;  // the host the offerer listens on (its adapter's endpoints)
};

struct DeployNode {
  std::string name;
  std::string address;
};

struct DeployPlan {
  std::string application;
  std::string comment;                 // why and from what the file was written
  std::string offerer;                 // scc-offerer's path on the nodes
  std::vector<std::string> arguments;  // what every offerer gets besides --group
  std::vector<DeployNode> nodes;       // in the order the user named them
  std::vector<DeployServer> servers;
};

// The descriptor as XML (libxml2's writer); empty with `error` if libxml2 fails.
std::string writeDeployDescriptor(const DeployPlan& plan, std::string& error);

}  // namespace scc::launch
