#pragma once
// A state template as stored in one <State> file: parameters, substates, events, start state,
// transitions and scc's ext elements (Conditions, Timeout).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/model/Parameter.h"
#include "scc/model/Substate.h"
#include "scc/model/Transition.h"
#include "scc/support/SourceLocation.h"

namespace scc::model {

struct Event {
  std::string name;
  std::optional<std::string> description;
  SourceLoc loc;
};

// ext: installed on entering the state, removed on leaving.
struct Condition {
  std::string event;
  std::string expression;
  SourceLoc loc;
};

// ext: fires `event` if the state is still active after `ms` milliseconds.
struct Timeout {
  std::string event;
  std::string ms;
  SourceLoc loc;
};

struct State {
  std::string version = "1.2";
  std::string name;
  std::string uuid;
  std::string width = "800";
  std::string height = "600";
  std::string type = "Normal State";
  std::vector<Parameter> inputs;
  std::vector<Parameter> outputs;
  std::vector<Parameter> locals;
  std::vector<Substate> substates;
  std::vector<Event> events;
  std::optional<StartState> startState;
  std::vector<Transition> transitions;
  bool conditionsPresent = false;
  std::vector<Condition> conditions;
  std::optional<Timeout> timeout;
  SourceLoc loc;

  [[nodiscard]] const std::vector<Parameter>& parameters(ParameterKind kind) const;
  [[nodiscard]] const Parameter* findParameter(ParameterKind kind, std::string_view name) const;
  [[nodiscard]] const Substate* findSubstate(std::string_view name) const;
  [[nodiscard]] const Event* findEvent(std::string_view name) const;
  [[nodiscard]] bool hasSubstates() const { return !substates.empty(); }
  // The events this state can raise to its parent: declared Events, the events of its
  // EndStates, and the implicit Failure. Unique, in that order.
  [[nodiscard]] std::vector<std::string> raisableEvents() const;
};

inline constexpr std::string_view kFailureEvent = "Failure";

}  // namespace scc::model
