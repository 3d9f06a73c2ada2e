#pragma once
// The two event types a state's code sees: an event's id (names become ids when the program is
// built) and an event's parameters. On their own, so that UserState.h does not pull in the
// program and the event queue.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scc/model/Value.h"

namespace scc::runtime {

using Value = model::Value;
using EventId = std::uint32_t;
inline constexpr EventId kFailure = 0;  // interned first in every Program
using EventParameters = std::vector<std::pair<std::string, Value>>;

}  // namespace scc::runtime
