#pragma once
// The conditions a run's condition handler holds, as the monitor's page draws them (scc run
// --monitor with a simulated robot): each one's term as a tree, every node with its value.
//   {"installed": [C...], "removed": [C...], "more": N}
//   C  {"id", "state", "expression", "value", "fired": times, "firedAfter": seconds after its
//       install (the last firing; absent: never), "term": T}
//   T  {"op": "and" | "or" | "not", "value", "children": [T...]}
//      {"op": "literal", "value", "datafield": "Observer.channel.datafield", "check": "larger",
//       "args": ["-130", "$threshold = 3.5"]}
// "removed" holds those removed in the last `keepRemoved` seconds (their last truths: a
// condition that fires and whose state is left at once is seen true there), "more" how many
// installed ones are left out beyond `limit`.
#include <cstddef>
#include <string>

#include "scc/runtime/observers/LocalConditionHandler.h"

namespace scc::monitor {

std::string conditionsJson(const runtime::LocalConditionHandler::ConditionsView& view,
                           double keepRemoved = 3.0, std::size_t limit = 100);

}  // namespace scc::monitor
