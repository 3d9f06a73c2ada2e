#pragma once
// The C++-visible shape of a state: its parameters (in order, with types) and events. The code
// generator compiles it into each generated class, and the runtime compares it with the XML it
// loads, so that code generated from an older version of the XML is refused with a clear
// message instead of reading the wrong parameter.
#include <string>

#include "scc/model/State.h"

namespace scc::model {

// "in:counterId:ChannelRef,counterMaxValue:int|out:|local:|ev:Failure,MaxCountReached"
std::string stateSignature(const State& state);

}  // namespace scc::model
