// Substates and their references, and the start state (SCC110x, SCC1112).
#include <map>
#include <set>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace {

std::string searchedRoots(const resolve::Workspace& ws) {
  std::vector<std::string> roots;
  for (const auto& r : ws.searchRoots())
    roots.push_back(r.string());
  return join(roots, ", ");
}

std::vector<std::string> stateNamesOf(const model::Group& g, bool publicOnly) {
  std::vector<std::string> out;
  for (const model::StateEntry& e : g.states) {
    if (e.state && (!publicOnly || e.visibility() == model::Visibility::Public))
      out.push_back(e.state->name);
  }
  return out;
}

void reportUnresolved(CheckContext& ctx, const StateUnderCheck& s, const model::Substate& sub,
                      const resolve::ResolvedSubstate& r,
                      std::set<std::string>& unresolvedGroupsReported) {
  using resolve::ResolveStatus;
  switch (r.status) {
    case ResolveStatus::Ok:
    case ResolveStatus::EndState:
    case ResolveStatus::Dynamic:
      return;
    case ResolveStatus::LocalNotFound: {
      if (ctx.ws.hasUnreadableStates(s.group)) return;  // the unreadable file was reported
      auto& d = ctx.report(Rule::LocalStateUnresolved, ctx.attr(sub.loc, "refuuid"),
                           "LocalState '" + sub.name + "' refers to uuid '" + sub.refuuid +
                               "', which is no state of group '" + s.group.name + "'");
      for (const resolve::StateRef& other : ctx.ws.statesWithUuid(sub.refuuid)) {
        d.note(ctx.attr(other.state()->loc, "uuid"),
               "state '" + other.state()->name + "' of group '" + other.group->name +
                   "' has this uuid; to use it here, make the substate a RemoteState with "
                   "proxyName=\"" +
                   other.group->offererName() + "\"");
      }
      return;
    }
    case ResolveStatus::ProxyMalformed: {
      // Writing the group's name instead of its offerer's is the usual slip: name the fix.
      const model::Group* named = ctx.ws.findGroup(sub.proxyName);
      ctx.report(Rule::ProxyNameMalformed, ctx.attr(sub.loc, "proxyName"),
                 "proxyName '" + sub.proxyName + "' of RemoteState '" + sub.name +
                     "' does not name a group's offerer; it must be '<Group>RemoteStateOfferer'" +
                     (named != nullptr ? " (did you mean '" + named->offererName() + "'?)" : ""));
      return;
    }
    case ResolveStatus::GroupNotFound: {
      if (!unresolvedGroupsReported.insert(r.groupName).second) return;
      auto& d = ctx.report(Rule::RemoteGroupUnresolved, ctx.attr(sub.loc, "proxyName"),
                           "RemoteState '" + sub.name + "' refers to group '" + r.groupName +
                               "', which is not on the package path");
      for (const model::Substate& other : s.state.substates) {
        if (&other != &sub && other.kind == model::SubstateKind::Remote &&
            model::groupNameFromOfferer(other.proxyName) == r.groupName) {
          d.note(ctx.attr(other.loc, "proxyName"), "also used by RemoteState '" + other.name + "'");
        }
      }
      if (ctx.ws.groupFailedToLoad(r.groupName)) {
        d.note("a file " + r.groupName + ".scgxml was found but could not be read (see above)");
      }
      d.note("searched " + searchedRoots(ctx.ws) + "; add the package that holds '" + r.groupName +
             "' with --package-path DIR");
      return;
    }
    case ResolveStatus::StateNotFound:
      ctx.report(Rule::RemoteStateUnresolved, ctx.attr(sub.loc, "refuuid"),
                 "RemoteState '" + sub.name + "' refers to uuid '" + sub.refuuid +
                     "', which is no state of group '" + r.groupName + "'")
          .note(r.group->loc, "its public states: " + quotedList(stateNamesOf(*r.group, true)));
      return;
    case ResolveStatus::NotPublic:
      ctx.report(Rule::RemoteStateNotPublic, ctx.attr(sub.loc, "refuuid"),
                 "RemoteState '" + sub.name + "' refers to state '" + r.target.state()->name +
                     "' of group '" + r.groupName + "', which is not public")
          .note(r.target.entry->loc, "make it public in its group: visibility=\"public\"");
      return;
  }
}

}  // namespace

void checkSubstates(CheckContext& ctx, const StateUnderCheck& s) {
  const model::State& state = s.state;
  std::map<std::string_view, const model::Substate*> names;
  std::set<std::string> unresolvedGroupsReported;
  for (const model::Substate& sub : state.substates) {
    if (auto [it, inserted] = names.emplace(sub.name, &sub); !inserted) {
      ctx.report(Rule::SubstateNameDuplicate, ctx.attr(sub.loc, "name"),
                 "substate name '" + sub.name + "' is used twice in state '" + state.name + "'")
          .note(ctx.attr(it->second->loc, "name"), "first used here");
    }
    reportUnresolved(ctx, s, sub, ctx.resolved(s.group, sub), unresolvedGroupsReported);
  }

  if (!state.hasSubstates()) {
    if (state.startState) {
      ctx.report(
          Rule::StartStateWithoutSubstates, state.startState->loc,
          "state '" + state.name + "' has a StartState but no substates; remove the StartState");
    }
    return;
  }
  if (!state.startState) {
    ctx.report(Rule::StartStateMissing, state.loc,
               "state '" + state.name +
                   "' has substates but no StartState; add <StartState substateName=\"...\"/>");
    return;
  }
  const model::StartState& start = *state.startState;
  const model::Substate* first = state.findSubstate(start.substateName);
  if (first == nullptr) {
    std::vector<std::string> candidates;
    for (const model::Substate& sub : state.substates)
      candidates.push_back(sub.name);
    ctx.report(Rule::StartStateUnknown, ctx.attr(start.loc, "substateName"),
               "StartState names '" + start.substateName + "', which is no substate of '" +
                   state.name + "'" + didYouMean(start.substateName, candidates));
  } else if (first->isEnd()) {
    ctx.report(Rule::LocalStateIsEnd, ctx.attr(start.loc, "substateName"),
               "the start state '" + first->name + "' is an end state: '" + state.name +
                   "' ends as soon as it is entered");
  }
}

}  // namespace scc::check
