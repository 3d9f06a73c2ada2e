#pragma once
// The typed parameter access that generated code calls. A bool, int, float or double of a
// state without run() is read and written inline, in the state's own values (the XML's slot and
// type, which the class's kSignature ties to the XML when the program is built): the counter
// loop of examples/CounterLoop does two reads and a write per loop. Everything else is a call
// into the runtime library, instantiated there once for every parameter type of scc-format(5)
// (GeneratedAccess.cpp), so that a generated header adds little to the compile time of user
// code.
#include <cstdint>
#include <type_traits>

#include "scc/runtime/Program.h"
#include "scc/runtime/UserState.h"

namespace scc::runtime {

struct GeneratedInline {
  template <typename T>
  static constexpr bool kPlain = std::is_same_v<T, bool> || std::is_same_v<T, int> ||
                                 std::is_same_v<T, float> || std::is_same_v<T, double>;
  template <typename T>
  static const T* read(const Value* values, std::uint32_t slot) {
    return values != nullptr ? values[slot].template get<T>() : nullptr;
  }
  // False where the call has to do it (a state with run(), or a type the value is not of).
  template <typename T>
  static bool write(Value* values, const ParamSpec* specs, std::uint32_t slot, const T& value) {
    if (values == nullptr || specs[slot].type != model::Type::single(TypeOf<T>::kind)) return false;
    values[slot].assign(Value(value));
    return true;
  }
  static const UserState::PlainValues& plain(const UserState& s) { return s.plain_; }
};

}  // namespace scc::runtime

namespace scc::runtime::generated {

namespace call {  // the runtime library's; generated code calls the inline ones below
template <typename T>
T input(const UserState& state, std::uint32_t slot);
template <typename T>
T local(const UserState& state, std::uint32_t slot);
template <typename T>
T output(const UserState& state, std::uint32_t slot);
template <typename T>
void setLocal(UserState& state, std::uint32_t slot, const T& value);
template <typename T>
void setOutput(UserState& state, std::uint32_t slot, const T& value);
}  // namespace call

template <typename T>
T input(const UserState& state, std::uint32_t slot) {
  if constexpr (GeneratedInline::kPlain<T>) {
    if (const T* v = GeneratedInline::read<T>(GeneratedInline::plain(state).inputs, slot))
      return *v;
  }
  return call::input<T>(state, slot);
}
template <typename T>
T local(const UserState& state, std::uint32_t slot) {
  if constexpr (GeneratedInline::kPlain<T>) {
    if (const T* v = GeneratedInline::read<T>(GeneratedInline::plain(state).locals, slot))
      return *v;
  }
  return call::local<T>(state, slot);
}
template <typename T>
T output(const UserState& state, std::uint32_t slot) {
  if constexpr (GeneratedInline::kPlain<T>) {
    if (const T* v = GeneratedInline::read<T>(GeneratedInline::plain(state).outputs, slot))
      return *v;
  }
  return call::output<T>(state, slot);
}
template <typename T>
void setLocal(UserState& state, std::uint32_t slot, const T& value) {
  if constexpr (GeneratedInline::kPlain<T>) {
    const UserState::PlainValues& p = GeneratedInline::plain(state);
    if (GeneratedInline::write(p.locals, p.localSpecs, slot, value)) return;
  }
  call::setLocal<T>(state, slot, value);
}
template <typename T>
void setOutput(UserState& state, std::uint32_t slot, const T& value) {
  if constexpr (GeneratedInline::kPlain<T>) {
    const UserState::PlainValues& p = GeneratedInline::plain(state);
    if (GeneratedInline::write(p.outputs, p.outputSpecs, slot, value)) return;
  }
  call::setOutput<T>(state, slot, value);
}

[[nodiscard]] bool isInputSet(const UserState& state, std::uint32_t slot);
[[nodiscard]] bool isLocalSet(const UserState& state, std::uint32_t slot);
[[nodiscard]] bool isOutputSet(const UserState& state, std::uint32_t slot);
// The state's raisable events by their place in its XML (model::State::raisableEvents).
void emit(UserState& state, std::uint32_t event);
[[nodiscard]] UserState::EventBuilder createEvent(const UserState& state, std::uint32_t event);

}  // namespace scc::runtime::generated
