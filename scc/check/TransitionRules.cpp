// Transitions between sibling substates (SCC120x).
#include <algorithm>
#include <map>
#include <set>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {

void checkTransitions(CheckContext& ctx, const StateUnderCheck& s) {
  const model::State& state = s.state;
  std::vector<std::string> substateNames;
  for (const model::Substate& sub : state.substates)
    substateNames.push_back(sub.name);

  std::map<std::pair<std::string_view, std::string_view>, const model::Transition*> seen;
  // (substate, event) pairs that a misspelt transition most likely meant to connect: the
  // transition was reported with a suggestion, so the event is not reported as detached too.
  std::set<std::pair<std::string, std::string>> meant;
  for (const model::Transition& t : state.transitions) {
    std::string label = "transition from '" + t.from + "' on '" + t.eventName + "'";
    const model::Substate* from = state.findSubstate(t.from);
    if (from == nullptr) {
      std::string suggestion = closestMatch(t.from, substateNames);
      ctx.report(Rule::TransitionUnknownSubstate, ctx.attr(t.loc, "from"),
                 label + ": '" + t.from + "' is no substate of '" + state.name + "'" +
                     didYouMean(t.from, substateNames))
          .note("transitions connect only sibling substates of one state");
      if (!suggestion.empty()) meant.emplace(suggestion, t.eventName);
    }
    if (t.to.empty()) {
      ctx.report(Rule::TransitionDetached, t.loc,
                 label + " has no target (a detached transition); give it a 'to'");
    } else if (state.findSubstate(t.to) == nullptr) {
      ctx.report(Rule::TransitionUnknownSubstate, ctx.attr(t.loc, "to"),
                 label + " goes to '" + t.to + "', which is no substate of '" + state.name + "'" +
                     didYouMean(t.to, substateNames))
          .note("transitions connect only sibling substates of one state");
    }
    if (from == nullptr) continue;
    if (auto [it, inserted] =
            seen.emplace(std::pair{std::string_view(t.from), std::string_view(t.eventName)}, &t);
        !inserted) {
      ctx.report(Rule::TransitionDuplicate, t.loc,
                 "a second transition leaves '" + t.from + "' on event '" + t.eventName +
                     "'; only one can be taken")
          .note(it->second->loc, "the first one is here");
    }
    if (from->isEnd()) {
      ctx.report(Rule::TransitionFromEndState, ctx.attr(t.loc, "from"),
                 label + " leaves end state '" + t.from + "'; reaching an end state ends '" +
                     state.name + "'");
      continue;
    }
    const model::State* source = ctx.targetState(s.group, *from);
    if (source == nullptr) continue;  // dynamic or unresolved: its events are not known here
    std::vector<std::string> events = source->raisableEvents();
    if (std::find(events.begin(), events.end(), t.eventName) == events.end()) {
      ctx.report(Rule::TransitionEventUnknown, ctx.attr(t.loc, "eventName"),
                 "substate '" + t.from + "' (state '" + source->name + "') cannot raise event '" +
                     t.eventName + "'" + didYouMean(t.eventName, events))
          .note("it raises " + quotedList(events));
      if (std::string suggestion = closestMatch(t.eventName, events); !suggestion.empty()) {
        meant.emplace(t.from, suggestion);
      }
    }
  }

  // Every event a substate can raise must lead somewhere (Failure may propagate instead).
  for (const model::Substate& sub : state.substates) {
    if (sub.isEnd()) continue;
    const model::State* target = ctx.targetState(s.group, sub);
    if (target == nullptr) continue;
    for (const std::string& event : target->raisableEvents()) {
      if (event == model::kFailureEvent) continue;
      if (seen.contains({std::string_view(sub.name), std::string_view(event)})) continue;
      if (meant.contains({sub.name, event})) continue;
      ctx.report(Rule::TransitionDetached, ctx.attr(sub.loc, "name"),
                 "event '" + event + "' of substate '" + sub.name +
                     "' has no transition (a detached transition)")
          .note("connect it to another substate, to an end state or back to '" + sub.name + "'");
    }
  }
}

}  // namespace scc::check
