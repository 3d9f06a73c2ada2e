#pragma once
// The executable form of a statechart: states, substates, transitions and parameters compiled
// into indexed tables. Events are interned to small integers and mappings are precomputed copy
// lists, so that dispatching an event, leaving and entering states and copying parameters is
// array work with no string look-ups.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "scc/model/ConditionExpression.h"
#include "scc/model/Conversion.h"
#include "scc/model/Type.h"
#include "scc/model/Value.h"
#include "scc/runtime/EventTypes.h"

namespace scc::runtime {

inline constexpr std::uint32_t kNone = 0xffffffffU;

struct ParamSpec {
  std::string name;
  model::Type type;
  bool optional = false;
  std::optional<Value> defaultValue;  // for the active profile (its lineage, then profile-less)
};

struct ParamTable {
  std::vector<ParamSpec> params;
  // Index of a parameter by name (load time and by-name user access); kNone if absent.
  [[nodiscard]] std::uint32_t find(std::string_view name) const;
  [[nodiscard]] std::size_t size() const { return params.size(); }
};

enum class CopySource : std::uint8_t {
  ParentInput,   // an input of the parent
  ParentLocal,   // a local of the parent
  SourceOutput,  // an output of the substate the transition leaves
  EventParam,    // a parameter carried by the triggering event (by name)
  Constant,      // Value mapping: Program::constants[index]
  DataField,     // an observer datafield read when the transition fires
};

struct Copy {
  CopySource source = CopySource::ParentInput;
  std::uint32_t from = 0;  // slot in the source table, constant index, or name index
  std::uint32_t to = 0;    // slot in the target table
  std::optional<model::ConversionKind> convert;
};

struct GroupRuntime;
struct StateSpec;

enum class SubstateKind : std::uint8_t { Local, Remote, Dynamic, End };

struct SubstateSpec {
  std::string name;
  SubstateKind kind = SubstateKind::Local;
  const StateSpec* state = nullptr;  // Local and Remote: the state it instantiates
  EventId endEvent = 0;              // End: the event the parent sees
  std::string remoteGroup;           // Remote: the group that offers the state
  // Outgoing transitions, sorted by event id: (event, index into StateSpec::transitions).
  std::vector<std::pair<EventId, std::uint32_t>> outgoing;

  [[nodiscard]] std::uint32_t transitionFor(EventId event) const {
    // Few transitions leave one substate: a linear scan beats a binary search here.
    for (const auto& [e, index] : outgoing) {
      if (e == event) return index;
    }
    return kNone;
  }
};

struct TransitionSpec {
  std::uint32_t from = 0;  // substate index
  std::uint32_t to = 0;    // substate index
  EventId event = 0;
  std::vector<Copy> intoTarget;  // into the target substate's inputs
  std::vector<Copy> toLocal;     // into the parent's locals
  std::vector<Copy> toOutput;    // into the parent's outputs
  // The builder proved that intoTarget sets every input of the target with its own type (see
  // ProgramBuilder's inputsProven), so entering the target needs no input check.
  bool targetInputsProven = false;
  // From a plain leaf to a plain leaf (StateSpec::plainLeaf), with proven inputs and copies
  // that cannot fail: Statechart::takeTransition's short path.
  bool betweenPlainLeaves = false;
};

struct ConditionSpec {
  EventId event = 0;
  std::string expression;
  model::ConditionTerm term;
};

class UserState;
using UserStateFactory = std::unique_ptr<UserState> (*)();

struct StateSpec {
  std::string name;
  std::string uuid;
  const GroupRuntime* group = nullptr;
  ParamTable inputs, outputs, locals;
  std::vector<SubstateSpec> substates;
  std::uint32_t start = kNone;     // index of the initial substate
  std::vector<Copy> startCopies;   // StartState mappings into the initial substate
  bool startInputsProven = false;  // as TransitionSpec::targetInputsProven, for startCopies
  std::vector<TransitionSpec> transitions;
  std::vector<EventId> events;  // the events it can raise (declared, end events, Failure)
  std::optional<std::pair<EventId, std::uint32_t>> timeout;  // (event, ms)
  std::vector<ConditionSpec> conditions;
  UserStateFactory factory = nullptr;  // null: default (empty) phases
  bool hasRun = false;                 // the user class overrides run()
  // A DynamicRemoteState's stand-in: its inputs are whatever the transitions into it map
  // (proxyName, stateName and the target's inputs), its outputs whatever the transitions from
  // it read. Types are checked against the target state when it is entered, not here.
  bool dynamic = false;
  // No user class, substates, timeout or conditions, and not dynamic: entering and leaving it
  // only sets its parameters and its active flag (set by the builder once the state is built).
  bool plainLeaf = false;
  // It has locals or outputs; some of them have defaults (both set by the builder): the short
  // path between plain leaves skips the tables that are empty.
  bool hasLocalsOrOutputs = false;
  bool hasLocalOrOutputDefaults = false;

  [[nodiscard]] bool hasSubstates() const { return !substates.empty(); }
};

// Per group: its name, its configuration for the active profile and the components it uses.
struct GroupRuntime {
  std::string name;
  std::string package;
  std::unordered_map<std::string, std::string> properties;  // merged Configuration lines
  std::vector<std::string> proxies;                         // "<Lib>.<member>"
};

class Program {
 public:
  Program();

  EventId internEvent(std::string_view name);
  [[nodiscard]] std::optional<EventId> findEvent(std::string_view name) const;
  [[nodiscard]] const std::string& eventName(EventId id) const { return eventNames_[id]; }

  std::uint32_t internName(std::string_view name);  // event parameter and datafield names
  [[nodiscard]] const std::string& name(std::uint32_t id) const { return names_[id]; }

  std::uint32_t addConstant(Value v);
  [[nodiscard]] const Value& constant(std::uint32_t index) const { return constants_[index]; }

  StateSpec& addState();
  GroupRuntime& addGroup();
  [[nodiscard]] const StateSpec* top() const { return top_; }
  void setTop(const StateSpec* top) { top_ = top; }
  [[nodiscard]] const std::deque<StateSpec>& states() const { return states_; }
  [[nodiscard]] const std::deque<GroupRuntime>& groups() const { return groups_; }
  [[nodiscard]] std::string profile() const { return profile_; }
  void setProfile(std::string profile) { profile_ = std::move(profile); }

 private:
  std::vector<std::string> eventNames_;
  std::unordered_map<std::string, EventId> eventIds_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::uint32_t> nameIds_;
  std::vector<Value> constants_;
  std::deque<StateSpec> states_;  // stable addresses: specs point at each other
  std::deque<GroupRuntime> groups_;
  const StateSpec* top_ = nullptr;
  std::string profile_ = "Root";
};

}  // namespace scc::runtime
