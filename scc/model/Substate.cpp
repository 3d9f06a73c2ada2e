#include "scc/model/Substate.h"

namespace scc::model {

std::string_view substateElementName(SubstateKind kind) {
  switch (kind) {
    case SubstateKind::Local:
      return "LocalState";
    case SubstateKind::Remote:
      return "RemoteState";
    case SubstateKind::DynamicRemote:
      return "DynamicRemoteState";
    case SubstateKind::End:
      return "EndState";
  }
  return "LocalState";
}

}  // namespace scc::model
