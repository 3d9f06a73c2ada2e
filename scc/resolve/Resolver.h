#pragma once
// What a substate refers to: a state of the same group (LocalState), a public state of another
// group found through proxyName (RemoteState), or nothing static (EndState, DynamicRemoteState).
#include <string>
#include <vector>

#include "scc/resolve/Workspace.h"

namespace scc::resolve {

enum class ResolveStatus {
  Ok,
  EndState,        // nothing to resolve
  Dynamic,         // DynamicRemoteState: resolved when entered
  LocalNotFound,   // refuuid names no state of the group
  ProxyMalformed,  // proxyName does not end in RemoteStateOfferer
  GroupNotFound,   // no group with that name on the package path
  StateNotFound,   // the remote group has no state with refuuid
  NotPublic,       // the remote state is not public
};

struct ResolvedSubstate {
  ResolveStatus status = ResolveStatus::LocalNotFound;
  StateRef target;                      // set when Ok (and for NotPublic)
  const model::Group* group = nullptr;  // the group searched (remote: the one found)
  std::string groupName;                // the group named by proxyName

  [[nodiscard]] bool ok() const { return status == ResolveStatus::Ok; }
};

ResolvedSubstate resolveSubstate(const Workspace& ws, const model::Group& owner,
                                 const model::Substate& sub);

// `roots` and every group reached from them through RemoteStates, each once, roots first.
std::vector<const model::Group*> dependencyClosure(const Workspace& ws,
                                                   const std::vector<const model::Group*>& roots);

// The groups a group's RemoteStates name, found or not (names, sorted, unique).
std::vector<std::string> referencedGroupNames(const model::Group& group);

}  // namespace scc::resolve
