#include "scc/launch/WorkspaceLibrary.h"

#include "scc/support/Text.h"

namespace scc::launch {

Expected<std::shared_ptr<const runtime::Program>> WorkspaceLibrary::program(std::string_view group,
                                                                            std::string_view state,
                                                                            bool publicOnly) {
  std::lock_guard lock(mutex_);
  auto key = std::make_pair(std::string(group), std::string(state));
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  const model::Group* g = ws_.findGroup(group);
  if (g == nullptr) return Error{"no group '" + std::string(group) + "' on the package path"};
  const model::StateEntry* entry = g->findStateByName(state);
  if (publicOnly && entry != nullptr && entry->visibility() != model::Visibility::Public) {
    return Error{"state '" + std::string(group) + "::" + std::string(state) +
                 "' is private; only public states can be entered from another group"};
  }
  auto built = buildProgram(ws_, *g, state, options_);
  if (!built) return built.error();
  std::shared_ptr<const runtime::Program> p = std::move(*built);
  cache_.emplace(std::move(key), p);
  return p;
}

std::string WorkspaceLibrary::groupOfOfferer(std::string_view proxyName) const {
  if (const model::Group* g = ws_.findGroupByOfferer(proxyName)) return g->name;
  constexpr std::string_view kSuffix = "RemoteStateOfferer";
  if (proxyName.size() > kSuffix.size() && proxyName.ends_with(kSuffix)) {
    std::string_view name = proxyName.substr(0, proxyName.size() - kSuffix.size());
    if (ws_.findGroup(name) != nullptr) return std::string(name);
  }
  return ws_.findGroup(proxyName) != nullptr ? std::string(proxyName) : std::string();
}

}  // namespace scc::launch
