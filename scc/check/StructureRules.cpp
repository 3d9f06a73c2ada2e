// Reachability of substates (SCC140x) and states that contain themselves (SCC1110).
#include <deque>
#include <functional>
#include <map>
#include <set>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {

void checkReachability(CheckContext& ctx, const StateUnderCheck& s) {
  const model::State& state = s.state;
  if (!state.startState) return;
  const model::Substate* start = state.findSubstate(state.startState->substateName);
  // A start state that is an end state (SCC1112) leaves every other substate unreached; saying
  // so for each of them would bury the one mistake.
  if (start == nullptr || start->isEnd()) return;
  // A transition into or out of a name that is no substate, or one without a target, was
  // reported (SCC1201, SCC1204); what it cuts off is only unreachable because of it.
  for (const model::Transition& t : state.transitions) {
    if (t.to.empty() || state.findSubstate(t.to) == nullptr ||
        state.findSubstate(t.from) == nullptr)
      return;
  }
  std::set<std::string_view> reached{state.startState->substateName};
  std::deque<std::string_view> queue{state.startState->substateName};
  while (!queue.empty()) {
    std::string_view current = queue.front();
    queue.pop_front();
    for (const model::Transition& t : state.transitions) {
      if (t.from == current && !t.to.empty() && reached.insert(t.to).second) queue.push_back(t.to);
    }
  }
  for (const model::Substate& sub : state.substates) {
    if (reached.contains(sub.name)) continue;
    if (sub.isEnd()) {
      ctx.report(Rule::EndStateUnreachable, ctx.attr(sub.loc, "name"),
                 "end state '" + sub.name + "' of '" + state.name + "' can never be reached");
    } else {
      ctx.report(Rule::SubstateUnreachable, ctx.attr(sub.loc, "name"),
                 "substate '" + sub.name + "' of '" + state.name +
                     "' is never entered: no transition leads to it "
                     "from the start state '" +
                     state.startState->substateName + "'");
    }
  }
}

void checkRecursion(CheckContext& ctx, const std::vector<const model::Group*>& groups) {
  // Depth-first search over "state contains an instance of state" edges, across groups.
  struct Edge {
    const model::State* to;
    const model::Substate* via;
    const model::Group* group;
  };
  std::map<const model::State*, std::vector<Edge>> edges;
  std::map<const model::State*, const model::Group*> owner;
  std::vector<const model::State*> order;  // groups and files as listed: the search starts there
  for (const model::Group* g : groups) {
    for (const model::StateEntry& e : g->states) {
      if (!e.state) continue;
      owner[e.state.get()] = g;
      order.push_back(e.state.get());
      auto& out = edges[e.state.get()];
      for (const model::Substate& sub : e.state->substates) {
        if (const model::State* t = ctx.targetState(*g, sub)) out.push_back({t, &sub, g});
      }
    }
  }
  enum class Color { White, Grey, Black };
  std::map<const model::State*, Color> color;
  std::vector<std::pair<const model::State*, const model::Substate*>>
      path;  // state, substate taken
  std::set<const model::Substate*> reported;
  std::function<void(const model::State*)> visit = [&](const model::State* st) {
    color[st] = Color::Grey;
    for (const Edge& e : edges[st]) {
      if (color[e.to] == Color::Grey) {
        if (reported.contains(e.via)) continue;
        reported.insert(e.via);
        // The cycle is the path from e.to's first occurrence, then this edge.
        std::string cycle;
        bool inCycle = false;
        for (const auto& [state, via] : path) {
          if (state == e.to) inCycle = true;
          if (inCycle) cycle += state->name + " -> ";
        }
        cycle += st->name + " -> " + e.to->name;
        ctx.report(Rule::StateRecursion, ctx.attr(e.via->loc, "refuuid"),
                   "state '" + e.to->name + "' contains itself: " + cycle + " (substate '" +
                       e.via->name + "')")
            .note(
                "a state cannot be its own substate, directly or through other states; it would "
                "never finish "
                "entering");
        continue;
      }
      if (color[e.to] == Color::White) {
        path.emplace_back(st, e.via);
        visit(e.to);
        path.pop_back();
      }
    }
    color[st] = Color::Black;
  };
  // Not in the order of `edges` (pointer values): which edge of a cycle is reported must not
  // depend on where the states happen to be allocated.
  for (const model::State* st : order) {
    if (color[st] == Color::White) visit(st);
  }
}

}  // namespace scc::check
