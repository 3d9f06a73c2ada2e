#pragma once
// Compiles states on demand: the target of a DynamicRemoteState is only known when it is
// entered, and an offerer compiles each state it is asked to run. Each (group, state) is
// compiled once into its own Program and cached; look-ups are thread-safe (a visit may enter a
// dynamic state from any thread), and compiling holds the lock, so a state is never built twice.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "scc/runtime/ProgramBuilder.h"

namespace scc::runtime {

class StateLibrary {
 public:
  // `ws` and `options.registry` must outlive the library.
  StateLibrary(const resolve::Workspace& ws, BuildOptions options)
      : ws_(ws), options_(std::move(options)) {}

  // The program whose top state is group/state. With `publicOnly`, a private state is an
  // error (only public states may be used from another group, FORMAT.md).
  Expected<std::shared_ptr<const Program>> program(std::string_view group, std::string_view state,
                                                   bool publicOnly = true);
  // The group's name for an offerer name ("XRemoteStateOfferer" -> "X"), or "" if none.
  [[nodiscard]] std::string groupOfOfferer(std::string_view proxyName) const;
  [[nodiscard]] const resolve::Workspace& workspace() const { return ws_; }

 private:
  const resolve::Workspace& ws_;
  BuildOptions options_;
  std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const Program>, std::less<>> cache_;
};

}  // namespace scc::runtime
