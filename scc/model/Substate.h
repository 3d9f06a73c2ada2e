#pragma once
// A substate: an instance of a state inside another state (or an end state).
#include <string>
#include <string_view>

#include "scc/model/Layout.h"
#include "scc/support/SourceLocation.h"

namespace scc::model {

enum class SubstateKind { Local, Remote, DynamicRemote, End };

std::string_view substateElementName(SubstateKind kind);  // "LocalState", ...

struct Substate {
  SubstateKind kind = SubstateKind::Local;
  std::string name;
  std::string refuuid;    // Local, Remote
  std::string proxyName;  // Remote
  std::string event;      // End: the event the parent sees
  SubstateLayout layout;
  SourceLoc loc;

  [[nodiscard]] bool isEnd() const { return kind == SubstateKind::End; }
};

}  // namespace scc::model
