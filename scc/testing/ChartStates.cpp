#include "scc/testing/ChartStates.h"

#include <algorithm>

#include "scc/resolve/Resolver.h"

namespace scc::testing {
namespace {

// Deep enough for any real chart; a state that contains itself (SCC1110) stops here too.
constexpr int kMaxDepth = 32;

struct Walk {
  const resolve::Workspace& ws;
  const model::Group& topGroup;
  bool inProcess;
  std::vector<ChartState>& out;
  std::vector<const model::State*> stack;  // the templates on the way down

  void visit(const model::Group& group, const model::State& state, const ChartState& self) {
    if (stack.size() >= kMaxDepth || std::find(stack.begin(), stack.end(), &state) != stack.end()) {
      return;
    }
    stack.push_back(&state);
    for (const model::Substate& sub : state.substates) {
      ChartState child;
      child.path = self.path + "/" + sub.name;
      child.traced = self.traced;
      child.offererGroup = self.offererGroup;
      if (sub.isEnd()) {
        child.end = true;
        out.push_back(child);
        continue;
      }
      if (sub.kind == model::SubstateKind::DynamicRemote) {
        child.dynamic = true;
        out.push_back(child);
        continue;
      }
      resolve::ResolvedSubstate r = resolve::resolveSubstate(ws, group, sub);
      if (!r.ok() || r.target.state() == nullptr) continue;
      out.push_back(child);
      // The remote state itself is traced by its caller; what runs inside it, by its offerer.
      ChartState inner = child;
      if (!inProcess && r.target.group != &topGroup && inner.traced) {
        inner.traced = false;
        inner.offererGroup = r.target.group->name;
      }
      visit(*r.target.group, *r.target.state(), inner);
    }
    stack.pop_back();
  }
};

}  // namespace

std::vector<ChartState> chartStates(const resolve::Workspace& ws, const model::Group& group,
                                    const model::State& top, bool inProcess) {
  std::vector<ChartState> out;
  ChartState self;
  self.path = top.name;
  out.push_back(self);
  Walk walk{ws, group, inProcess, out, {}};
  walk.visit(group, top, self);
  return out;
}

}  // namespace scc::testing
