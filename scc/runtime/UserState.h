#pragma once
// The base class of user code for a state (paper 3.3.4). Override the phases you need:
//   onEnter  coordination: short (well under 100 ms); set up, send commands, emit events
//   run      long computations, on a worker thread; check isRunningTaskStopped() often and
//            return soon after it turns true; results after the state was left are ignored
//   onBreak  the parent was left while this state was active (falls back to onExit)
//   onExit   coordination: short; stop what onEnter started
// An exception thrown by any phase becomes the state's Failure event. Parameters are reset
// every time the state is left; inputs are read-only. The generated <State>GeneratedBase<T>
// (scc generate) wraps this API with typed accessors.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "scc/runtime/Condition.h"
#include "scc/runtime/EventTypes.h"
#include "scc/runtime/Types.h"

namespace scc::runtime {

class Instance;
class Statechart;
class StatechartContext;
struct ParamSpec;

class UserState {
 public:
  UserState() = default;
  virtual ~UserState();
  UserState(const UserState&) = delete;
  UserState& operator=(const UserState&) = delete;

  virtual void onEnter() {}
  virtual void run() {}
  virtual void onBreak() { onExit(); }
  virtual void onExit() {}

  // --- identity
  [[nodiscard]] const std::string& getStateName() const;
  [[nodiscard]] const std::string& getGroupName() const;
  [[nodiscard]] const std::string& getStatePath() const;  // "Main/Counter"

  // --- parameters by name (unknown names throw std::invalid_argument)
  [[nodiscard]] Value getInput(std::string_view name) const;
  template <typename T>
  [[nodiscard]] T getInput(std::string_view name) const {
    return valueAs<T>(getInput(name));
  }
  [[nodiscard]] bool isInputParameterSet(std::string_view name) const;
  [[nodiscard]] Value getLocal(std::string_view name) const;
  template <typename T>
  [[nodiscard]] T getLocal(std::string_view name) const {
    return valueAs<T>(getLocal(name));
  }
  [[nodiscard]] bool isLocalParameterSet(std::string_view name) const;
  void setLocal(std::string_view name, Value value);
  template <typename T>
  void setLocal(std::string_view name, const T& value) {
    setLocal(name, toValue(value));
  }
  [[nodiscard]] Value getOutput(std::string_view name) const;
  template <typename T>
  [[nodiscard]] T getOutput(std::string_view name) const {
    return valueAs<T>(getOutput(name));
  }
  [[nodiscard]] bool isOutputParameterSet(std::string_view name) const;
  void setOutput(std::string_view name, Value value);
  template <typename T>
  void setOutput(std::string_view name, const T& value) {
    setOutput(name, toValue(value));
  }

  // --- events (for the parent; dropped if this state has been left meanwhile)
  void sendEvent(std::string_view event, EventParameters params = {});
  // Raises Failure with a reason (also as the event parameter "reason").
  void fail(std::string reason);
  // True once this visit of the state is over: run() should return.
  [[nodiscard]] bool isRunningTaskStopped() const;
  // Sends `event` after `ms` milliseconds unless the state has been left by then.
  void setTimeoutEvent(int ms, std::string_view event);

  // --- conditions on observer datafields (removed when the state is left)
  void installCondition(std::string_view event, const Term& condition);

  // --- events with parameters: makeEvent("Success").set("x", 1.0F) then sendEvent(builder)
  class EventBuilder {
   public:
    EventBuilder& set(std::string name, Value value) {
      params.emplace_back(std::move(name), std::move(value));
      return *this;
    }
    template <typename T>
    EventBuilder& set(std::string name, const T& value) {
      return set(std::move(name), toValue(value));
    }
    EventId id = 0;
    EventParameters params;
  };
  [[nodiscard]] EventBuilder makeEvent(std::string_view event) const;
  void sendEvent(EventBuilder event);

  // --- the group's context: configuration properties and components
  [[nodiscard]] StatechartContext& getContext() const;

  // The state's own values, for generated code's inline accessors (GeneratedAccess.h): set by
  // the executor at each entry of a state without run(), whose values no other thread touches.
  // Null for a state with run(): its accessors take the lock they share with that thread.
  struct PlainValues {
    const Value* inputs = nullptr;
    Value* locals = nullptr;
    Value* outputs = nullptr;
    const ParamSpec* localSpecs = nullptr;
    const ParamSpec* outputSpecs = nullptr;
  };

 private:
  friend class Statechart;
  // The typed access of generated code (GeneratedAccess.h): by slot and event index, which
  // the class's kSignature ties to the XML, instead of by name.
  friend struct GeneratedAccessor;
  friend struct GeneratedInline;
  enum class Table { Input, Local, Output };
  [[nodiscard]] EventId eventId(std::string_view name) const;
  void sendEventId(EventId event, EventParameters params = {});
  [[nodiscard]] Value read(Table table, std::uint32_t slot) const;
  [[nodiscard]] bool isSet(Table table, std::uint32_t slot) const;
  void write(Table table, std::uint32_t slot, Value value);
  [[nodiscard]] std::uint32_t slotOf(Table table, std::string_view name) const;
  // The visit the calling code belongs to: a run() thread keeps the visit it started in.
  [[nodiscard]] std::uint64_t currentVisit() const;

  Instance* instance_ = nullptr;
  Statechart* chart_ = nullptr;
  PlainValues plain_;
};

// Registration of user state classes (see Plugin.h).
template <typename T>
std::unique_ptr<UserState> makeUserState() {
  return std::make_unique<T>();
}
// True if T (or a class between T and UserState) declares run(): only those states get a
// worker-thread task; the others cost no thread hand-off. A run() declared private or
// protected cannot be named here, and is an override too.
template <typename T>
consteval bool overridesRun() {
  if constexpr (requires { &T::run; }) {
    return !std::is_same_v<decltype(&T::run), void (UserState::*)()>;
  } else {
    return true;
  }
}
template <typename T>
inline constexpr bool kOverridesRun = overridesRun<T>();

}  // namespace scc::runtime
