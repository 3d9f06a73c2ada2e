#pragma once
// Every state a run of a state can enter, by its path in the trace ("Top/Sub/Leaf", the
// substates' names), so that an ExpectVisits can be checked before anything runs.
#include <string>
#include <vector>

#include "scc/model/Group.h"
#include "scc/model/State.h"
#include "scc/resolve/Workspace.h"

namespace scc::testing {

struct ChartState {
  std::string path;
  bool end = false;      // an EndState: never entered, the transition to it ends its parent
  bool dynamic = false;  // a DynamicRemoteState: what lies below it is decided at run time
  // False for the states inside a RemoteState that runs in another group's offerer: that
  // process's states are not in scc run's trace. `offererGroup` names the group then.
  bool traced = true;
  std::string offererGroup;
};

// The states of a run of `top` (itself first), depth first. `inProcess`: every group runs in
// the scc run process (--single-process, or a simulated robot), so every state is traced.
// Substates that do not resolve (scc run's validation reports them) are left out.
std::vector<ChartState> chartStates(const resolve::Workspace& ws, const model::Group& group,
                                    const model::State& top, bool inProcess);

}  // namespace scc::testing
