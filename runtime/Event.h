#pragma once
// An event for a statechart level: raised by a substate instance (its source) for the parent
// that decides the transition. It carries the source's visit (generation), so that an event
// for a state that has been left since is dropped.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "runtime/Program.h"

namespace scc::runtime {

class Instance;

using EventParameters = std::vector<std::pair<std::string, Value>>;

struct Event {
  EventId id = 0;
  Instance* source = nullptr;
  std::uint64_t generation = 0;
  EventParameters params;
  std::string reason;  // why, for Failure
  std::uint32_t endState = kNone;  // a parent's finishing event: the end state it reached
};

}  // namespace scc::runtime
