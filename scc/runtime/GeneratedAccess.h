#pragma once
// The typed parameter access that generated code calls. These templates are only declared
// here and instantiated once, in the runtime library, for every parameter type of scc-format(5)
// (GeneratedAccess.cpp): a generated accessor compiles to a call, so a generated header adds
// little to the compile time of user code.
#include <cstdint>

#include "scc/runtime/UserState.h"

namespace scc::runtime::generated {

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

[[nodiscard]] bool isInputSet(const UserState& state, std::uint32_t slot);
[[nodiscard]] bool isLocalSet(const UserState& state, std::uint32_t slot);
[[nodiscard]] bool isOutputSet(const UserState& state, std::uint32_t slot);
// The state's raisable events by their place in its XML (model::State::raisableEvents).
void emit(UserState& state, std::uint32_t event);
[[nodiscard]] UserState::EventBuilder createEvent(const UserState& state, std::uint32_t event);

}  // namespace scc::runtime::generated
