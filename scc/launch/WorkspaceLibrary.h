#pragma once
// The runtime's StateLibrary over a workspace: each (group, state) is compiled once into its own
// Program and cached; compiling holds the lock, so a state is never built twice.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "scc/launch/ProgramBuilder.h"
#include "scc/runtime/StateLibrary.h"

namespace scc::launch {

class WorkspaceLibrary final : public runtime::StateLibrary {
 public:
  // `ws` and `options.registry` must outlive the library.
  WorkspaceLibrary(const resolve::Workspace& ws, BuildOptions options)
      : ws_(ws), options_(std::move(options)) {}

  Expected<std::shared_ptr<const runtime::Program>> program(std::string_view group,
                                                            std::string_view state,
                                                            bool publicOnly = true) override;
  [[nodiscard]] std::string groupOfOfferer(std::string_view proxyName) const override;

 private:
  const resolve::Workspace& ws_;
  BuildOptions options_;
  std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const runtime::Program>,
           std::less<>>
      cache_;
};

}  // namespace scc::launch
