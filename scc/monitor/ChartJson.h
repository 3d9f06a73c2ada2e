#pragma once
// The chart a monitor page draws, as JSON: the state the run enters and, nested, every substate
// whose state is known here (local states, and remote ones when their group is in the
// workspace), each with the ArmarX editor's layout (left, top, boundingSquareSize of a substate
// in its parent's width x height frame; the support points of transitions), its parameters'
// names, its transitions and its start state. Paths are the run's ("Top/Sub/Leaf"), as in the
// trace.
#include <string>

#include "scc/resolve/Workspace.h"

namespace scc::monitor {

// `state` of `group`; `mode` is "live" or "replay". Nested up to 12 levels, each state once on a
// path (a state that contains itself through remote states is drawn once).
std::string chartJson(const resolve::Workspace& ws, const model::Group& group,
                      const model::State& state, const std::string& mode);

}  // namespace scc::monitor
