#include "scc/model/Group.h"

#include <algorithm>

namespace scc::model {

const StateEntry* Group::findStateByUuid(std::string_view uuid) const {
  auto it = std::find_if(states.begin(), states.end(),
                         [&](const StateEntry& e) { return e.state && e.state->uuid == uuid; });
  return it == states.end() ? nullptr : &*it;
}

const StateEntry* Group::findStateByName(std::string_view stateName) const {
  auto it = std::find_if(states.begin(), states.end(), [&](const StateEntry& e) {
    return e.state && e.state->name == stateName;
  });
  return it == states.end() ? nullptr : &*it;
}

std::optional<std::string> groupNameFromOfferer(std::string_view proxyName) {
  constexpr std::string_view kSuffix = "RemoteStateOfferer";
  if (proxyName.size() <= kSuffix.size() ||
      proxyName.substr(proxyName.size() - kSuffix.size()) != kSuffix) {
    return std::nullopt;
  }
  return std::string(proxyName.substr(0, proxyName.size() - kSuffix.size()));
}

}  // namespace scc::model
