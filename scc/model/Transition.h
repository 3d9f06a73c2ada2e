#pragma once
// Transitions between sibling substates, and the start state with its initial mappings.
#include <string>

#include "scc/model/Layout.h"
#include "scc/model/ParameterMapping.h"
#include "scc/support/SourceLocation.h"

namespace scc::model {

struct Transition {
  std::string from;
  std::string to;
  std::string eventName;
  ParameterMappingList mappings;         // into the target substate's inputs
  ParameterMappingList toParentsLocal;   // into the parent's locals
  ParameterMappingList toParentsOutput;  // into the parent's outputs
  SupportPoints supportPoints;
  SourceLoc loc;
  SourceLoc mappingsLoc, toParentsLocalLoc, toParentsOutputLoc;
};

struct StartState {
  std::string substateName;
  ParameterMappingList mappings;
  SupportPoints supportPoints;
  SourceLoc loc;
};

}  // namespace scc::model
