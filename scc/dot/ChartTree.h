#pragma once
// What a picture of a state shows, before any layout: the state, its substates, the states
// they refer to (found on the workspace), and, for a substate that is a local state with
// substates of its own, that state's substates in turn (nested, to a depth limit, never a
// state inside itself). Every node and cluster gets its DOT id here, unique in the picture.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "scc/model/Group.h"
#include "scc/resolve/Workspace.h"

namespace scc::dot {

// Levels of nested states drawn below the top state; deeper ones are drawn as one node.
inline constexpr int kMaxNestingDepth = 8;

struct ChartLevel;

// DOT ids made of the names (readable in the DOT and in the SVG's <title>s), with "#2", "#3"
// added where two would be the same (a name with a "/" in it, a substate called "(start)").
class IdAllocator {
 public:
  std::string take(const std::string& wanted);

 private:
  std::set<std::string> used_;
};

struct ChartNode {
  const model::Substate* substate = nullptr;
  std::string id;  // DOT node id
  const model::State* state =
      nullptr;                         // the state it instantiates (null: end, dynamic, unresolved)
  std::string groupName;               // Remote: the group of proxyName (or proxyName as written)
  std::unique_ptr<ChartLevel> nested;  // a local state with substates, drawn inside
  std::string note;                    // why a state with substates is not drawn nested
};

struct ChartLevel {
  const model::State* state = nullptr;
  std::string clusterId;  // "cluster_..." (Graphviz layout)
  std::string startId;    // the point of the initial transition, if the state has a start state
  std::vector<ChartNode> nodes;  // in the order of <Substates>
  int depth = 0;                 // 0: the state drawn

  [[nodiscard]] const ChartNode* find(const std::string& substateName) const;
};

struct ChartTree {
  const model::Group* group = nullptr;
  ChartLevel top;
  IdAllocator ids;  // every id of the tree: more ids (a writer's) are taken from a copy
};

// The tree of `state` (a state of `group`); the workspace resolves remote states.
ChartTree buildChartTree(const resolve::Workspace& ws, const model::Group& group,
                         const model::State& state);

}  // namespace scc::dot
