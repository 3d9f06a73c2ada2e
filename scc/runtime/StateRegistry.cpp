#include "scc/runtime/StateRegistry.h"

namespace scc::runtime {

void StateRegistry::addClass(const std::string& group, const std::string& state, StateClass cls) {
  std::lock_guard lock(mutex_);
  classes_[{group, state}] = cls;
}

const StateClass* StateRegistry::find(const std::string& group, const std::string& state) const {
  std::lock_guard lock(mutex_);
  auto it = classes_.find({group, state});
  return it == classes_.end() ? nullptr : &it->second;
}

bool StateRegistry::hasGroup(const std::string& group) const {
  std::lock_guard lock(mutex_);
  auto it = classes_.lower_bound({group, std::string()});
  return it != classes_.end() && it->first.first == group;
}

std::size_t StateRegistry::size() const {
  std::lock_guard lock(mutex_);
  return classes_.size();
}

}  // namespace scc::runtime
