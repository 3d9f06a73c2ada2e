#pragma once
// User state classes by (group, state) name, filled by the group plugins (Plugin.h).
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "scc/runtime/Program.h"
#include "scc/runtime/UserState.h"

namespace scc::runtime {

struct StateClass {
  UserStateFactory factory = nullptr;
  bool overridesRun = false;
  std::string
      signature;  // model::stateSignature of the XML the class was generated from ("": unchecked)
};

class StateRegistry {
 public:
  template <typename T>
  void add(const std::string& group, const std::string& state) {
    static_assert(std::is_base_of_v<UserState, T>,
                  "state classes derive from scc::runtime::UserState");
    std::string signature;
    if constexpr (requires { T::kSignature; }) signature = std::string(T::kSignature);
    addClass(group, state, StateClass{&makeUserState<T>, kOverridesRun<T>, std::move(signature)});
  }
  void addClass(const std::string& group, const std::string& state, StateClass cls);
  [[nodiscard]] const StateClass* find(const std::string& group, const std::string& state) const;
  [[nodiscard]] std::size_t size() const;
  // True if some class of this group is registered.
  [[nodiscard]] bool hasGroup(const std::string& group) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, StateClass> classes_;
};

}  // namespace scc::runtime
