#include "scc/model/State.h"

#include <algorithm>

namespace scc::model {

const std::vector<Parameter>& State::parameters(ParameterKind kind) const {
  switch (kind) {
    case ParameterKind::Input:
      return inputs;
    case ParameterKind::Output:
      return outputs;
    case ParameterKind::Local:
      return locals;
  }
  return inputs;
}

const Parameter* State::findParameter(ParameterKind kind, std::string_view parameterName) const {
  const auto& list = parameters(kind);
  auto it = std::find_if(list.begin(), list.end(),
                         [&](const Parameter& p) { return p.name == parameterName; });
  return it == list.end() ? nullptr : &*it;
}

const Substate* State::findSubstate(std::string_view substateName) const {
  auto it = std::find_if(substates.begin(), substates.end(),
                         [&](const Substate& s) { return s.name == substateName; });
  return it == substates.end() ? nullptr : &*it;
}

const Event* State::findEvent(std::string_view eventName) const {
  auto it = std::find_if(events.begin(), events.end(),
                         [&](const Event& e) { return e.name == eventName; });
  return it == events.end() ? nullptr : &*it;
}

std::vector<std::string> State::raisableEvents() const {
  std::vector<std::string> out;
  auto add = [&](const std::string& e) {
    if (!e.empty() && std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  };
  for (const Event& e : events)
    add(e.name);
  for (const Substate& s : substates) {
    if (s.isEnd()) add(s.event);
  }
  add(std::string(kFailureEvent));
  return out;
}

}  // namespace scc::model
