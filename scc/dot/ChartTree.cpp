#include "scc/dot/ChartTree.h"

#include <algorithm>

#include "scc/resolve/Resolver.h"

namespace scc::dot {

namespace {

class Builder {
 public:
  Builder(const resolve::Workspace& ws, const model::Group& group, IdAllocator& ids)
      : ws_(ws), group_(group), ids_(ids) {}

  void fill(ChartLevel& level, const model::State& state, const std::string& prefix,
            const std::string& clusterName, int depth) {
    level.state = &state;
    level.depth = depth;
    level.clusterId = ids_.take("cluster_" + clusterName);
    if (state.startState) level.startId = ids_.take(prefix + "(start)");
    stack_.push_back(&state);
    for (const model::Substate& sub : state.substates) {
      ChartNode node;
      node.substate = &sub;
      node.id = ids_.take(prefix + sub.name);
      resolve::ResolvedSubstate r = resolve::resolveSubstate(ws_, group_, sub);
      node.state = r.target.state();
      node.groupName = r.groupName.empty() ? sub.proxyName : r.groupName;
      if (sub.kind == model::SubstateKind::Local && node.state != nullptr &&
          node.state->hasSubstates()) {
        if (std::find(stack_.begin(), stack_.end(), node.state) != stack_.end()) {
          node.note = "contains itself";
        } else if (depth + 1 > kMaxNestingDepth) {
          node.note = "nested too deep to draw";
        } else {
          node.nested = std::make_unique<ChartLevel>();
          fill(*node.nested, *node.state, node.id + "/", node.id, depth + 1);
        }
      }
      level.nodes.push_back(std::move(node));
    }
    stack_.pop_back();
  }

 private:
  const resolve::Workspace& ws_;
  const model::Group& group_;
  IdAllocator& ids_;
  std::vector<const model::State*> stack_;
};

}  // namespace

std::string IdAllocator::take(const std::string& wanted) {
  std::string id = wanted;
  for (int n = 2; !used_.insert(id).second; ++n)
    id = wanted + "#" + std::to_string(n);
  return id;
}

const ChartNode* ChartLevel::find(const std::string& substateName) const {
  for (const ChartNode& n : nodes) {
    if (n.substate->name == substateName) return &n;
  }
  return nullptr;
}

ChartTree buildChartTree(const resolve::Workspace& ws, const model::Group& group,
                         const model::State& state) {
  ChartTree tree;
  tree.group = &group;
  Builder builder(ws, group, tree.ids);
  builder.fill(tree.top, state, "", state.name, 0);
  return tree;
}

}  // namespace scc::dot
