#include "scc/resolve/Resolver.h"

#include <algorithm>
#include <deque>
#include <set>

namespace scc::resolve {

ResolvedSubstate resolveSubstate(const Workspace& ws, const model::Group& owner,
                                 const model::Substate& sub) {
  ResolvedSubstate r;
  switch (sub.kind) {
    case model::SubstateKind::End:
      r.status = ResolveStatus::EndState;
      return r;
    case model::SubstateKind::DynamicRemote:
      r.status = ResolveStatus::Dynamic;
      return r;
    case model::SubstateKind::Local:
      r.group = &owner;
      r.groupName = owner.name;
      r.target = ws.stateInGroup(owner, sub.refuuid);
      r.status = r.target.entry != nullptr ? ResolveStatus::Ok : ResolveStatus::LocalNotFound;
      return r;
    case model::SubstateKind::Remote:
      break;
  }
  auto name = model::groupNameFromOfferer(sub.proxyName);
  if (!name) {
    r.status = ResolveStatus::ProxyMalformed;
    return r;
  }
  r.groupName = *name;
  r.group = ws.findGroup(*name);
  if (r.group == nullptr) {
    r.status = ResolveStatus::GroupNotFound;
    return r;
  }
  r.target = ws.stateInGroup(*r.group, sub.refuuid);
  if (r.target.entry == nullptr) {
    r.status = ResolveStatus::StateNotFound;
    return r;
  }
  r.status = r.target.entry->visibility() == model::Visibility::Public ? ResolveStatus::Ok
                                                                       : ResolveStatus::NotPublic;
  return r;
}

std::vector<std::string> referencedGroupNames(const model::Group& group) {
  std::set<std::string> names;
  for (const model::StateEntry& e : group.states) {
    if (!e.state) continue;
    for (const model::Substate& s : e.state->substates) {
      if (s.kind != model::SubstateKind::Remote) continue;
      if (auto n = model::groupNameFromOfferer(s.proxyName)) names.insert(*n);
    }
  }
  return {names.begin(), names.end()};
}

std::vector<const model::Group*> dependencyClosure(const Workspace& ws,
                                                   const std::vector<const model::Group*>& roots) {
  std::vector<const model::Group*> out;
  std::set<const model::Group*> seen;
  std::deque<const model::Group*> queue(roots.begin(), roots.end());
  while (!queue.empty()) {
    const model::Group* g = queue.front();
    queue.pop_front();
    if (!seen.insert(g).second) continue;
    out.push_back(g);
    for (const std::string& name : referencedGroupNames(*g)) {
      if (const model::Group* dep = ws.findGroup(name)) queue.push_back(dep);
    }
  }
  return out;
}

}  // namespace scc::resolve
